// The page: the simulation (WebAssembly), its three.js view, the controls, the live plots, and
// the test hook window.trotDemo.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './main.css';
import init, { KernelBench, RobotModel, Simulation } from '../pkg/trot_wasm.js';

const PLOT_WINDOW = 20; // seconds of history in the plots
const FRAME_BUDGET = 0.04; // at most this much computing per animation frame (s)
const MAX_FRAME_STEP = 0.25; // at most this much simulated time per animation frame (s)
const PAPER_SMC = [30, 1500, 30, 150];

const $ = (id) => document.getElementById(id);

await init({ module_or_path: new URL('./trot_wasm_bg.wasm', import.meta.url) });

const params = new URLSearchParams(location.search);
const sim = new Simulation(params.get('terrain') ?? 'flat');
let paused = params.has('paused');

// ---------------------------------------------------------------- messages

let messageTimer = 0;
function say(text, kind = 'warn', sticky = false) {
  const el = $('message');
  el.textContent = text;
  el.className = `line ${kind}`;
  clearTimeout(messageTimer);
  if (!sticky) messageTimer = setTimeout(() => { el.textContent = ''; }, 6000);
}

/** Runs a simulation call from a control; a refusal is shown on the page. */
function attempt(action) {
  try {
    action();
    return true;
  } catch (e) {
    say(e.message, 'error');
    return false;
  }
}

// ---------------------------------------------------------------- the 3D view

/** Whether WebGL is rendered in software (SwiftShader, llvmpipe: headless tests, no GPU). */
function softwareWebGL() {
  const gl = document.createElement('canvas').getContext('webgl2');
  const info = gl?.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  gl?.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

const canvas = $('scene');
// Multisampling costs a software renderer more than everything else in the frame.
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !softwareWebGL() });
renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
renderer.shadowMap.enabled = true;
renderer.shadowMap.type = THREE.PCFShadowMap;

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xcfdbe6);
scene.fog = new THREE.Fog(0xcfdbe6, 25, 70);

const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 200);
camera.up.set(0, 0, 1); // the simulation's world is z-up
const controls = new OrbitControls(camera, canvas);
controls.enablePan = false;
controls.minDistance = 1.2;
controls.maxDistance = 15;
controls.maxPolarAngle = Math.PI * 0.49;

scene.add(new THREE.HemisphereLight(0xf2f6ff, 0x6b6355, 1.4));
const sun = new THREE.DirectionalLight(0xffffff, 2.2);
sun.castShadow = true;
sun.shadow.mapSize.set(1024, 1024);
Object.assign(sun.shadow.camera, { left: -4, right: 4, top: 4, bottom: -4, near: 0.5, far: 30 });
sun.shadow.bias = -0.0005;
scene.add(sun, sun.target);
const SUN_OFFSET = new THREE.Vector3(4, -3, 9);

function checkerTexture() {
  const c = document.createElement('canvas');
  c.width = c.height = 256;
  const g = c.getContext('2d');
  const colors = ['#dfe3e6', '#c8cfd5'];
  for (let i = 0; i < 2; i++) {
    for (let j = 0; j < 2; j++) {
      g.fillStyle = colors[(i + j) % 2];
      g.fillRect(i * 128, j * 128, 128, 128);
    }
  }
  g.strokeStyle = 'rgba(70, 80, 90, 0.35)';
  g.lineWidth = 2;
  g.strokeRect(0, 0, 256, 256);
  const texture = new THREE.CanvasTexture(c);
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.anisotropy = renderer.capabilities.getMaxAnisotropy();
  return texture;
}
const groundTexture = checkerTexture();

/** A ground plane of `length` x `width` metres, 1 m checks, centred at its origin. */
function groundPlane(length, width, color = 0xffffff) {
  const texture = groundTexture.clone();
  texture.repeat.set(length / 2, width / 2);
  texture.needsUpdate = true;
  const material = new THREE.MeshStandardMaterial({ map: texture, color, roughness: 0.95 });
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(length, width), material);
  mesh.receiveShadow = true;
  return mesh;
}

let ground = null;
function buildGround(terrain) {
  if (ground) {
    scene.remove(ground);
    ground.traverse((o) => { o.geometry?.dispose(); o.material?.map?.dispose(); o.material?.dispose(); });
  }
  ground = new THREE.Group();
  const [far, width] = [200, 200];
  if (terrain.type === 'slope') {
    const { start, angle } = terrain;
    const flat = groundPlane(start + far, width);
    flat.position.set((start - far) / 2, 0, 0);
    const slope = groundPlane(far, width, 0xf0dfb4); // tinted, so that the slope shows
    slope.rotation.y = -angle; // rises along +x
    slope.position.set(start + (far / 2) * Math.cos(angle), 0, (far / 2) * Math.sin(angle));
    ground.add(flat, slope);
  } else {
    ground.add(groundPlane(2 * far, width));
  }
  scene.add(ground);
}

