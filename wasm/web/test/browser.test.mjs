// The built page (dist/) in headless Chromium through Playwright: it loads without console
// errors, the vehicle trots, a 60 kg load is identified within 2 s under CD+SMC without a fall,
// VMC sags more under the same load, bad input is refused with a message, every built-in robot
// picked trots, a URDF dropped on the page trots and one that is not a quadruped is refused with
// a message, the load slider follows the robot, and the figures (wasm size, simulation speed in
// times real time) are printed. Writes target/web/screenshot.png (CD+SMC carrying the load),
// target/web/screenshot-vmc.png, target/web/screenshot-live.png, target/web/robot-<name>.png for
// each built-in robot, target/web/robot-go1-dropped.png and target/web/robot-refused.png (the
// three-legged URDF's message).
//
// Needs `npm run build` first, and Chromium at /usr/bin/chromium (or $CHROMIUM).

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from '../serve.mjs';

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const workspace = path.resolve(web, '../..');
const dist = path.join(web, 'dist');
const artifacts = path.resolve(web, '../../target/web');

// Flags measured to work here (shared/DESIGN.md): no sandbox as root, no GPU but SwiftShader's
// WebGL, and no background traffic on a closed network.
const FLAGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-quic',
  '--no-first-run',
];

let server;
let browser;
let page;
const consoleErrors = [];
const figures = {};

/** Runs `fn(arg)` in the page. */
const inPage = (fn, arg) => page.evaluate(fn, arg);
const state = () => inPage(() => window.trotDemo.state());
const advance = (seconds) => inPage((s) => window.trotDemo.advance(s), seconds);

/** Advances `seconds` in steps of `dt`, returning the state after each step. */
const trace = (seconds, dt) => inPage(([seconds, dt]) => window.trotDemo.trace(seconds, dt), [seconds, dt]);

const mean = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;

before(async () => {
  assert.ok(fs.existsSync(path.join(dist, 'index.html')), 'dist/ is not built: run `npm run build` in wasm/web first');
  server = await serve(dist, { port: 0 });
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: FLAGS });
  page = await browser.newPage({ viewport: { width: 1440, height: 900 } });
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`${m.text()} (${m.location().url})`); });
  page.on('pageerror', (e) => consoleErrors.push(`uncaught: ${e.message}`));
  // Paused: only the tests advance the simulation, so every run sees the same trajectory.
  await page.goto(`http://127.0.0.1:${server.address().port}/?paused`);
  await page.waitForFunction(() => window.trotDemo?.ready === true, null, { timeout: 60_000 });
  fs.mkdirSync(artifacts, { recursive: true });
});

after(async () => {
  await browser?.close();
  server?.close();
  console.log('figures:', JSON.stringify(figures));
});

test('the page loads the WebAssembly and draws the vehicle with WebGL', async () => {
  const info = await inPage(() => {
    const canvas = document.getElementById('scene');
    const gl = canvas.getContext('webgl2');
    return { width: canvas.width, height: canvas.height, webgl2: !!gl, state: window.trotDemo.state() };
  });
  assert.ok(info.webgl2, 'the canvas has a WebGL 2 context');
  assert.ok(info.width > 300 && info.height > 200, `canvas ${info.width} x ${info.height}`);
  assert.equal(info.state.controller, 'cd-smc');
  assert.equal(info.state.fallen, false);
  assert.ok(Math.abs(info.state.z - 0.687) < 0.01, `starts at its height: z = ${info.state.z}`);
  const bytes = fs.statSync(path.join(dist, 'trot_wasm_bg.wasm')).size;
  figures.wasmBytes = bytes;
  console.log(`wasm size: ${(bytes / 1e6).toFixed(3)} MB (${bytes} bytes; goal under 1.5 MB)`);
  assert.ok(bytes < 1.5e6, `the wasm file is ${bytes} bytes`);
  assert.deepEqual(consoleErrors, []);
});

test('the vehicle trots at the commanded speed', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0.8, -0.2); });
  await advance(3);
  const samples = await trace(1, 0.02);
  const s = samples.at(-1);
  assert.equal(s.fallen, false);
  assert.ok(s.trotting, 'the gait is trotting');
  // Diagonal pairs alternate: FL+RR down with FR+RL up, and the other way round.
  const pairs = new Set(samples.map((x) => x.contacts.map(Number).join('')));
  assert.ok(pairs.has('1001') && pairs.has('0110'), `contact patterns seen: ${[...pairs]}`);
  const vx = mean(samples.map((x) => x.vx));
  const vy = mean(samples.map((x) => x.vy));
  assert.ok(Math.abs(vx - 0.8) < 0.2, `mean forward speed ${vx.toFixed(3)} m/s for 0.8`);
  assert.ok(Math.abs(vy + 0.2) < 0.15, `mean lateral speed ${vy.toFixed(3)} m/s for -0.2`);
  assert.ok(s.x > 2, `walked ${s.x.toFixed(2)} m forward in 4 s`);
  assert.ok(Math.abs(s.z - s.zDes) < 0.02, `height ${s.z}`);
});

