// Answers, for each line of FSW on standard input, what @sutton-signwriting/core makes of it: one
// JSON object per line with its SWU, the SWU converted back, the parsed sign and the ISWA 2010
// symbol ID of each spatial symbol's base (convert.key2symid). Run by
// reference_test.cpp with NODE_PATH set to the build tree's npm folder.
import { createRequire } from 'node:module';
import readline from 'node:readline';

const require = createRequire(import.meta.url);
const core = require('@sutton-signwriting/core');

const lines = readline.createInterface({ input: process.stdin });
for await (const fsw of lines) {
  const swu = core.convert.fsw2swu(fsw);
  const sign = core.fsw.parse.sign(fsw);
  process.stdout.write(JSON.stringify({
    swu,
    back: core.convert.swu2fsw(swu),
    sequence: sign.sequence || [],
    box: sign.box || '',
    max: sign.max || [],
    spatials: (sign.spatials || []).map(s => [s.symbol, s.coord[0], s.coord[1]]),
    style: sign.style || '',
    baseSymids: (sign.spatials || []).map(s => core.convert.key2symid(s.symbol.slice(0, 4))),
  }) + '\n');
}
