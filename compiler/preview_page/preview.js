// The preview page: a three.js view of the scene's glb, its POV-Ray render, its params
// and diagnostics, all following the server's event stream (one JSON state per change).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';

const token = document.querySelector('meta[name="gencompile-token"]').content;
const auth = `token=${encodeURIComponent(token)}`;
const $ = (id) => document.getElementById(id);

// ------------------------------------------------------------------ 3D view
const view = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x20242a);
const camera = new THREE.PerspectiveCamera(50, 4 / 3, 0.01, 1000);
const controls = new OrbitControls(camera, renderer.domElement);
// Two environments: the scene's own ambient light (uniform, of the radiance the glb's
// `extras.ambient` gives, as POV-Ray's ambient term lights a surface: the default), and
// three.js's studio RoomEnvironment, brighter, for looking at metals' shapes.
const pmrem = new THREE.PMREMGenerator(renderer);
const studio = pmrem.fromScene(new RoomEnvironment(), 0.04).texture;
const white = new THREE.Scene();
white.background = new THREE.Color(1, 1, 1);
const uniform = pmrem.fromScene(white).texture;
let sceneAmbient = 0.1;
const loader = new GLTFLoader();
let model = null;
let wantedView = null;

function draw() { renderer.render(scene, camera); }
controls.addEventListener('change', draw);

function resize() {
  const w = Math.max(view.clientWidth, 1), h = Math.max(view.clientHeight, 1);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  draw();
}
new ResizeObserver(resize).observe(view);

function setEnvironment() {
  const useStudio = $('environment').checked;
  scene.environment = useStudio ? studio : uniform;
  scene.environmentIntensity = useStudio ? 1 : sceneAmbient;
  draw();
}
$('environment').addEventListener('change', setEnvironment);
setEnvironment();

// The scene's own camera (the glb's first), looking at the point of its view axis
// nearest the model's centre, which becomes the orbit's centre.
function resetCamera() {
  if (!model) return;
  model.updateWorldMatrix(true, true);
  const box = new THREE.Box3().setFromObject(model);
  const centre = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
  const size = box.isEmpty() ? 1 : box.getSize(new THREE.Vector3()).length();
  let sceneCamera = null;
  model.traverse((o) => { if (!sceneCamera && o.isPerspectiveCamera) sceneCamera = o; });
  if (sceneCamera) {
    camera.position.setFromMatrixPosition(sceneCamera.matrixWorld);
    camera.quaternion.setFromRotationMatrix(sceneCamera.matrixWorld);
    camera.fov = sceneCamera.fov;
  } else {
    camera.position.copy(centre).add(new THREE.Vector3(0, 0, 1.5 * size));
    camera.lookAt(centre);
  }
  const dir = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
  let d = centre.clone().sub(camera.position).dot(dir);
  if (!(d > 1e-6)) d = size || 1;
  controls.target.copy(camera.position).addScaledVector(dir, d);
  camera.far = 4 * (camera.position.distanceTo(centre) + size);
  camera.near = camera.far / 1e5;
  camera.updateProjectionMatrix();
  controls.update();
  draw();
}
$('reset-camera').addEventListener('click', resetCamera);

function dispose(root) {
  root.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    for (const m of [].concat(o.material || [])) m.dispose();
  });
}

async function loadView(v) {
  wantedView = v.build;
  const response = await fetch(`/file/view.glb?${auth}&v=${v.build}`);
  if (!response.ok || wantedView !== v.build) return;
  const data = await response.arrayBuffer();
  loader.parse(data, '', (gltf) => {
    if (wantedView !== v.build) return;
    const first = model === null;
    if (model) { scene.remove(model); dispose(model); }
    model = gltf.scene;
    const ambient = (gltf.parser.json.scenes[0].extras || {}).ambient || [0, 0, 0];
    sceneAmbient = (ambient[0] + ambient[1] + ambient[2]) / 3;
    scene.add(model);
    setEnvironment();
    if (first) resetCamera();
    draw();
    view.dataset.build = String(v.build);
    $('view-time').textContent = `compiled in ${v.seconds.toFixed(2)} s`;
  }, (err) => { $('diagnostics').textContent += `\nthe 3D view could not load the glb: ${err}`; });
}