test('the simulation runs faster than real time in the browser', async () => {
  const r = await advance(5);
  figures.realtimeFactor = r.realtimeFactor;
  console.log(`in-browser simulation speed: ${r.realtimeFactor.toFixed(1)}x real time (${r.simulated.toFixed(3)} s simulated in ${r.seconds.toFixed(3)} s; goal at least 5x)`);
  assert.equal(r.state.fallen, false);
  assert.ok(r.realtimeFactor > 1, `${r.realtimeFactor}x real time`);
});

/** Trots 3 s under `controller`, drops 60 kg, and follows 4 s; returns the samples after the drop. */
async function carry(controller) {
  await inPage((c) => {
    window.trotDemo.reset();
    window.trotDemo.setController(c);
    window.trotDemo.setCommand(0.8, -0.2);
  }, controller);
  await advance(3);
  assert.equal((await state()).controller, controller);
  await inPage(() => window.trotDemo.dropLoad(60));
  return trace(4, 0.02);
}

/** Mean |z - zDes| over the last second of `samples`. */
const heightError = (samples) => mean(samples.slice(-50).map((s) => Math.abs(s.z - s.zDes)));

let smcError;

test('CD+SMC: after dropLoad(60) the mass estimate is within 10 % of the true mass within 2 s, and the vehicle stays up', async () => {
  const samples = await carry('cd-smc');
  const within = samples.find((s) => s.massTrue > 260 && Math.abs(s.massEstimate - s.massTrue) / s.massTrue < 0.1);
  const t0 = samples[0].t - 0.02;
  assert.ok(within, `the estimate never came within 10 %: last ${samples.at(-1).massEstimate} kg for ${samples.at(-1).massTrue} kg`);
  figures.identifiedAfter = within.t - t0;
  console.log(`CD+SMC: estimate ${within.massEstimate.toFixed(1)} kg within 10 % of ${within.massTrue} kg ${(within.t - t0).toFixed(2)} s after the drop`);
  assert.ok(within.t - t0 <= 2.0, `took ${within.t - t0} s`);
  assert.ok(samples.every((s) => !s.fallen), 'never fell');
  const end = samples.at(-1);
  assert.ok(end.loadCarried && end.loadOn, 'the load rides on the torso');
  assert.ok(Math.abs(end.massEstimate - end.massTrue) / end.massTrue < 0.1, `estimate ${end.massEstimate} at the end`);
  smcError = heightError(samples);
  figures.smcHeightError = smcError;
  await page.screenshot({ path: path.join(artifacts, 'screenshot.png') });
  console.log(`CD+SMC mean height error with the load: ${(1000 * smcError).toFixed(1)} mm; screenshot: target/web/screenshot.png`);
});

test('VMC with the same load sags: its height error is larger', async () => {
  const samples = await carry('vmc');
  assert.ok(samples.every((s) => !s.fallen), 'never fell');
  const vmcError = heightError(samples);
  figures.vmcHeightError = vmcError;
  console.log(`VMC mean height error with the load: ${(1000 * vmcError).toFixed(1)} mm (CD+SMC ${(1000 * smcError).toFixed(1)} mm)`);
  assert.ok(smcError !== undefined, 'the CD+SMC run came first');
  assert.ok(vmcError > smcError, `VMC ${vmcError} against CD+SMC ${smcError}`);
  assert.equal(samples.at(-1).massEstimate, 210, 'VMC uses its fixed mass');
  await page.screenshot({ path: path.join(artifacts, 'screenshot-vmc.png') });
});

test('switching controller mid-trot waits for the next cycle, and the load can be removed', async () => {
  await inPage(() => window.trotDemo.setController('cd-smc'));
  let s = await state();
  assert.equal(s.pendingController ?? s.controller, 'cd-smc');
  const samples = await trace(0.6, 0.01);
  assert.ok(samples.every((x) => !x.fallen));
  s = samples.at(-1);
  assert.equal(s.controller, 'cd-smc');
  assert.equal(s.pendingController, null);
  await inPage(() => window.trotDemo.removeLoad());
  await advance(1);
  s = await state();
  assert.equal(s.loadPresent, false);
  assert.equal(s.massTrue, 210);
  assert.equal(s.fallen, false);
});

/** The plot series whose key is `key` in the plot `id`, as drawn. */
const plotted = async (id, key) => (await inPage(() => window.trotDemo.plots())).find((p) => p.id === id).series.find((x) => x.key === key);
/** Whether the legend of the plot `id` shows its series labelled `label` (uPlot greys a
 * hidden one with the class u-off). */
