// dancenet web player (data/player/page.html; include/dancenet/export/player.hpp): loads the
// embedded dances (.glb) with three.js's GLTFLoader and the embedded song into an <audio>
// element, and every frame poses the characters at audio.currentTime, so the song's clock is
// the only clock. window.dancenet is the read-only hook tests and scripts use
// (docs/export.md, "Web player").
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('dancenet-data').textContent);
const SPACING = 1.5;  // metres between the places of characters standing side by side
const TINTS = ['#e0b040', '#40c0a0', '#b080f0', '#f08060', '#70a0ff', '#a0d050'];

function bytes(b64) {
  const text = atob(b64);
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
  return out;
}

const audio = document.getElementById('song');
audio.src = URL.createObjectURL(new Blob([bytes(data.audio)], { type: 'audio/ogg' }));
const metadata = new Promise((resolve, reject) => {
  audio.addEventListener('loadedmetadata', resolve, { once: true });
  audio.addEventListener('error', () => reject(new Error('the embedded song cannot be decoded')), { once: true });
});

// ---- scene: floor, lights, shadows, orbit camera ----
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.shadowMap.enabled = true;
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color('#2a2f38');
scene.fog = new THREE.Fog('#2a2f38', 10, 26);  // the floor fades into the background
scene.add(new THREE.HemisphereLight(0xffffff, 0x50555e, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.position.set(2.5, 6, 4);
sun.castShadow = true;
sun.shadow.mapSize.set(2048, 2048);
Object.assign(sun.shadow.camera, { left: -5, right: 5, top: 5, bottom: -5, near: 0.5, far: 20 });
scene.add(sun, sun.target);
const floor = new THREE.Mesh(new THREE.PlaneGeometry(30, 30), new THREE.MeshStandardMaterial({ color: '#5a606a', roughness: 0.9 }));
floor.rotation.x = -Math.PI / 2;
floor.receiveShadow = true;
scene.add(floor);
const grid = new THREE.GridHelper(30, 30, '#7a808a', '#6a707a');
grid.position.y = 0.001;
scene.add(grid);

const n = data.dancers.length;
const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 100);
camera.position.set(0, 1.4, 4.2 + 0.9 * (n - 1));
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0.9, 0);
controls.enableDamping = false;
controls.update();