const materials = {
  torso: new THREE.MeshStandardMaterial({ color: 0x2f67b1, roughness: 0.55, metalness: 0.25 }),
  hip: new THREE.MeshStandardMaterial({ color: 0x8796a6, roughness: 0.5, metalness: 0.4 }),
  leg: new THREE.MeshStandardMaterial({ color: 0x4c535b, roughness: 0.6, metalness: 0.3 }),
  foot: new THREE.MeshStandardMaterial({ color: 0x1d1f22, roughness: 0.9 }),
  load: new THREE.MeshStandardMaterial({ color: 0xc98a43, roughness: 0.8 }),
};

function materialOf(name) {
  if (name.endsWith('_foot')) return materials.foot;
  if (name.endsWith('_hip')) return materials.hip;
  if (name.includes('torso') || name.includes('base') || name.includes('trunk')) return materials.torso;
  return materials.leg;
}

function geometryOf(shape) {
  switch (shape.type) {
    case 'box':
      return new THREE.BoxGeometry(...shape.size);
    case 'cylinder':
      // three's cylinders run along y, URDF's along z.
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 28).rotateX(Math.PI / 2);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 20, 14);
    default:
      return null;
  }
}

const description = sim.scene();
const links = description.links.map((name) => {
  const group = new THREE.Group();
  group.name = name;
  group.matrixAutoUpdate = false;
  scene.add(group);
  return group;
});
for (const s of description.shapes) {
  const geometry = geometryOf(s.shape);
  if (!geometry) continue;
  const mesh = new THREE.Mesh(geometry, materialOf(s.name));
  mesh.matrixAutoUpdate = false;
  mesh.matrix.fromArray(s.placement);
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  links[s.link].add(mesh);
}
const load = new THREE.Group();
load.matrixAutoUpdate = false;
{
  const box = new THREE.BoxGeometry(...description.load.size);
  const mesh = new THREE.Mesh(box, materials.load);
  mesh.castShadow = mesh.receiveShadow = true;
  const edges = new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: 0x5b3a16 }));
  load.add(mesh, edges);
}
scene.add(load);
buildGround(description.terrain);

const torso = new THREE.Vector3();
const CAMERA_OFFSET = new THREE.Vector3(-2.6, -3.6, 1.5);
function placeBodies() {
  const m = sim.transforms();
  for (let i = 0; i < links.length; i++) {
    links[i].matrix.fromArray(m, 16 * i);
    links[i].matrixWorldNeedsUpdate = true;
  }
  const k = 16 * links.length;
  load.visible = m[k + 15] !== 0;
  if (load.visible) {
    load.matrix.fromArray(m, k);
    load.matrixWorldNeedsUpdate = true;
  }
  torso.set(m[12], m[13], m[14]);
}

function resetCamera() {
  placeBodies();
  controls.target.copy(torso);
  camera.position.copy(torso).add(CAMERA_OFFSET);
  controls.update();
}

const offset = new THREE.Vector3();
function render() {
  placeBodies();
  offset.subVectors(camera.position, controls.target);
  controls.target.copy(torso);
  camera.position.copy(torso).add(offset);
  controls.update();
  sun.position.copy(torso).add(SUN_OFFSET);
  sun.target.position.copy(torso);
  renderer.render(scene, camera);
}

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas.parentElement;
  if (w === 0 || h === 0) return;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}

// ---------------------------------------------------------------- plots

const SAMPLE_WIDTH = description.sampleWidth;
const history = { t: [], z: [], zDes: [], mass: [], massTrue: [], vxError: [], vyError: [] };
const KEYS = ['t', 'z', 'zDes', 'mass', 'massTrue', 'vxError', 'vyError'];

function plot(el, series, range) {
  const opts = {
    width: 300,
    height: 120,
    legend: { live: false },
    cursor: { show: false },
    scales: { x: { time: false }, ...(range ? { y: { range } } : {}) },
    axes: [{ size: 24, font: '11px system-ui' }, { size: 48, font: '11px system-ui' }],
    series: [{ label: 't (s)' }, ...series],
  };
  return new uPlot(opts, [[], ...series.map(() => [])], el);
}
const plots = [
  { el: $('plot-height'), keys: ['z', 'zDes'], chart: plot($('plot-height'), [{ label: 'z', stroke: '#2f67b1', width: 1.5 }, { label: 'desired', stroke: '#888', dash: [6, 4] }]) },
  { el: $('plot-mass'), keys: ['mass', 'massTrue'], chart: plot($('plot-mass'), [{ label: 'estimate', stroke: '#c0392b', width: 1.5 }, { label: 'true', stroke: '#555', dash: [6, 4] }]) },
  { el: $('plot-vx'), keys: ['vxError'], chart: plot($('plot-vx'), [{ label: 'command − actual', stroke: '#16a085', width: 1.2 }]) },
  { el: $('plot-vy'), keys: ['vyError'], chart: plot($('plot-vy'), [{ label: 'command − actual', stroke: '#8e44ad', width: 1.2 }]) },
];

