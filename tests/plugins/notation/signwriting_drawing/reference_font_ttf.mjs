// Answers, for each line of FSW on standard input, the layout that @sutton-signwriting/font-ttf's
// fsw.signSvg gives it: one JSON object per line with the SVG's width, height and viewBox and,
// per symbol, its translate(x,y) and fill and line colours. Run by reference_drawing_test.cpp
// with NODE_PATH set to the build tree's npm folder.
import { createRequire } from 'node:module';
import readline from 'node:readline';

const require = createRequire(import.meta.url);
const fsw = require('@sutton-signwriting/font-ttf/fsw/fsw.js');

const lines = readline.createInterface({ input: process.stdin });
for await (const text of lines) {
  const svg = fsw.signSvg(text);
  const head = svg.match(/width="([\d.]+)" height="([\d.]+)" viewBox="([-\d. ]+)"/);
  const symbols = [];
  const group = /<g transform="translate\((-?[\d.]+),(-?[\d.]+)\)">\s*<text class="sym-fill" fill="([^"]+)"[^>]*>[^<]*<\/text>\s*<text class="sym-line" fill="([^"]+)"/g;
  for (const m of svg.matchAll(group)) symbols.push([Number(m[1]), Number(m[2]), m[3], m[4]]);
  process.stdout.write(JSON.stringify({
    width: head ? Number(head[1]) : null,
    height: head ? Number(head[2]) : null,
    viewBox: head ? head[3].split(' ').map(Number) : [],
    symbols,
  }) + '\n');
}