function resize() {
  renderer.setSize(view.clientWidth, view.clientHeight);
  camera.aspect = view.clientWidth / Math.max(1, view.clientHeight);
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// ---- the characters ----
const dancers = [];  // { label, offset, bones, action, mixer, tag, path }

// Where the camera looks while a dance travels: the pelvis's floor position averaged over
// ±1 s (a steady camera, not one that sways with every step), every 0.1 s of the clip.
function followPath(clip) {
  const track = clip.tracks.find((k) => k.name.endsWith('.position'));
  const keys = track.times.length, sum = [[0, 0]];
  for (let k = 0; k < keys; ++k) sum.push([sum[k][0] + track.values[3 * k], sum[k][1] + track.values[3 * k + 2]]);
  const key = (t) => Math.min(keys - 1, Math.max(0, Math.round((t / clip.duration) * (keys - 1))));
  const path = [];
  for (let s = 0; s <= Math.ceil(clip.duration * 10); ++s) {
    const lo = key(s / 10 - 1), hi = key(s / 10 + 1), n = hi - lo + 1;
    path.push([(sum[hi + 1][0] - sum[lo][0]) / n, (sum[hi + 1][1] - sum[lo][1]) / n]);
  }
  return path;
}
async function loadDancer(d, i) {
  const gltf = await new GLTFLoader().parseAsync(bytes(d.glb).buffer, '');
  const holder = new THREE.Group();
  // Each dance is centred on its place on the floor (its mean pelvis position there).
  holder.position.set((i - (n - 1) / 2) * SPACING - d.centre[0], 0, -d.centre[1]);
  holder.add(gltf.scene);
  scene.add(holder);
  let bones = null;
  gltf.scene.traverse((o) => {
    if (!o.isMesh) return;
    o.castShadow = true;
    o.frustumCulled = false;  // the bind-pose bounds do not follow the dance
    if (o.isSkinnedMesh) bones = o.skeleton.bones;
    if (n > 1 && o.material.name === 'centre') {
      o.material = o.material.clone();
      o.material.color.set(TINTS[i % TINTS.length]);
    }
  });
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  let tag = null;
  if (n > 1) {
    tag = document.createElement('div');
    tag.className = 'label';
    tag.textContent = d.label;
    tag.style.background = TINTS[i % TINTS.length];
    tag.style.color = '#111';
    view.appendChild(tag);
  }
  dancers[i] = { label: d.label, offset: holder.position.toArray(), bones, action, mixer, tag, path: followPath(action.getClip()) };
}

// Every character at song time t (clamped to its dance: before it, its first pose; after
// it, its last).
function pose(t) {
  for (const d of dancers) {
    d.action.enabled = true;
    d.action.paused = false;
    d.action.time = Math.min(Math.max(t, 0), d.action.getClip().duration);
    d.mixer.update(0);
  }
  scene.updateMatrixWorld(true);
}

// The orbit camera (and the sun's shadow) follow the dancers' mean smoothed path; the user's
// view angle and distance stay as they set them.
const look = new THREE.Vector3();
function follow(t) {
  look.set(0, 0.9, 0);
  for (const d of dancers) {
    const at = Math.min(Math.max(t * 10, 0), d.path.length - 1), k = Math.floor(at), f = at - k, k1 = Math.min(k + 1, d.path.length - 1);
    look.x += (d.path[k][0] * (1 - f) + d.path[k1][0] * f + d.offset[0]) / dancers.length;
    look.z += (d.path[k][1] * (1 - f) + d.path[k1][1] * f + d.offset[2]) / dancers.length;
  }
  camera.position.add(look).sub(controls.target);
  controls.target.copy(look);
  sun.target.position.copy(look);
  sun.position.set(look.x + 2.5, 6, look.z + 4);
}

// ---- controls: play/pause, speed, timeline with beat and bar marks ----
const playButton = document.getElementById('play');
const speed = document.getElementById('speed');
const timeline = document.getElementById('timeline');
const clock = document.getElementById('clock');
const length = () => (Number.isFinite(audio.duration) ? audio.duration : data.song_seconds);
const fmt = (t) => `${Math.floor(t / 60)}:${(t % 60).toFixed(1).padStart(4, '0')}`;

function toggle() {
  if (audio.paused) audio.play().catch((e) => console.warn('dancenet: cannot play:', e.message));
  else audio.pause();
}
playButton.addEventListener('click', toggle);
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space') { e.preventDefault(); toggle(); }
});
audio.addEventListener('play', () => { playButton.textContent = 'Pause'; });
audio.addEventListener('pause', () => { playButton.textContent = 'Play'; });
speed.addEventListener('change', () => { audio.playbackRate = Number(speed.value); });

// The count a dancer says on the beat at or before t: its place in the phrase, from 1 (a phrase
// of two bars of 4/4 counts 1 to 8); 0 before the first beat or for a song without bars.
const countLabel = document.getElementById('count');
function countAt(t) {
  const beats = data.beats;
  let lo = 0, hi = beats.length;  // the first beat after t
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (beats[mid] <= t) lo = mid + 1; else hi = mid;
  }
  return lo > 0 && lo - 1 < data.beat_in_phrase.length ? data.beat_in_phrase[lo - 1] + 1 : 0;
}

