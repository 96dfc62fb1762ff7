// Derives data/iswa2010.json, the symbol keys of the ISWA 2010 symbol set, from the character map
// of the Sutton SignWriting Line font (npm @sutton-signwriting/font-ttf, MIT): the font has one
// glyph for each symbol of the set at U+F0000 + id, id = 1 + (base - 0x100) * 96 + fill * 16 +
// rotation (Formal SignWriting, "symbol ID").
//
//   node tools/derive_iswa2010.mjs <SuttonSignWritingLine.ttf> > data/iswa2010.json
import fs from 'node:fs';

const font = fs.readFileSync(process.argv[2]);
const tableCount = font.readUInt16BE(4);
let cmap = -1;
for (let i = 0; i < tableCount; ++i) {
  const record = 12 + 16 * i;
  if (font.toString('ascii', record, record + 4) === 'cmap') cmap = font.readUInt32BE(record + 8);
}
if (cmap < 0) throw new Error('the font has no cmap table');

// The first format-12 subtable (full Unicode) lists every code point.
const codes = new Set();
const subtables = font.readUInt16BE(cmap + 2);
for (let i = 0; i < subtables && codes.size === 0; ++i) {
  const offset = cmap + font.readUInt32BE(cmap + 8 + 8 * i);
  if (font.readUInt16BE(offset) !== 12) continue;
  const groups = font.readUInt32BE(offset + 12);
  for (let g = 0; g < groups; ++g) {
    const first = font.readUInt32BE(offset + 16 + 12 * g);
    const last = font.readUInt32BE(offset + 20 + 12 * g);
    for (let c = first; c <= last; ++c) codes.add(c);
  }
}

const bases = [];
for (let base = 0x100; base <= 0x38b; ++base) {
  const variants = [];
  for (let fill = 0; fill < 6; ++fill) {
    let rotations = 0;
    for (let rotation = 0; rotation < 16; ++rotation) {
      const id = 1 + (base - 0x100) * 96 + fill * 16 + rotation;
      if (codes.has(0xf0000 + id)) rotations |= 1 << rotation;
    }
    variants.push(rotations.toString(16).padStart(4, '0'));
  }
  bases.push(`    ["${base.toString(16)}", "${variants.join(' ')}"]`);
}
let count = 0;
for (const c of codes) if (c > 0xf0000 && c <= 0xf0000 + 652 * 96) ++count;

process.stdout.write(`{
  "format": "signwright.iswa2010/1",
  "description": "The symbol keys of the International SignWriting Alphabet 2010: for each base (hex), six 16-bit masks of the valid rotations (bit r: rotation r), one for each fill 0..5.",
  "source": "Derived by tools/derive_iswa2010.mjs from the character map of SuttonSignWritingLine.ttf, npm @sutton-signwriting/font-ttf (MIT, Steve Slevinski), which has a glyph for each ISWA 2010 symbol.",
  "symbolCount": ${count},
  "bases": [
${bases.join(',\n')}
  ]
}
`);
