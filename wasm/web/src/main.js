// The page: the simulation (WebAssembly) of a built-in robot or of a URDF dropped on the page,
// its three.js view, the controls, the live plots, and the test hook window.trotDemo.

import * as THREE from 'three';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './main.css';
import init, { KernelBench, RobotModel, Simulation } from '../pkg/trot_wasm.js';
import { SceneView, materials } from './scene.js';

const PLOT_WINDOW = 20; // seconds of history in the plots
const FRAME_BUDGET = 0.04; // at most this much computing per animation frame (s)
const MAX_FRAME_STEP = 0.25; // at most this much simulated time per animation frame (s)
/** The load slider starts at this fraction of the largest load (30 % of the robot's mass). */
const LOAD_DEFAULT = 0.2;

const $ = (id) => document.getElementById(id);

await init({ module_or_path: new URL('./trot_wasm_bg.wasm', import.meta.url) });

const params = new URLSearchParams(location.search);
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

// ---------------------------------------------------------------- the simulation

/** URDF texts dropped on the page, by the name they were given. */
const dropped = new Map();
/** The picker's value for the dropped URDF `name`. */
const droppedValue = (name) => `urdf:${name}`;

/** The simulation: of the robot named by `?robot=` (default the vehicle) on `?terrain=`. An
 * unknown robot or terrain is said on the page, and the vehicle on flat ground stands in. */
let sim;
let startError = null;
try {
  sim = new Simulation(params.get('terrain') ?? 'flat', params.get('robot') ?? 'vehicle');
} catch (e) {
  startError = e.message;
  sim = new Simulation('flat', 'vehicle');
}
/** The picker's value for the robot simulated now. */
let robotValue = sim.robot;

// ---------------------------------------------------------------- the 3D view

const canvas = $('scene');
/** The scene, shared with the replay page (scene.js). */
const view3d = new SceneView(canvas);
const { scene, camera, controls, view, bodies, torso } = view3d;

const resetCamera = () => view3d.resetCamera(sim.transforms());
const render = () => view3d.render(sim.transforms());

// ---------------------------------------------------------------- pushing the torso

/** A drag that started on the torso: the point grabbed (in the torso's place when grabbed,
 * so that it moves with the torso), the pointer's last position, and the force it gives. */
let drag = null;
const raycaster = new THREE.Raycaster();
/** The push's arrow along +x from its origin, drawn over everything: a shaft of unit length
 * (scaled to the drag) and a head (scaled to the view). */
const arrow = new THREE.Group();
const arrowShaft = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 12).rotateZ(-Math.PI / 2).translate(0.5, 0, 0), materials.push);
const arrowHead = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 16).rotateZ(-Math.PI / 2).translate(-0.5, 0, 0), materials.push);
for (const m of [arrowShaft, arrowHead]) m.renderOrder = 10;
arrow.add(arrowShaft, arrowHead);
arrow.visible = false;
scene.add(arrow);