const legendShows = (id, label) => inPage(([id, label]) => Array.from(document.querySelectorAll(`#${id} .u-legend .u-series`))
  .some((el) => el.querySelector('.u-label')?.textContent.trim() === label && !el.classList.contains('u-off')), [id, label]);

test('the estimator control switches to the Kalman filter and back; the plots draw its estimate', async () => {
  const errors = consoleErrors.length;
  assert.equal((await state()).estimator, 'truth', 'the default');
  assert.ok(await page.isChecked('input[name=estimator][value=truth]'));
  assert.equal((await plotted('plot-height', 'zEstimate')).show, false, 'no estimate drawn with the truth');
  await advance(0.5);
  await page.check('input[name=estimator][value=kf]');
  let s = await state();
  assert.equal(s.estimator, 'kf');
  assert.equal(s.t, 0, 'switching starts the run again');
  await inPage(() => window.trotDemo.setCommand(0.8, -0.2));
  await advance(2.5);
  const samples = await trace(1, 0.02);
  assert.ok(samples.every((x) => !x.fallen && x.estimator === 'kf'), 'trots on its estimate');
  const dz = mean(samples.map((x) => Math.abs(x.zEstimate - x.z)));
  const dvx = mean(samples.map((x) => Math.abs(x.vxEstimate - x.vx)));
  figures.kfHeightError = dz;
  figures.kfSpeedError = dvx;
  console.log(`page, kf: mean |z estimate - z| ${(1000 * dz).toFixed(2)} mm, |vx estimate - vx| ${dvx.toFixed(4)} m/s over the 4th second`);
  assert.ok(dz < 0.02 && dvx < 0.15, `height ${dz} m, speed ${dvx} m/s`);
  for (const [id, key, label] of [['plot-height', 'zEstimate', 'estimate'], ['plot-vx', 'vxErrorEstimate', 'command − estimate']]) {
    const series = await plotted(id, key);
    assert.ok(series.show && series.dashed, `${id}: ${JSON.stringify(series)}`);
    assert.ok(series.points > 300, `${id}: ${series.points} points`);
    assert.ok(Number.isFinite(series.last), `${id}: last ${series.last}`);
    assert.ok(await legendShows(id, label), `${id}: the legend shows "${label}"`);
  }
  const z = await plotted('plot-height', 'z');
  assert.ok(Math.abs(z.last - (await plotted('plot-height', 'zEstimate')).last) < 0.02, 'the estimate beside the truth');
  await page.screenshot({ path: path.join(artifacts, 'screenshot-kf.png') });
  // Reset keeps it; back to the truth hides the estimate.
  await page.click('#reset');
  assert.equal((await state()).estimator, 'kf');
  await page.check('input[name=estimator][value=truth]');
  s = await state();
  assert.equal(s.estimator, 'truth');
  assert.equal(s.t, 0);
  await advance(0.5);
  assert.equal((await plotted('plot-height', 'zEstimate')).show, false);
  assert.equal(await legendShows('plot-height', 'estimate'), false);
  assert.ok(await page.isChecked('input[name=estimator][value=truth]'));
  assert.deepEqual(consoleErrors.slice(errors), []);
});

test('bad input from JavaScript is an exception with a message, and the page lives on', async () => {
  const messages = await inPage(() => {
    const d = window.trotDemo;
    const caught = (f) => {
      try {
        f();
        return null;
      } catch (e) {
        return `${e instanceof Error}: ${e.message}`;
      }
    };
    const { RobotModel } = d.wasm;
    const BLOCK = '<robot name="r"><link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>';
    const model = new RobotModel('<robot name="r"><link name="a"/></robot>', false);
    return {
      load: caught(() => d.dropLoad(-5)),
      loadTwice: caught(() => { d.dropLoad(30); d.dropLoad(30); }),
      command: caught(() => d.setCommand(Number.NaN, 0)),
      controller: caught(() => d.setController('pid')),
      smc: caught(() => d.setSmcParams(-1, 1500, 30, 150)),
      advance: caught(() => d.advance(-1)),
      terrain: caught(() => d.setTerrain('ice')),
      estimator: caught(() => d.setEstimator('bogus')),
      yaw: caught(() => d.setYawRate(0.9)),
      gait: caught(() => d.setGait('gallop')),
      offset: caught(() => d.dropLoad(30, undefined, 0, 0.1)),
      urdf: caught(() => new RobotModel('<robot name="r"><link name="a"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>')),
      xml: caught(() => new RobotModel('<robot')),
      q: caught(() => model.massMatrix([1, 2, 3])),
      nan: caught(() => new RobotModel(BLOCK).rnea([0, 0, 0, 0, 0, 0, Number.NaN], [0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 0, 0])),
    };
  });
  const expect = {
    load: /true: load mass -5 kg is outside/,
    loadTwice: /true: .*already on the robot/,
    command: /true: forward speed NaN/,
    controller: /true: unknown controller 'pid'/,
    smc: /true: sliding-mode parameter lambda = -1/,
    advance: /true: cannot advance by -1 s/,
    terrain: /true: unknown terrain 'ice'/,
    estimator: /true: unknown estimator 'bogus': use "kf" or "truth"/,
    yaw: /true: yaw rate 0.9 rad\/s is outside \[-0.5, 0.5\]/,
    gait: /true: unknown gait 'gallop': use one of "stand", "trot", "walk", "pace", "bound"/,
    offset: /true: load offset left 0.1 m puts the load over the top face's edge: within \[-0.025, 0.025\] m/,
    urdf: /true: URDF: joint 'j' names link 'b', which does not exist/,
    xml: /true: URDF: malformed XML/,
    q: /true: q has length 3, but the model needs 0/,
    nan: /true: q\[6\] is not finite/,
  };
  for (const [key, pattern] of Object.entries(expect)) {
    assert.match(String(messages[key]), pattern, `${key}: ${messages[key]}`);
  }
  const r = await advance(0.5);
  assert.equal(r.state.fallen, false, 'the simulation still runs');
});