function takeSamples() {
  const s = sim.takeSamples();
  for (let i = 0; i + SAMPLE_WIDTH <= s.length; i += SAMPLE_WIDTH) {
    KEYS.forEach((key, k) => history[key].push(s[i + k]));
  }
  const t = history.t;
  if (t.length && t[t.length - 1] - t[0] > PLOT_WINDOW * 1.2) {
    const cut = t.findIndex((x) => x >= t[t.length - 1] - PLOT_WINDOW);
    for (const key of KEYS) history[key].splice(0, cut);
  }
}

function clearHistory() {
  sim.takeSamples();
  for (const key of KEYS) history[key].length = 0;
}

function drawPlots() {
  for (const p of plots) p.chart.setData([history.t, ...p.keys.map((k) => history[k])]);
}

function resizePlots() {
  for (const p of plots) {
    const w = p.el.parentElement.clientWidth;
    const h = p.el.parentElement.clientHeight - 18;
    if (w > 0 && h > 40) p.chart.setSize({ width: w, height: h - 28 });
  }
}

// ---------------------------------------------------------------- speed

/** Sums of simulated time, compute time and wall time, forgetting over about two seconds. */
const speed = { sim: 0, cpu: 0, wall: 0 };
function account(simulated, cpu, wall) {
  const keep = Math.exp(-wall / 2);
  speed.sim = speed.sim * keep + simulated;
  speed.cpu = speed.cpu * keep + cpu;
  speed.wall = speed.wall * keep + wall;
}
const capacity = () => (speed.cpu > 0 ? speed.sim / speed.cpu : null);

function showSpeed(state) {
  const cap = capacity();
  const pace = speed.wall > 0 ? speed.sim / speed.wall : 0;
  const parts = [`t = ${state.t.toFixed(2)} s`];
  parts.push(paused ? 'paused' : `running at ${pace.toFixed(2)}× real time`);
  if (cap) parts.push(`the simulation alone runs at ${cap.toFixed(1)}× real time`);
  $('speed').textContent = parts.join(' · ');
}

// ---------------------------------------------------------------- controls

function syncControls(state) {
  const chosen = state.pendingController ?? state.controller;
  for (const r of document.querySelectorAll('input[name=controller]')) r.checked = r.value === chosen;
  for (const r of document.querySelectorAll('input[name=terrain]')) r.checked = r.value === sim.terrain;
  $('pending').textContent = state.pendingController ? `${state.pendingController === 'vmc' ? 'VMC' : 'CD+SMC'} takes over at the next trot cycle` : '';
  const carried = state.loadCarried;
  $('drop').disabled = carried || state.fallen;
  $('remove').disabled = !carried || state.fallen;
  $('pause').textContent = paused ? 'Resume' : 'Pause';
  $('vx-out').textContent = Number($('vx').value).toFixed(2);
  $('vy-out').textContent = Number($('vy').value).toFixed(2);
  $('mass-out').textContent = $('mass').value;
  if (state.fallen) say(state.fault ? `Stopped: ${state.fault}. Press Reset.` : 'The vehicle has fallen. Press Reset.', 'error', true);
}

function showSmc() {
  const [lambda, eta, D, gamma] = sim.smcParams();
  $('lambda').value = lambda;
  $('eta').value = eta;
  $('D').value = D;
  $('gamma').value = gamma;
}

function applySmc(values) {
  sim.setSmcParams(...values);
  showSmc();
}

function afterRestart() {
  dirty = true;
  clearHistory();
  $('message').textContent = '';
  resetCamera();
  speed.sim = speed.cpu = speed.wall = 0;
}

function setCommandFromSliders() {
  attempt(() => sim.setCommand(Number($('vx').value), Number($('vy').value)));
}