/** The ray under the pointer at client coordinates (`x`, `y`). */
function rayAt(x, y) {
  const r = canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2(((x - r.left) / r.width) * 2 - 1, -((y - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  return raycaster.ray;
}

/** The torso's hit under the pointer, if the pointer is on it. */
function torsoHit(x, y) {
  bodies.updateMatrixWorld(true);
  rayAt(x, y);
  return raycaster.intersectObject(view3d.links[0], true)[0] ?? null;
}

/** The drag vector now (world, horizontal): from the point grabbed, carried with the torso,
 * to where the pointer's ray meets the horizontal plane through it. Null if the ray misses it. */
function dragVector() {
  const grabbed = torso.clone().add(drag.offset);
  const plane = new THREE.Plane(new THREE.Vector3(0, 0, 1), -grabbed.z);
  const at = rayAt(drag.x, drag.y).intersectPlane(plane, new THREE.Vector3());
  return at ? { from: grabbed, x: at.x - grabbed.x, y: at.y - grabbed.y } : null;
}

/** Gives the simulation the push of the drag now, and draws it as an arrow along the force,
 * from the point grabbed to the pointer. */
function updateDrag() {
  if (!drag) return;
  const d = dragVector();
  if (!d) return;
  const [fx, fy] = sim.dragPush(d.x, d.y);
  drag.force = [fx, fy];
  const length = Math.hypot(d.x, d.y);
  arrow.visible = length > 1e-4;
  if (arrow.visible) {
    const head = Math.min(0.12 * view.scale, 0.4 * length);
    const radius = 0.015 * view.scale;
    arrow.position.copy(d.from);
    arrow.rotation.set(0, 0, Math.atan2(d.y, d.x));
    arrowShaft.scale.set(length - head, radius, radius);
    arrowHead.position.x = length;
    arrowHead.scale.set(head, 2.5 * radius, 2.5 * radius);
  }
  dirty = true;
}

function endDrag() {
  if (!drag) return;
  drag = null;
  sim.releasePush();
  arrow.visible = false;
  controls.enabled = true;
  dirty = true;
}

// On the view's element, in the capture phase: a press on the torso is a push, and orbiting
// (OrbitControls listens on the canvas) does not see it.
$('view').addEventListener('pointerdown', (e) => {
  if (e.button !== 0 || e.target !== canvas) return;
  view3d.place(sim.transforms());
  const hit = torsoHit(e.clientX, e.clientY);
  if (!hit) return;
  e.stopPropagation();
  e.preventDefault();
  canvas.setPointerCapture(e.pointerId);
  controls.enabled = false;
  drag = { offset: hit.point.clone().sub(torso), x: e.clientX, y: e.clientY, force: [0, 0] };
  updateDrag();
}, { capture: true });
canvas.addEventListener('pointermove', (e) => {
  if (!drag) return;
  drag.x = e.clientX;
  drag.y = e.clientY;
  updateDrag();
});
canvas.addEventListener('pointerup', endDrag);
canvas.addEventListener('pointercancel', endDrag);

// ---------------------------------------------------------------- plots

const SAMPLE_WIDTH = sim.scene().sampleWidth;
/** The columns of `takeSamples()`, in order: the estimates are the state the controller was
 * given (the truth itself without the estimator). */
const KEYS = ['t', 'z', 'zDes', 'mass', 'massTrue', 'vxError', 'vyError', 'zEstimate', 'vxErrorEstimate'];
const history = Object.fromEntries(KEYS.map((key) => [key, []]));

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
  { el: $('plot-height'), keys: ['z', 'zDes', 'zEstimate'], chart: plot($('plot-height'), [{ label: 'z', stroke: '#2f67b1', width: 1.5 }, { label: 'desired', stroke: '#888', dash: [6, 4] }, { label: 'estimate', stroke: '#e67e22', width: 1.2, dash: [4, 3] }]) },
  { el: $('plot-mass'), keys: ['mass', 'massTrue'], chart: plot($('plot-mass'), [{ label: 'estimate', stroke: '#c0392b', width: 1.5 }, { label: 'true', stroke: '#555', dash: [6, 4] }]) },
  { el: $('plot-vx'), keys: ['vxError', 'vxErrorEstimate'], chart: plot($('plot-vx'), [{ label: 'command − actual', stroke: '#16a085', width: 1.2 }, { label: 'command − estimate', stroke: '#e67e22', width: 1.2, dash: [4, 3] }]) },
  { el: $('plot-vy'), keys: ['vyError'], chart: plot($('plot-vy'), [{ label: 'command − actual', stroke: '#8e44ad', width: 1.2 }]) },
];
/** The series of the state estimate (key `zEstimate`, `vxErrorEstimate`): drawn only with the
 * estimator, since without it they are the truth itself. */
const isEstimate = (key) => key.endsWith('Estimate') && key !== 'massEstimate';
let estimatesShown = true;
function showEstimates(show) {
  if (show === estimatesShown) return;
  estimatesShown = show;
  for (const p of plots) {
    p.keys.forEach((key, k) => { if (isEstimate(key)) p.chart.setSeries(k + 1, { show }); });
  }
}
showEstimates(sim.estimator === 'kf');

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
  for (const r of document.querySelectorAll('input[name=estimator]')) r.checked = r.value === state.estimator;
  showEstimates(state.estimator === 'kf');
  $('pending').textContent = state.pendingController ? `${state.pendingController === 'vmc' ? 'VMC' : 'CD+SMC'} takes over at the next trot cycle` : '';
  const carried = state.loadCarried;
  $('drop').disabled = carried || state.fallen;
  $('remove').disabled = !carried || state.fallen;
  $('pause').textContent = paused ? 'Resume' : 'Pause';
  $('vx-out').textContent = Number($('vx').value).toFixed(2);
  $('vy-out').textContent = Number($('vy').value).toFixed(2);
  $('yaw-out').textContent = Number($('yaw').value).toFixed(2);
  $('gait').value = state.gait;
  $('load-dx-out').textContent = Number($('load-dx').value).toFixed(3);
  $('load-dy-out').textContent = Number($('load-dy').value).toFixed(3);
  $('mass-out').textContent = formatMass(loadMass());
  if (state.fallen) say(state.fault ? `Stopped: ${state.fault}. Press Reset.` : `The ${sim.robot === 'vehicle' ? 'vehicle' : 'robot'} has fallen. Press Reset.`, 'error', true);
}

/** `kg` to three significant figures at most. */
function formatMass(kg) {
  return kg >= 100 ? kg.toFixed(0) : kg >= 10 ? kg.toFixed(1) : kg.toFixed(2);
}

/** The load slider's mass as shown (rounded), within the slider's range. */
function loadMass() {
  const el = $('mass');
  const [min, max] = [Number(el.min), Number(el.max)];
  return Math.min(max, Math.max(min, Number(formatMass(Number(el.value)))));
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

/** The robot's own sliding-mode parameters, as it started (the vehicle's are the paper's). */
let defaultSmc = Array.from(sim.smcParams());

function afterRestart() {
  endDrag();
  dirty = true;
  clearHistory();
  $('message').textContent = '';
  resetCamera();
  speed.sim = speed.cpu = speed.wall = 0;
}

/** Gives the controller its state from `name` ("kf" or "truth"); the run starts again. */
function setEstimator(name) {
  sim.setEstimator(name);
  showEstimates(name === 'kf');
}

function setCommandFromSliders() {
  attempt(() => sim.setCommand(Number($('vx').value), Number($('vy').value)));
}

/** The load's offset from the top face's centre, as the sliders give it (m, forward, left). */
const loadOffset = () => [Number($('load-dx').value), Number($('load-dy').value)];

/** Sets a range slider's bounds to +-`max`, its value clamped into them. */
function symmetricRange(el, max) {
  el.min = -max;
  el.max = max;
  el.value = Math.min(max, Math.max(-max, Number(el.value)));
}

// ---------------------------------------------------------------- the robot

/** The picker's options: the built-in robots, then the URDFs dropped. */
function fillPicker() {
  const picker = $('robot');
  picker.replaceChildren();
  for (const name of Simulation.robots()) picker.add(new Option(name, name));
  for (const name of dropped.keys()) picker.add(new Option(`${name} (URDF)`, droppedValue(name)));
  picker.value = robotValue;
}

/** Sets the page up for the simulation now in `sim`: its bodies, the view's scale, the ground,
 * the load sliders (the mass and the offsets, their ranges scaled to the robot), the speed and
 * yaw rate sliders (its targets), the gaits, the step's height, the sliding-mode parameters,
 * and the picker. */
function setUpRobot() {
  const description = sim.scene();
  view3d.buildBodies(description);
  view3d.scaleView(description.standingHeight);
  view3d.buildGround(description.terrain);
  const [min, max] = description.load.range;
  const mass = $('mass');
  mass.min = min;
  mass.max = max;
  mass.value = LOAD_DEFAULT * max;
  $('mass-out').textContent = formatMass(loadMass());
  const [dxMax, dyMax] = description.load.offsetRange;
  symmetricRange($('load-dx'), dxMax);
  symmetricRange($('load-dy'), dyMax);
  symmetricRange($('yaw'), description.yawRateMax);
  $('step-height').textContent = (100 * description.step.height).toFixed(1);
  const gait = $('gait');
  if (gait.options.length === 0) for (const name of description.gaits) gait.add(new Option(name, name));
  const state = sim.state();
  $('vx').value = state.vxTarget;
  $('vy').value = state.vyTarget;
  $('yaw').value = state.yawRateTarget;
  defaultSmc = Array.from(sim.smcParams());
  showSmc();
  fillPicker();
  const name = robotValue.startsWith('urdf:') ? `${sim.robot} (URDF)` : sim.robot;
  $('robot-info').textContent = `${name}: ${state.massTrue.toFixed(state.massTrue < 100 ? 1 : 0)} kg, stands ${description.standingHeight.toFixed(2)} m tall`;
  $('scene').setAttribute('aria-label', `${name}, its load and the ground; drop a URDF file here to trot it`);
}

/** Replaces the simulation by `make(terrain)`, on the same terrain, keeping the controller
 * chosen; `value` is its picker value. A refusal is said on the page and keeps the robot. */
function switchTo(make, value) {
  let next;
  try {
    next = make(sim.terrain);
    // The estimator chosen too (a new simulation starts at rest, as the estimator must).
    if (next.estimator !== sim.estimator) next.setEstimator(sim.estimator);
  } catch (e) {
    next?.free();
    say(e.message, 'error');
    $('robot').value = robotValue;
    return false;
  }
  const s = sim.state();
  const chosen = s.pendingController ?? s.controller;
  // A new simulation stands, so the controller chosen takes over at once.
  if (chosen !== next.state().controller) next.setController(chosen);
  // The gait and the yaw rate chosen too (the same limits for every robot).
  next.setGait(s.gait);
  next.setYawRate(s.yawRateTarget);
  endDrag();
  sim.free();
  sim = next;
  robotValue = value;
  const url = new URL(location.href);
  if (value.startsWith('urdf:')) url.searchParams.delete('robot');
  else url.searchParams.set('robot', value);
  window.history.replaceState(null, '', url);
  setUpRobot();
  afterRestart();
  return true;
}

/** Selects the built-in robot `name`, or a dropped URDF by its picker value `urdf:name`. */
function selectRobot(value) {
  if (value.startsWith('urdf:')) {
    const name = value.slice('urdf:'.length);
    const text = dropped.get(name);
    if (text === undefined) throw new Error(`no URDF named '${name}' was dropped`);
    return switchTo((terrain) => Simulation.fromUrdf(name, text, terrain), value);
  }
  return switchTo((terrain) => new Simulation(terrain, value), value);
}

/** Describes the URDF `text` on the fly as robot `name` and trots it, adding it to the picker;
 * a URDF that is not a quadruped is said on the page, and the robot simulated stays. */
function loadUrdf(name, text) {
  const ok = switchTo((terrain) => Simulation.fromUrdf(name, text, terrain), droppedValue(name));
  if (ok) {
    dropped.set(name, text);
    fillPicker();
    say(`${name}: described from its URDF, trotting`, 'info');
  }
  return ok;
}

/** The robot's name for a URDF file: its name without the extension. */
const urdfName = (file) => file.name.replace(/\.[^.]*$/, '') || 'robot';

async function loadUrdfFile(file) {
  if (!file) return false;
  let text;
  try {
    text = await file.text();
  } catch (e) {
    say(`${file.name}: cannot be read (${e.message})`, 'error');
    return false;
  }
  return loadUrdf(urdfName(file), text);
}

$('robot').addEventListener('change', () => {
  const value = $('robot').value;
  try {
    selectRobot(value);
  } catch (e) {
    say(e.message, 'error');
    $('robot').value = robotValue;
  }
});
$('urdf-open').addEventListener('click', () => $('urdf-file').click());
$('urdf-file').addEventListener('change', async () => {
  const input = $('urdf-file');
  await loadUrdfFile(input.files[0]);
  input.value = '';
});
// A URDF dropped anywhere on the page. Dragging over the page must be accepted (preventDefault)
// for the drop to come, and a file dropped must not be opened by the browser instead.
let dragDepth = 0;
const carriesFiles = (e) => Array.from(e.dataTransfer?.types ?? []).includes('Files');
document.addEventListener('dragenter', (e) => {
  if (!carriesFiles(e)) return;
  e.preventDefault();
  dragDepth += 1;
  document.body.classList.add('dragging');
});
document.addEventListener('dragover', (e) => {
  if (!carriesFiles(e)) return;
  e.preventDefault();
  e.dataTransfer.dropEffect = 'copy';
});
document.addEventListener('dragleave', () => {
  dragDepth = Math.max(0, dragDepth - 1);
  if (dragDepth === 0) document.body.classList.remove('dragging');
});
document.addEventListener('drop', (e) => {
  e.preventDefault();
  dragDepth = 0;
  document.body.classList.remove('dragging');
  const files = Array.from(e.dataTransfer?.files ?? []);
  if (files.length === 0) {
    say('Drop a URDF file (.urdf) to trot it', 'warn');
    return;
  }
  loadUrdfFile(files[0]);
});

$('vx').addEventListener('input', setCommandFromSliders);
$('yaw').addEventListener('input', () => attempt(() => sim.setYawRate(Number($('yaw').value))));
$('gait').addEventListener('change', () => attempt(() => sim.setGait($('gait').value)));
for (const id of ['load-dx', 'load-dy']) {
  $(id).addEventListener('input', () => { $(`${id}-out`).textContent = Number($(id).value).toFixed(3); });
}
$('vy').addEventListener('input', setCommandFromSliders);
for (const r of document.querySelectorAll('input[name=controller]')) {
  r.addEventListener('change', () => attempt(() => sim.setController(r.value)));
}
for (const r of document.querySelectorAll('input[name=estimator]')) {
  r.addEventListener('change', () => { if (attempt(() => setEstimator(r.value))) afterRestart(); });
}
for (const r of document.querySelectorAll('input[name=terrain]')) {
  r.addEventListener('change', () => {
    if (attempt(() => sim.setTerrain(r.value))) {
      view3d.buildGround(sim.scene().terrain);
      afterRestart();
    }
  });
}
$('mass').addEventListener('input', () => { $('mass-out').textContent = formatMass(loadMass()); });
$('drop').addEventListener('click', () => attempt(() => sim.dropLoad(loadMass(), undefined, ...loadOffset())));
$('remove').addEventListener('click', () => attempt(() => sim.removeLoad()));
$('pause').addEventListener('click', () => { paused = !paused; });
$('reset').addEventListener('click', () => { if (attempt(() => sim.reset())) afterRestart(); });
$('smc-apply').addEventListener('click', () => attempt(() => applySmc(['lambda', 'eta', 'D', 'gamma'].map((id) => Number($(id).value)))));
$('smc-defaults').addEventListener('click', () => attempt(() => applySmc(defaultSmc)));
setUpRobot();
if (startError) say(`${startError}; showing the vehicle on flat ground`, 'error', true);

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
    // The camera follows the torso: the pointer, held still, now points elsewhere.
    updateDrag();
  }
  if (now - lastPlot > 100) {
    drawPlots();
    showSpeed(state);
    syncControls(state);
    lastPlot = now;
  }
}