// ---------------------------------------------------------------- yaw, gaits, the step, offsets, pushes

/** Sets the range input `id` to `value` as a person would (Playwright's fill fires `input`). */
const slide = (id, value) => page.locator(`#${id}`).fill(String(value));

test('the yaw rate slider turns the trotting vehicle at the rate set', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0.5, 0); });
  const shown = await inPage(() => { const el = document.getElementById('yaw'); return { min: Number(el.min), max: Number(el.max) }; });
  assert.deepEqual(shown, { min: -0.5, max: 0.5 }, 'the slider spans the limit');
  assert.equal(await page.locator('#yaw-out').textContent(), '0.00', 'and starts at 0');
  await advance(1.5);
  await slide('yaw', 0.3);
  assert.equal((await state()).yawRateTarget, 0.3);
  await advance(1.5);
  const samples = await trace(1.5, 0.02);
  const rate = mean(samples.map((x) => x.yawRate));
  figures.yawRate = rate;
  console.log(`yaw rate: 0.3 rad/s commanded, ${rate.toFixed(3)} rad/s on average over 1.5 s`);
  assert.ok(Math.abs(rate - 0.3) < 0.05, `mean yaw rate ${rate} rad/s for 0.3`);
  assert.ok(samples.every((x) => !x.fallen));
  await slide('yaw', 0);
  assert.equal((await state()).yawRateTarget, 0);
});

test('the gait picker walks and stands the vehicle, the swings in progress finished first', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0.3, 0); });
  const options = await inPage(() => Array.from(document.getElementById('gait').options).map((o) => o.value));
  assert.deepEqual(options, ['stand', 'trot', 'walk', 'pace', 'bound']);
  await advance(1.5);
  await page.selectOption('#gait', 'walk');
  assert.equal((await state()).gait, 'walk');
  await advance(1);
  const samples = await trace(2, 0.01);
  const three = samples.filter((x) => x.contacts.filter(Boolean).length >= 3).length / samples.length;
  console.log(`walk: three or four feet down in ${(100 * three).toFixed(0)} % of the samples`);
  assert.ok(samples.every((x) => x.gaitRunning === 'walk' && !x.fallen));
  assert.ok(three > 0.85, `three or four feet down in ${three} of the samples`);
  await page.selectOption('#gait', 'stand');
  await advance(1);
  const s = await state();
  assert.ok(!s.trotting && s.contacts.every(Boolean) && !s.fallen, JSON.stringify(s));
  await page.selectOption('#gait', 'trot');
  await advance(1.5);
  const t = await state();
  assert.ok(t.trotting && t.gaitRunning === 'trot', JSON.stringify(t));
});