function drawTimeline(t) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.round(timeline.clientWidth * dpr), h = Math.round(timeline.clientHeight * dpr);
  if (timeline.width !== w || timeline.height !== h) { timeline.width = w; timeline.height = h; }
  const g = timeline.getContext('2d');
  const x = (s) => (s / length()) * w;
  g.fillStyle = '#262b33';
  g.fillRect(0, 0, w, h);
  g.fillStyle = '#3b4656';
  g.fillRect(0, 0, x(t), h);
  g.fillStyle = '#8d96a3';
  for (const b of data.beats) g.fillRect(Math.round(x(b)), h * 0.6, Math.max(1, dpr), h * 0.4);
  g.fillStyle = '#e8e8e8';
  for (const b of data.downbeats) g.fillRect(Math.round(x(b)), h * 0.2, Math.max(1, 2 * dpr), h * 0.8);
  g.fillStyle = '#ffd27f';
  for (const b of data.phrase_starts) g.fillRect(Math.round(x(b)), 0, Math.max(1, 2 * dpr), h);
  g.fillStyle = '#4fd8ff';  // the playhead: a colour no mark uses
  g.fillRect(Math.round(x(t)) - dpr, 0, 2 * dpr, h);
}
function seekFromPointer(e) {
  const r = timeline.getBoundingClientRect();
  audio.currentTime = Math.min(Math.max((e.clientX - r.left) / r.width, 0), 1) * length();
}
timeline.addEventListener('pointerdown', (e) => { timeline.setPointerCapture(e.pointerId); seekFromPointer(e); });
timeline.addEventListener('pointermove', (e) => { if (timeline.hasPointerCapture(e.pointerId)) seekFromPointer(e); });

const head = new THREE.Vector3();
function placeLabels() {
  for (const d of dancers) {
    if (!d.tag) continue;
    const top = d.bones.find((b) => /head/i.test(b.name)) || d.bones[d.bones.length - 1];
    top.getWorldPosition(head);
    head.y += 0.3;
    head.project(camera);
    d.tag.style.left = `${((head.x + 1) / 2) * view.clientWidth}px`;
    d.tag.style.top = `${((1 - head.y) / 2) * view.clientHeight}px`;
  }
}

function frame() {
  const t = audio.currentTime;  // the song's clock drives everything
  pose(t);
  follow(t);
  controls.update();
  placeLabels();
  drawTimeline(t);
  const count = countAt(t);
  countLabel.textContent = count ? String(count) : '';
  clock.textContent = `${fmt(t)} / ${fmt(length())}`;
  renderer.render(scene, camera);
}

document.getElementById('title').textContent = n > 1 ? `${data.title} · ${data.dancers.map((d) => d.label).join(' | ')}` : data.title;
const ready = Promise.all([metadata, ...data.dancers.map(loadDancer)]).then(() => {
  frame();
  renderer.setAnimationLoop(frame);
});
ready.catch((e) => console.error('dancenet:', e.message));

// ---- the read-only hook for tests and scripts ----
const positions = new THREE.Vector3();
window.dancenet = Object.freeze({
  ready,  // resolves once the characters and the song are loaded
  get duration() { return audio.duration; },  // the song's, from the audio element
  get time() { return audio.currentTime; },
  get speed() { return audio.playbackRate; },  // 1 or 0.5, as the speed menu sets it
  get dancers() {
    return dancers.map((d) => ({ label: d.label, offset: d.offset.slice(), joints: d.bones.map((b) => b.name) }));
  },
  beats: Object.freeze(data.beats.slice()),
  downbeats: Object.freeze(data.downbeats.slice()),
  phraseStarts: Object.freeze(data.phrase_starts.slice()),
  get count() { return countAt(audio.currentTime); },  // what the count shows (0: nothing)
  // Moves the song to t seconds, poses and draws the scene there; resolves to the song time.
  seek(t) {
    return new Promise((resolve) => {
      audio.addEventListener('seeked', () => { frame(); resolve(audio.currentTime); }, { once: true });
      audio.currentTime = t;
    });
  },
  // Dancer i's joints (skin order) as [x, y, z] in metres in the scene (its offset included).
  boneWorldPositions(i = 0) {
    return dancers[i].bones.map((b) => b.getWorldPosition(positions).toArray());
  },
});
