// The world matrices three.js's AnimationMixer gives a glb's nodes at given times.
// usage: node animation.mjs FILE.glb T1 T2 ...; prints {"times": [...], "nodes":
//   {glTF node index: [16 numbers, column-major, per time]}} (three.js in Node: no
//   rendering; three.js renames nodes, so they are known by the loader's associations).
import { readFileSync } from "node:fs";
import { AnimationMixer, LoopOnce } from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";

const [file, ...times] = process.argv.slice(2);
const data = readFileSync(file);
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const gltf = await new Promise((ok, fail) => new GLTFLoader().parse(buffer, "", ok, fail));
const mixer = new AnimationMixer(gltf.scene);
for (const clip of gltf.animations) {   // played once and held: t = the end is the last keyframe
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce);
  action.clampWhenFinished = true;
  action.play();
}
const nodes = {};
for (const t of times.map(Number)) {
  mixer.setTime(t);
  gltf.scene.updateMatrixWorld(true);
  gltf.scene.traverse((o) => {
    const index = gltf.parser.associations.get(o)?.nodes;
    if (index !== undefined) (nodes[index] ||= []).push(Array.from(o.matrixWorld.elements));
  });
}
console.log(JSON.stringify({ times: times.map(Number), clips: gltf.animations.length, nodes }));