test('the step terrain draws a step scaled to the robot, and the vehicle climbs it', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0.8, 0); });
  await page.check('input[name=terrain][value=step]');
  const scene = await inPage(() => window.trotDemo.scene());
  assert.equal(scene.terrain.type, 'steps');
  const [step] = scene.terrain.steps;
  assert.ok(scene.terrain.steps.length === 1 && Math.abs(step.height - 0.08) < 1e-9 && step.x === 2, JSON.stringify(scene.terrain));
  assert.equal(await page.locator('#step-height').textContent(), '8.0');
  await advance(3.2);
  await page.screenshot({ path: path.join(artifacts, 'screenshot-step.png') });
  const samples = await trot(6);
  const s = samples.at(-1);
  console.log(`step: x ${s.x.toFixed(2)} m at ${s.t.toFixed(1)} s, height ${s.z.toFixed(4)} m for ${s.zDes}`);
  assert.ok(samples.every((x) => !x.fallen) && s.x > 3.5, `past the step at x = 2: ${JSON.stringify(s)}`);
  assert.ok(Math.abs(mean(samples.map((x) => x.z)) - s.zDes) < 0.02, 'its height above the step');
  const torsoZ = (await inPage(() => window.trotDemo.placements())).torso[14];
  assert.ok(torsoZ > 0.687 + 0.06, `the torso rose with the ground: z = ${torsoZ}`);
  await page.check('input[name=terrain][value=flat]');
  assert.equal((await inPage(() => window.trotDemo.scene())).terrain.type, 'flat');
});

test('the offset sliders drop the load off centre, within the top face', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0.5, 0); });
  const ranges = await inPage(() => ['load-dx', 'load-dy'].map((id) => Number(document.getElementById(id).max)));
  assert.ok(Math.abs(ranges[0] - 0.25) < 1e-9 && Math.abs(ranges[1] - 0.025) < 1e-9, `${ranges}`);
  await advance(1.5);
  await slide('mass', 60);
  await slide('load-dx', 0.2);
  await slide('load-dy', -0.02);
  await page.click('#drop');
  await advance(1.5);
  const s = await state();
  assert.ok(s.loadOn && !s.fallen && Math.abs(s.loadMass - 60) < 1e-9, JSON.stringify(s));
  const { torso, load } = await inPage(() => window.trotDemo.placements());
  const d = [0, 1, 2].map((i) => load[12 + i] - torso[12 + i]);
  // In the torso's frame: the rotation's columns are its axes.
  const along = (k) => d.reduce((sum, x, i) => sum + x * torso[4 * k + i], 0);
  const [forward, left] = [along(0), along(1)];
  console.log(`load offset 0.2, -0.02 m asked: riding at ${forward.toFixed(3)}, ${left.toFixed(3)} m`);
  assert.ok(Math.abs(forward - 0.2) < 0.02 && Math.abs(left + 0.02) < 0.02, `${forward}, ${left}`);
  await slide('load-dx', 0);
  await slide('load-dy', 0);
});

test('dragging the torso pushes it the way of the drag, with an arrow, until the release', async () => {
  await inPage(() => { window.trotDemo.reset(); window.trotDemo.setCommand(0, 0); });
  await advance(1.5);
  const scene = await inPage(() => window.trotDemo.scene());
  const weight = 210 * 9.81;
  assert.ok(Math.abs(scene.push.gain - weight / 0.687) < 1e-6 && Math.abs(scene.push.max - 1.5 * weight) < 1e-6, JSON.stringify(scene.push));
  const from = await inPage(() => window.trotDemo.toScreen());
  const before = await state();
  const distance = (await inPage(() => window.trotDemo.view())).distance;
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const grabbed = await inPage(() => window.trotDemo.push());
  assert.ok(grabbed.dragging, 'the press on the torso grabbed it');
  // 0.4 m to the left of the point grabbed, at its height.
  const [gx, gy, gz] = grabbed.grabbed;
  const to = await inPage((p) => window.trotDemo.toScreen(p), [gx, gy + 0.4, gz]);
  await page.mouse.move(to.x, to.y, { steps: 5 });
  const held = await inPage(() => window.trotDemo.push());
  assert.ok(held.dragging && held.arrow, JSON.stringify(held));
  const [fx, fy] = held.force;
  console.log(`push: a drag to the left gives (${fx.toFixed(0)}, ${fy.toFixed(0)}) N`);
  assert.ok(fy > 0.1 * scene.push.gain && Math.abs(fx) < 0.3 * fy, `the force is to the left: ${held.force}`);
  await advance(0.2);
  await page.screenshot({ path: path.join(artifacts, 'screenshot-push.png') });
  const pushed = await state();
  console.log(`push: vy ${before.vy.toFixed(3)} -> ${pushed.vy.toFixed(3)} m/s, y ${before.y.toFixed(3)} -> ${pushed.y.toFixed(3)} m`);
  assert.ok(Math.abs(pushed.pushY - fy) < 0.2 * Math.abs(fy) + 1, `the simulation has the push: ${pushed.pushY}`);
  assert.ok(pushed.vy > before.vy + 0.1 && pushed.y > before.y + 0.01, `it moved left: ${JSON.stringify(pushed)}`);
  await page.mouse.up();
  const released = await inPage(() => ({ push: window.trotDemo.push(), state: window.trotDemo.state() }));
  assert.ok(!released.push.dragging && released.push.arrow === null, JSON.stringify(released.push));
  assert.deepEqual([released.state.pushX, released.state.pushY], [0, 0]);
  const after = (await inPage(() => window.trotDemo.view())).distance;
  assert.ok(Math.abs(after - distance) < 1e-6, 'the drag did not orbit the camera');
  const r = await advance(2);
  assert.equal(r.state.fallen, false, 'it recovers');
});