$('vx').value = sim.state().vxTarget;
$('vy').value = sim.state().vyTarget;
$('vx').addEventListener('input', setCommandFromSliders);
$('vy').addEventListener('input', setCommandFromSliders);
for (const r of document.querySelectorAll('input[name=controller]')) {
  r.addEventListener('change', () => attempt(() => sim.setController(r.value)));
}
for (const r of document.querySelectorAll('input[name=terrain]')) {
  r.addEventListener('change', () => {
    if (attempt(() => sim.setTerrain(r.value))) {
      buildGround(sim.scene().terrain);
      afterRestart();
    }
  });
}
$('mass').addEventListener('input', () => { $('mass-out').textContent = $('mass').value; });
$('drop').addEventListener('click', () => attempt(() => sim.dropLoad(Number($('mass').value))));
$('remove').addEventListener('click', () => attempt(() => sim.removeLoad()));
$('pause').addEventListener('click', () => { paused = !paused; });
$('reset').addEventListener('click', () => { if (attempt(() => sim.reset())) afterRestart(); });
$('smc-apply').addEventListener('click', () => attempt(() => applySmc(['lambda', 'eta', 'D', 'gamma'].map((id) => Number($(id).value)))));
$('smc-paper').addEventListener('click', () => attempt(() => applySmc(PAPER_SMC)));
showSmc();

// ---------------------------------------------------------------- the loop

/** Advances the simulation by `seconds` from `state` (the current one), timing it; returns
 * the simulated and CPU seconds and the state reached. */
function advance(seconds, state = sim.state()) {
  const start = performance.now();
  sim.advance(seconds);
  const cpu = (performance.now() - start) / 1000;
  const reached = sim.state();
  return { simulated: reached.t - state.t, cpu, state: reached };
}

let last = performance.now();
let lastPlot = 0;
// Paused, the view is drawn again only when something changed (a software-rendered WebGL, as in
// the headless tests, spends tens of milliseconds a frame).
let dirty = true;
controls.addEventListener('change', () => { dirty = true; });
function frame(now) {
  try {
    step(now);
  } catch (e) {
    // A bug, not bad input: stop, say so, and leave it on the console for the tests.
    paused = true;
    say(`Stopped: ${e.message}`, 'error', true);
    console.error(e);
  }
  requestAnimationFrame(frame);
}

function step(now) {
  // The first frame's time stamp may come before `last`; a hidden tab gets no frames for a while.
  const wall = Math.min(Math.max((now - last) / 1000, 0), 1);
  last = now;
  let state = sim.state();
  if (!paused && !state.fault) {
    // Real time, within the frame's computing budget: a slow machine falls behind rather than
    // freezing the page.
    const cap = capacity();
    const seconds = cap ? Math.min(wall, MAX_FRAME_STEP, FRAME_BUDGET * cap) : Math.min(wall, 0.005);
    const advanced = advance(seconds, state);
    account(advanced.simulated, advanced.cpu, wall);
    state = advanced.state;
    dirty = true;
  }
  if (dirty) {
    dirty = false;
    takeSamples();
    render();
  }
  if (now - lastPlot > 100) {
    drawPlots();
    showSpeed(state);
    syncControls(state);
    lastPlot = now;
  }
}

new ResizeObserver(() => { resize(); resizePlots(); dirty = true; }).observe(document.body);
resize();
resizePlots();
resetCamera();
render();
requestAnimationFrame(frame);

// ---------------------------------------------------------------- the test hook

/** Renders and refreshes the plots and controls now. */
function refresh() {
  const state = sim.state();
  takeSamples();
  render();
  drawPlots();
  showSpeed(state);
  syncControls(state);
  return state;
}

window.trotDemo = {
  ready: true,
  /** {t, z, zDes, vx, vy, massEstimate, massTrue, controller, fallen, ...} */
  state: () => sim.state(),
  dropLoad: (kg, height) => { sim.dropLoad(kg, height); },
  removeLoad: () => { sim.removeLoad(); },
  setCommand: (vx, vy) => {
    sim.setCommand(vx, vy);
    $('vx').value = vx;
    $('vy').value = vy;
  },
  setController: (name) => { sim.setController(name); },
  setSmcParams: (lambda, eta, D, gamma) => applySmc([lambda, eta, D, gamma]),
  setTerrain: (name) => {
    sim.setTerrain(name);
    buildGround(sim.scene().terrain);
    afterRestart();
  },
  reset: () => {
    sim.reset();
    afterRestart();
  },
  pause: () => { paused = true; },
  resume: () => { paused = false; },
  /** Steps the simulation `seconds` as fast as it can, then renders; says how fast it ran. */
  advance: (seconds) => {
    const { simulated, cpu } = advance(seconds);
    account(simulated, cpu, cpu);
    const state = refresh();
    return { simulated, seconds: cpu, realtimeFactor: simulated / cpu, state };
  },
  /** Steps `seconds` in steps of `dt`, collecting the state after each, then renders once. */
  trace: (seconds, dt) => {
    const states = [];
    const steps = Math.round(seconds / dt);
    for (let k = 0; k < steps; k++) {
      sim.advance(dt);
      states.push(sim.state());
    }
    refresh();
    return states;
  },
  /** The dynamics library and the kernel benchmark, for scripts and tests. */
  wasm: { RobotModel, KernelBench, Simulation },
};
