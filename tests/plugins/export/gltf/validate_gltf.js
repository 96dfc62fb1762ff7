// Validates a .glb or .gltf file with the Khronos glTF validator and prints its report as JSON
// on stdout: node validate_gltf.js <node_modules folder> <file>
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, file] = process.argv.slice(2);
if (!modules || !file) {
  process.stderr.write('usage: node validate_gltf.js <node_modules folder> <file>\n');
  process.exit(2);
}
const validator = require(path.join(modules, 'gltf-validator'));
const bytes = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(bytes, {uri: path.basename(file), maxIssues: 0, writeTimestamp: false})
  .then((report) => process.stdout.write(JSON.stringify(report)))
  .catch((error) => {
    process.stderr.write(`validation failed: ${error}\n`);
    process.exit(1);
  });
