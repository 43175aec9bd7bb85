// Loads one of our files with three.js's own loaders (GLTFLoader for .glb/.gltf, BVHLoader
// for .bvh; npm package three, pinned in package-lock.json here) and samples its animation
// with three's own machinery (AnimationMixer → the tracks' interpolants: slerp for LINEAR
// rotations, GLTFCubicSplineInterpolant for CUBICSPLINE), the way a web or VR app plays it.
//
// Usage: node three-sample.mjs FILE [--skin-stride N] T1 T2 ...
// Prints JSON on stdout:
//   three        three's REVISION
//   bones        [{name, parent (index into bones, -1 at the top), rest: [x,y,z] local
//                translation before any animation}]: glTF: the skin's joints in skin
//                order; BVH: BVHLoader's bones in file order, End Sites named "ENDSITE"
//   duration     the clip's duration, s
//   times        the requested times, s
//   positions    per time, per bone, world position [x,y,z] (file units: m for glTF, cm
//                for BVH)
//   rotations    per time, per bone, local rotation [x,y,z,w]
//   skin         (glTF, with --skin-stride N > 0) every N-th vertex of each skinned mesh:
//                {bind: [[x,y,z]] as stored, joint: [first skin joint], positions: per
//                time [[x,y,z]] world position after three's skinning}
// Exit status 0, or 2 with a one-line message on stderr when the file cannot be loaded.
import fs from 'node:fs';
import path from 'node:path';
import { AnimationMixer, LoadingManager, LoopOnce, REVISION, Vector3 } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

function fail(message) {
  process.stderr.write(`three-sample: ${message}\n`);
  process.exit(2);
}

const args = process.argv.slice(2);
let skinStride = 0;
const strideAt = args.indexOf('--skin-stride');
if (strideAt >= 0) {
  skinStride = Number(args[strideAt + 1]);
  args.splice(strideAt, 2);
}
const [file, ...timeArgs] = args;
if (!file) fail('usage: three-sample.mjs FILE [--skin-stride N] T1 T2 ...');
const times = timeArgs.map(Number);
if (times.some((t) => !Number.isFinite(t))) fail(`times must be numbers: ${timeArgs.join(' ')}`);

let bytes;
try {
  bytes = fs.readFileSync(file);
} catch (e) {
  fail(`cannot read '${file}': ${e.message}`);
}

// {root, bones, clip, meshes}: the object the mixer animates, the bones in the order
// described above, the one clip, the skinned meshes.
async function loadGltf() {
  // A .gltf's buffer is fetched by three's FileLoader, and node's fetch cannot read file:
  // URLs; so the loading manager hands it the file's bytes as a data: URL instead. The
  // FileLoader reports download progress with the browser's ProgressEvent, which node 20
  // lacks: the smallest stand-in (an Event carrying the three numbers) is defined here.
  // Nothing else of a browser is needed (our files have no textures to decode).
  globalThis.ProgressEvent ??= class ProgressEvent extends Event {
    constructor(type, { lengthComputable = false, loaded = 0, total = 0 } = {}) {
      super(type);
      Object.assign(this, { lengthComputable, loaded, total });
    }
  };
  const folder = path.dirname(file);
  const manager = new LoadingManager();
  manager.setURLModifier((uri) => {
    if (uri.startsWith('data:')) return uri;
    const data = fs.readFileSync(path.resolve(folder, decodeURIComponent(uri)));
    return `data:application/octet-stream;base64,${data.toString('base64')}`;
  });
  const input = file.toLowerCase().endsWith('.glb')
    ? bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength)
    : bytes.toString('utf8');
  const gltf = await new GLTFLoader(manager).parseAsync(input, '');
  const meshes = [];
  gltf.scene.traverse((o) => { if (o.isSkinnedMesh) meshes.push(o); });
  if (meshes.length === 0) throw new Error('no skinned mesh');
  if (gltf.animations.length !== 1) throw new Error(`${gltf.animations.length} animations, expected 1`);
  return { root: gltf.scene, bones: meshes[0].skeleton.bones, clip: gltf.animations[0], meshes };
}

function loadBvh() {
  const { skeleton, clip } = new BVHLoader().parse(bytes.toString('utf8'));
  return { root: skeleton.bones[0], bones: skeleton.bones, clip, meshes: [] };
}

let loaded;
try {
  loaded = file.toLowerCase().endsWith('.bvh') ? loadBvh() : await loadGltf();
} catch (e) {
  fail(`cannot load '${file}': ${e.message ?? e}`);
}
const { root, bones, clip, meshes } = loaded;

const out = {
  three: REVISION,
  bones: bones.map((b) => ({ name: b.name, parent: bones.indexOf(b.parent), rest: b.position.toArray() })),
  duration: clip.duration,
  times,
  positions: [],
  rotations: [],
};
const skin = meshes.map((mesh) => {
  const positions = mesh.geometry.attributes.position;
  const joints = mesh.geometry.attributes.skinIndex;
  const picked = [];
  if (skinStride > 0) for (let i = 0; i < positions.count; i += skinStride) picked.push(i);
  return {
    mesh,
    picked,
    bind: picked.map((i) => [positions.getX(i), positions.getY(i), positions.getZ(i)]),
    joint: picked.map((i) => joints.getX(i)),
    positions: [],
  };
});

const mixer = new AnimationMixer(root);
const action = mixer.clipAction(clip);
// Play once and hold the last pose: the default (repeat) would wrap t = duration to 0.
action.setLoop(LoopOnce, 1);
action.clampWhenFinished = true;
const v = new Vector3();
for (const t of times) {
  action.reset().play();  // each time is sampled on its own, not after the previous one
  mixer.setTime(t);
  root.updateMatrixWorld(true);
  out.positions.push(bones.map((b) => b.getWorldPosition(v).toArray()));
  out.rotations.push(bones.map((b) => b.quaternion.toArray()));
  for (const s of skin) {
    s.positions.push(s.picked.map((i) => s.mesh.getVertexPosition(i, v).applyMatrix4(s.mesh.matrixWorld).toArray()));
  }
}
if (skinStride > 0) out.skin = skin.map(({ bind, joint, positions }) => ({ bind, joint, positions }));
process.stdout.write(JSON.stringify(out));
process.stdout.write('\n');