// ------------------------------------------------------------------ render
const image = $('render');
let shownRender = '';
function showRender(r) {
  const key = `${r.build}-${r.stage}`;
  if (key === shownRender) return;
  shownRender = key;
  const next = new Image();
  next.onload = () => {
    if (shownRender !== key) return;
    image.src = next.src;
    image.dataset.build = String(r.build);
    image.dataset.stage = r.stage;
    $('render-time').textContent = `${r.stage} ${r.width}x${r.height} in ${r.seconds.toFixed(2)} s`;
  };
  next.src = `/file/render.png?${auth}&v=${key}`;
}

// ------------------------------------------------------------------ params
const form = $('params');
let formKey = '';
const timers = {};

function sendParams(changes) {
  fetch(`/params?${auth}`, { method: 'POST', headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(changes) });
}

function valueText(v) { return Array.isArray(v) ? `[${v.join(', ')}]` : String(v); }

function buildParams(params) {
  const key = JSON.stringify(params.map((p) => [p.name, p.kind, p.min, p.max, p.step]));
  if (key !== formKey) {
    formKey = key;
    form.replaceChildren();
    for (const p of params) {
      const label = document.createElement('label');
      label.append(Object.assign(document.createElement('span'), { textContent: p.name }));
      const input = document.createElement('input');
      input.name = p.name;
      if (p.kind === 'slider') {
        Object.assign(input, { type: 'range', min: p.min, max: p.max, step: p.step });
        const out = document.createElement('output');
        input.addEventListener('input', () => {
          out.textContent = input.value;
          clearTimeout(timers[p.name]);
          timers[p.name] = setTimeout(() => sendParams({ [p.name]: input.value }), 120);
        });
        label.append(input, out);
      } else {
        input.type = 'text';
        input.addEventListener('change', () => sendParams({ [p.name]: input.value }));
        label.append(input);
      }
      form.append(label);
    }
    if (params.length) {
      const reset = Object.assign(document.createElement('button'),
        { type: 'button', textContent: 'Reset params to the scene' });
      reset.addEventListener('click', () =>
        sendParams(Object.fromEntries(params.map((p) => [p.name, null]))));
      form.append(reset);
    }
  }
  for (const p of params) {
    const input = form.elements[p.name];
    if (!input || document.activeElement === input) continue;
    input.value = p.set ?? valueText(p.value);
    const out = input.parentElement.querySelector('output');
    if (out) out.textContent = valueText(p.value);
  }
}

// ------------------------------------------------------------------ state
for (const a of document.querySelectorAll('[data-export]')) {
  a.href = `/export/${a.dataset.export}?${auth}`;
}

let shownView = null;
function apply(state) {
  $('scene-name').textContent = state.scene;
  const status = $('status');
  status.className = `status ${state.status}`;
  status.textContent = state.status === 'error'
    ? 'error (showing the last good view)' : state.status;
  const diagnostics = $('diagnostics');
  diagnostics.textContent = state.diagnostics || (state.status === 'error' ? '' : 'no problems');
  diagnostics.className = `diagnostics ${state.status === 'error' ? 'error' : ''}`;
  $('command').textContent = state.command;
  if (state.params) buildParams(state.params);
  const background = new THREE.Color(0x20242a);
  if (state.background) background.setRGB(...state.background, THREE.SRGBColorSpace);
  if (!background.equals(scene.background)) {
    scene.background = background;
    view.style.background = `#${background.getHexString()}`;
    draw();
  }
  if (state.view && state.view.build !== shownView) {
    shownView = state.view.build;
    loadView(state.view);
  }
  if (state.render) showRender(state.render);
  document.body.dataset.version = String(state.version);
}

const events = new EventSource(`/events?${auth}`);
events.onmessage = (e) => apply(JSON.parse(e.data));
events.onerror = () => { $('status').textContent = 'disconnected (retrying)'; };
