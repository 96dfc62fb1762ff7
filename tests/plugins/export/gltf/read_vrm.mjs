// Reads a .vrm file with three.js's GLTFLoader and @pixiv/three-vrm (readers Signwright did not
// write) and prints what they found as JSON on stdout: the VRM's meta version and name, its
// humanoid bones with their node names, and the world positions of the normalized humanoid's
// bones at rest (metres); per expression, the morph targets (by name) three-vrm moves when it is
// set to 1; the lookAt's type and range maps, and where each eye bone looks (a unit vector, the
// front +Z turned as the bone turned from its rest) with the lookAt at yaw 20, pitch -10 degrees.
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
  const expressions = {};
  const manager = vrm.expressionManager;
  for (const expression of manager ? manager.expressions : []) {
    manager.resetValues();
    manager.setValue(expression.expressionName, 1.0);
    manager.update();
    const moved = {};
    vrm.scene.traverse((object) => {
      if (!object.morphTargetInfluences || !object.morphTargetDictionary) return;
      for (const [target, index] of Object.entries(object.morphTargetDictionary)) {
        const influence = object.morphTargetInfluences[index];
        if (influence > 0) moved[target] = influence;
      }
    });
    expressions[expression.expressionName] = moved;
  }
  const range = (map) => map ? {inputMaxValue: map.inputMaxValue, outputScale: map.outputScale} : null;
  const applier = vrm.lookAt ? vrm.lookAt.applier : null;
  const eyes = {};
  if (applier) {
    const rest = {};
    for (const eye of ['leftEye', 'rightEye']) {
      const node = vrm.humanoid.getRawBoneNode(eye);
      if (node) rest[eye] = node.getWorldQuaternion(new THREE.Quaternion());
    }
    vrm.lookAt.autoUpdate = false;
    vrm.lookAt.yaw = 20;
    vrm.lookAt.pitch = -10;  // three-vrm's pitch is + down
    vrm.update(0);
    vrm.scene.updateMatrixWorld(true);
    for (const [eye, before] of Object.entries(rest)) {
      const now = vrm.humanoid.getRawBoneNode(eye).getWorldQuaternion(new THREE.Quaternion());
      const turn = now.multiply(before.invert());
      const d = new THREE.Vector3(0, 0, 1).applyQuaternion(turn);
      eyes[eye] = [d.x, d.y, d.z];
    }
  }
  const lookAt = applier ? {
    type: applier.constructor.type,
    eyes,
    horizontalInner: range(applier.rangeMapHorizontalInner),
    horizontalOuter: range(applier.rangeMapHorizontalOuter),
    verticalDown: range(applier.rangeMapVerticalDown),
    verticalUp: range(applier.rangeMapVerticalUp),
  } : null;
  process.stdout.write(JSON.stringify({
    metaVersion: vrm.meta.metaVersion,
    name: vrm.meta.name,
    licenseUrl: vrm.meta.licenseUrl,
    bones,
    expressions,
    lookAt,
  }));
}, (error) => {
  process.stderr.write(`three-vrm could not read the file: ${error}\n`);
  process.exit(1);
});