// ---------------------------------------------------------------- robots

const ROBOTS = ['vehicle', 'go1', 'a1', 'solo12', 'anymal_c', 'hyq'];
/** The camera's distance to the torso for the vehicle (main.js's CAMERA_OFFSET). */
const VEHICLE_DISTANCE = Math.hypot(2.6, 3.6, 1.5);
const VEHICLE_HEIGHT = 0.687;

/** The load slider's range and value, and the picker's value and options. */
const controlsShown = () => inPage(() => {
  const mass = document.getElementById('mass');
  const picker = document.getElementById('robot');
  return {
    min: Number(mass.min),
    max: Number(mass.max),
    value: Number(mass.value),
    picked: picker.value,
    options: Array.from(picker.options).map((o) => o.value),
    info: document.getElementById('robot-info').textContent,
  };
});

/** Lets the robot trot: `seconds` in all, the last half second traced. Returns the trace. */
async function trot(seconds) {
  await advance(seconds - 0.5);
  return trace(0.5, 0.02);
}

/** Asserts the trace shows a robot up, trotting, moving forward; returns its mean speed. */
function assertTrots(samples, what) {
  const s = samples.at(-1);
  assert.ok(samples.every((x) => !x.fallen), `${what}: fell (${JSON.stringify(s)})`);
  assert.equal(s.fault, null, `${what}: ${s.fault}`);
  assert.ok(s.trotting, `${what}: the gait is trotting`);
  const vx = mean(samples.map((x) => x.vx));
  assert.ok(vx > 0, `${what}: mean forward speed ${vx} m/s`);
  return vx;
}

test('the picker lists the built-in robots, the vehicle picked', async () => {
  const shown = await controlsShown();
  assert.deepEqual(shown.options, ROBOTS);
  assert.deepEqual(await inPage(() => window.trotDemo.robots()), ROBOTS);
  assert.equal(shown.picked, 'vehicle');
  assert.equal(await inPage(() => window.trotDemo.robot), 'vehicle');
});

for (const name of ROBOTS) {
  test(`${name}: picked, it trots for 3 s without falling, framed to its size`, async () => {
    const errors = consoleErrors.length;
    await page.selectOption('#robot', name);
    const [robot, s0, scene, view] = await inPage(() => [window.trotDemo.robot, window.trotDemo.state(), window.trotDemo.scene(), window.trotDemo.view()]);
    assert.equal(robot, name);
    assert.equal(s0.t, 0, 'a new simulation');
    assert.equal(s0.controller, 'cd-smc');
    const scale = scene.standingHeight / VEHICLE_HEIGHT;
    assert.ok(Math.abs(view.scale - scale) < 1e-9, `view scale ${view.scale} for ${scale}`);
    assert.ok(Math.abs(view.distance / (VEHICLE_DISTANCE * scale) - 1) < 0.02, `camera ${view.distance} m away for ${VEHICLE_DISTANCE * scale}`);
    assert.ok(scene.shapes.length >= 13, `${scene.shapes.length} shapes drawn`);
    const samples = await trot(3);
    // Before the checks, so that a robot that fails leaves its picture.
    await page.screenshot({ path: path.join(artifacts, `robot-${name}.png`) });
    const vx = assertTrots(samples, name);
    const s = samples.at(-1);
    figures[`${name}Speed`] = vx;
    console.log(`${name}: ${s.massTrue.toFixed(1)} kg, stands ${scene.standingHeight.toFixed(3)} m; after ${s.t.toFixed(2)} s mean forward speed ${vx.toFixed(3)} m/s for ${s.vxTarget}, z ${s.z.toFixed(3)} / ${s.zDes.toFixed(3)} m, x ${s.x.toFixed(2)} m, ${scene.shapes.length} shapes, ground checks ${view.check} m; screenshot: target/web/robot-${name}.png`);
    assert.deepEqual(consoleErrors.slice(errors), []);
  });
}

