// Reads a .vrm file with three.js's GLTFLoader and @pixiv/three-vrm (readers Signwright did not
// write) and prints what they found as JSON on stdout: the VRM's meta version and name, its
// humanoid bones with their node names, and the world positions of the normalized humanoid's
// bones at rest (metres).
//   node read_vrm.mjs <node_modules folder> <file>
import fs from 'node:fs';
import path from 'node:path';
import {pathToFileURL} from 'node:url';

const [modules, file] = process.argv.slice(2);
if (!modules || !file) {
  process.stderr.write('usage: node read_vrm.mjs <node_modules folder> <file>\n');
  process.exit(2);
}
const from = (p) => import(pathToFileURL(path.join(modules, p)).href);
const THREE = await from('three/build/three.module.js');
const {GLTFLoader} = await from('three/examples/jsm/loaders/GLTFLoader.js');
const {VRMLoaderPlugin} = await from('@pixiv/three-vrm/lib/three-vrm.module.js');

const bytes = fs.readFileSync(file);
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
const loader = new GLTFLoader();
loader.register((parser) => new VRMLoaderPlugin(parser));
loader.parse(buffer, '', (gltf) => {
  const vrm = gltf.userData.vrm;
  if (!vrm) {
    process.stderr.write('three-vrm found no VRM in the file\n');
    process.exit(1);
  }
  vrm.scene.updateMatrixWorld(true);
  const bones = {};
  for (const [name, bone] of Object.entries(vrm.humanoid.humanBones)) {
    if (!bone || !bone.node) continue;
    const p = new THREE.Vector3();
    bone.node.getWorldPosition(p);
    bones[name] = {node: bone.node.name, position: [p.x, p.y, p.z]};
  }
  process.stdout.write(JSON.stringify({
    metaVersion: vrm.meta.metaVersion,
    name: vrm.meta.name,
    licenseUrl: vrm.meta.licenseUrl,
    bones,
  }));
}, (error) => {
  process.stderr.write(`three-vrm could not read the file: ${error}\n`);
  process.exit(1);
});