new ResizeObserver(() => { view3d.resize(); resizePlots(); dirty = true; }).observe(document.body);
view3d.resize();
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
  /** The robot's name (a dropped URDF's: the name it was given). */
  get robot() { return sim.robot; },
  /** The built-in robots. */
  robots: () => Simulation.robots(),
  /** The picker's value: a built-in robot's name, or `urdf:name` for a dropped URDF. */
  get selected() { return robotValue; },
  /** Selects a built-in robot (or `urdf:name`) as the picker does; false if it was refused. */
  selectRobot: (name) => selectRobot(name),
  /** Describes the URDF `text` as robot `name` and trots it, as a drop does; false (and the
   * page says why) if it is refused. */
  loadUrdf: (name, text) => loadUrdf(name, text),
  /** `scene()` of the robot: links, shapes, load {size, range}, standingHeight, terrain. */
  scene: () => sim.scene(),
  /** The view's scale and ground checks, the camera's distance to its target. */
  view: () => ({ ...view, distance: camera.position.distanceTo(controls.target) }),
  /** The line of messages: {text, kind}. */
  message: () => ({ text: $('message').textContent, kind: $('message').className.replace('line', '').trim() }),
  /** {t, z, zDes, vx, vy, massEstimate, massTrue, controller, fallen, ...} */
  state: () => sim.state(),
  /** Drops `kg` from `height` (default: the robot's), `forward` and `left` m off the top face's
   * centre (default 0). */
  dropLoad: (kg, height, forward, left) => { sim.dropLoad(kg, height, forward, left); },
  /** The yaw rate target (rad/s), as the slider sets it. */
  setYawRate: (rate) => {
    sim.setYawRate(rate);
    $('yaw').value = rate;
  },
  /** The gait by name, as the picker sets it. */
  setGait: (name) => {
    sim.setGait(name);
    $('gait').value = name;
  },
  /** Where the world point `[x, y, z]` is on the page now (client pixels); the torso's centre
   * without an argument. */
  toScreen: (point) => {
    const p = point ? new THREE.Vector3(...point) : torso.clone();
    p.project(camera);
    const r = canvas.getBoundingClientRect();
    return { x: r.left + ((p.x + 1) / 2) * r.width, y: r.top + ((1 - p.y) / 2) * r.height };
  },
  /** The torso's and the load's world placements as drawn (column-major 4 x 4; the load's
   * null while there is none). */
  placements: () => ({ torso: Array.from(view3d.links[0].matrix.elements), load: view3d.load.visible ? Array.from(view3d.load.matrix.elements) : null }),
  /** The drag on the torso: whether one goes on, the point grabbed (world, carried with the
   * torso), its force (N, world x, y) and where the arrow starts (null while hidden). */
  push: () => ({
    dragging: drag !== null,
    grabbed: drag ? torso.clone().add(drag.offset).toArray() : null,
    force: drag?.force ?? [0, 0],
    arrow: arrow.visible ? arrow.position.toArray() : null,
  }),
  removeLoad: () => { sim.removeLoad(); },
  setCommand: (vx, vy) => {
    sim.setCommand(vx, vy);
    $('vx').value = vx;
    $('vy').value = vy;
  },
  setController: (name) => { sim.setController(name); },
  /** "kf" or "truth", as the estimator control does: the run starts again. */
  setEstimator: (name) => {
    setEstimator(name);
    afterRestart();
  },
  /** The plots as drawn: for each, its id and its series (label, shown, dashed, the number of
   * points and the last value). */
  plots: () => plots.map((p) => ({
    id: p.el.id,
    series: p.chart.series.slice(1).map((s, k) => {
      const data = p.chart.data[k + 1] ?? [];
      return { key: p.keys[k], label: s.label, show: s.show, dashed: Array.isArray(s.dash), points: data.length, last: data.at(-1) ?? null };
    }),
  })),
  setSmcParams: (lambda, eta, D, gamma) => applySmc([lambda, eta, D, gamma]),
  setTerrain: (name) => {
    sim.setTerrain(name);
    view3d.buildGround(sim.scene().terrain);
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