test('the load slider follows the robot: 0.5 % to 150 % of its mass, 30 % to start', async () => {
  const ranges = {};
  for (const name of ['vehicle', 'go1', 'solo12']) {
    await page.selectOption('#robot', name);
    const shown = await controlsShown();
    const { load } = await inPage(() => window.trotDemo.scene());
    const mass = (await state()).massTrue;
    assert.deepEqual([shown.min, shown.max], load.range, name);
    assert.ok(Math.abs(shown.max - 1.5 * mass) < 1e-9 * mass, `${name}: max ${shown.max} for ${mass} kg`);
    assert.ok(Math.abs(shown.min - 0.005 * mass) < 1e-9 * mass, `${name}: min ${shown.min}`);
    assert.ok(Math.abs(shown.value - 0.3 * mass) < 1e-9 * mass, `${name}: value ${shown.value}`);
    ranges[name] = shown.max;
  }
  console.log(`load slider max: ${Object.entries(ranges).map(([n, m]) => `${n} ${m.toFixed(2)} kg`).join(', ')}`);
  assert.ok(Math.abs(ranges.vehicle - 315) < 0.01, `vehicle ${ranges.vehicle}`);
  assert.ok(Math.abs(ranges.go1 - 19.6) < 0.1, `go1 ${ranges.go1}`);
  // The Drop button drops the slider's mass, a box of the robot's load size.
  // The drop is scheduled now and falls from the next step on.
  const shownMass = Number(await page.textContent('#mass-out'));
  await page.click('#drop');
  const samples = await trot(2);
  const s = samples.at(-1);
  assert.ok(s.loadCarried && s.loadOn, `the load rides on the torso: ${JSON.stringify(s)}`);
  assert.ok(Math.abs(s.loadMass - shownMass) < 1e-9, `dropped ${s.loadMass} kg, the slider shows ${shownMass}`);
  assert.ok(samples.every((x) => !x.fallen), 'solo12 carries 30 % of its mass');
});

/** Drops a file named `name` holding `text` on the canvas, as a drag and drop from the desktop. */
const dropFile = (name, text) => inPage(([name, text]) => {
  const target = document.getElementById('scene');
  const data = new DataTransfer();
  data.items.add(new File([text], name, { type: 'application/xml' }));
  for (const type of ['dragenter', 'dragover', 'drop']) {
    target.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: data }));
  }
}, [name, text]);

test('a URDF dropped on the page is described on the fly, picked and trots', async () => {
  const errors = consoleErrors.length;
  await page.selectOption('#robot', 'vehicle');
  const text = fs.readFileSync(path.join(workspace, 'models/urdf/go1.urdf'), 'utf8');
  assert.match(text, /<mesh /, 'go1.urdf draws meshes, which the page never fetches');
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await dropFile('go1.urdf', text);
  await page.waitForFunction(() => window.trotDemo.selected === 'urdf:go1', null, { timeout: 30_000 });
  const shown = await controlsShown();
  assert.equal(shown.picked, 'urdf:go1');
  assert.deepEqual(shown.options, [...ROBOTS, 'urdf:go1']);
  assert.equal(await inPage(() => window.trotDemo.robot), 'go1');
  assert.match((await inPage(() => window.trotDemo.message())).text, /go1: described from its URDF/);
  const samples = await trot(3);
  const vx = assertTrots(samples, 'the dropped go1');
  await page.screenshot({ path: path.join(artifacts, 'robot-go1-dropped.png') });
  const s = samples.at(-1);
  console.log(`dropped go1.urdf: after ${s.t.toFixed(2)} s mean forward speed ${vx.toFixed(3)} m/s, z ${s.z.toFixed(3)} / ${s.zDes.toFixed(3)} m; screenshot: target/web/robot-go1-dropped.png`);
  page.removeAllListeners('request');
  assert.deepEqual(requests, [], 'nothing fetched (no meshes)');
  assert.deepEqual(consoleErrors.slice(errors), []);
});

test('a URDF from "Load URDF…" (the file input) takes the same path', async () => {
  const text = fs.readFileSync(path.join(workspace, 'models/urdf/a1.urdf'), 'utf8');
  await page.setInputFiles('#urdf-file', { name: 'a1.urdf', mimeType: 'application/xml', buffer: Buffer.from(text) });
  await page.waitForFunction(() => window.trotDemo.selected === 'urdf:a1', null, { timeout: 30_000 });
  assertTrots(await trot(1.5), 'a1 from the file input');
  // Picking a dropped URDF again rebuilds it from its text.
  await page.selectOption('#robot', 'urdf:go1');
  assert.equal(await inPage(() => window.trotDemo.robot), 'go1');
  assert.equal((await state()).t, 0);
});

test('a dropped URDF that is not a quadruped is refused with a message; the robot trots on', async () => {
  const errors = consoleErrors.length;
  await trot(1);
  const before = await state();
  const vehicle = fs.readFileSync(path.join(workspace, 'models/vehicle.urdf'), 'utf8');
  const cut = vehicle.indexOf('<joint name="RR_hip_roll"');
  assert.ok(cut > 0);
  await dropFile('three_legs.urdf', `${vehicle.slice(0, cut)}</robot>\n`);
  await page.waitForFunction(() => /legs/.test(window.trotDemo.message().text), null, { timeout: 30_000 });
  const message = await inPage(() => window.trotDemo.message());
  console.log(`three-legged URDF refused: "${message.text}"`);
  assert.equal(message.kind, 'error');
  assert.match(message.text, /found 3 legs/);
  assert.ok(await page.isVisible('#message'), 'the message is shown');
  await page.screenshot({ path: path.join(artifacts, 'robot-refused.png') });
  const shown = await controlsShown();
  assert.equal(shown.picked, 'urdf:go1');
  assert.ok(!shown.options.some((o) => o.includes('three_legs')), 'not added to the picker');
  assert.equal(await inPage(() => window.trotDemo.robot), 'go1');
  const samples = await trace(1, 0.02);
  assertTrots(samples, 'go1 after the refusal');
  assert.ok(samples[0].t > before.t, 'the same simulation runs on');
  assert.deepEqual(consoleErrors.slice(errors), [], 'the refusal is no console error');
});

test('?robot= picks the robot at load; an unknown one is said and the vehicle stands in', async () => {
  const other = await browser.newPage({ viewport: { width: 1024, height: 700 } });
  other.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`?robot: ${m.text()} (${m.location().url})`); });
  other.on('pageerror', (e) => consoleErrors.push(`?robot, uncaught: ${e.message}`));
  try {
    const port = server.address().port;
    await other.goto(`http://127.0.0.1:${port}/?paused&robot=solo12&terrain=slope`);
    await other.waitForFunction(() => window.trotDemo?.ready === true, null, { timeout: 60_000 });
    const [robot, terrain, picked] = await other.evaluate(() => [window.trotDemo.robot, window.trotDemo.scene().terrain.type, document.getElementById('robot').value]);
    assert.deepEqual([robot, terrain, picked], ['solo12', 'slope', 'solo12']);
    // Switching keeps the terrain and the controller chosen, and says so in the URL.
    await other.evaluate(() => window.trotDemo.setController('vmc'));
    await other.selectOption('#robot', 'hyq');
    const [s, again, url] = await other.evaluate(() => [window.trotDemo.state(), window.trotDemo.scene().terrain.type, location.search]);
    assert.equal(s.pendingController ?? s.controller, 'vmc');
    assert.equal(again, 'slope');
    assert.match(url, /robot=hyq/);
    await other.goto(`http://127.0.0.1:${port}/?paused&robot=spot`);
    await other.waitForFunction(() => window.trotDemo?.ready === true, null, { timeout: 60_000 });
    const [fallback, message] = await other.evaluate(() => [window.trotDemo.robot, window.trotDemo.message()]);
    assert.equal(fallback, 'vehicle');
    assert.equal(message.kind, 'error');
    assert.match(message.text, /spot/);
  } finally {
    await other.close();
  }
});

test('live, the page runs the simulation in real time by itself and says how fast', async () => {
  const live = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  live.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(`live: ${m.text()} (${m.location().url})`); });
  live.on('pageerror', (e) => consoleErrors.push(`live, uncaught: ${e.message}`));
  try {
    await live.goto(`http://127.0.0.1:${server.address().port}/`);
    await live.waitForFunction(() => window.trotDemo?.ready === true, null, { timeout: 60_000 });
    await live.waitForFunction(() => window.trotDemo.state().t > 1, null, { timeout: 60_000 });
    await live.click('#drop');
    await live.waitForFunction(() => window.trotDemo.state().loadOn, null, { timeout: 60_000 });
    const [t0, start] = await live.evaluate(() => [window.trotDemo.state().t, performance.now()]);
    await live.waitForTimeout(3000);
    const [s, wall, line] = await live.evaluate(() => [window.trotDemo.state(), performance.now(), document.getElementById('speed').textContent]);
    const pace = (s.t - t0) / ((wall - start) / 1000);
    console.log(`live: ${(s.t - t0).toFixed(2)} s simulated in ${((wall - start) / 1000).toFixed(2)} s; the page says "${line}"`);
    // Real time at most; slower when software WebGL on a busy machine gives few frames.
    assert.ok(pace > 0.05 && pace < 1.2, `paced at ${pace}x real time`);
    const shown = line.match(/running at ([0-9.]+)× real time · the simulation alone runs at [0-9.]+× real time/);
    assert.ok(shown, line);
    // The line tells the truth: its pace (over the last seconds) is about the one measured here.
    assert.ok(Number(shown[1]) > pace / 2 && Number(shown[1]) < pace * 2, `the page says ${shown[1]}x, measured ${pace}x`);
    assert.ok(s.loadCarried && !s.fallen && s.trotting, JSON.stringify(s));
    await live.screenshot({ path: path.join(artifacts, 'screenshot-live.png') });
  } finally {
    await live.close();
  }
});

test('no console errors over the whole session', () => {
  assert.deepEqual(consoleErrors, []);
});
