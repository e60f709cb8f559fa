// The WebAssembly build under Node: the dynamics library against Pinocchio's committed answers
// (oracle-tests/fixtures, the tolerance of the Rust conformance tests), errors as exceptions
// with the library's message, the panic hook, the simulation and the kernel benchmark.
//
// Needs `npm run build` (or `node build.mjs --wasm-only`) first: it loads pkg/.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const workspace = path.resolve(web, '../..');
const pkg = path.join(web, 'pkg');
assert.ok(fs.existsSync(path.join(pkg, 'trot_wasm.js')), 'pkg/ is not built: run `npm run build` in wasm/web first');
const { initSync, RobotModel, Simulation, KernelBench, debugPanic } = await import(path.join(pkg, 'trot_wasm.js'));
initSync({ module: fs.readFileSync(path.join(pkg, 'trot_wasm_bg.wasm')) });

const TOLERANCE = 1e-9;
const flat = (x) => (Array.isArray(x) ? x.flat(Infinity) : [x]);

/** max |got - expected| <= 1e-9 (1 + max |expected|), as oracle-tests compares. */
function close(got, expected, what) {
  const e = flat(expected);
  const g = Array.from(got);
  assert.equal(g.length, e.length, `${what}: ${g.length} values for ${e.length}`);
  const scale = 1 + Math.max(0, ...e.map(Math.abs));
  const worst = Math.max(0, ...g.map((x, i) => Math.abs(x - e[i])));
  assert.ok(worst <= TOLERANCE * scale, `${what}: error ${worst} over ${TOLERANCE * scale}`);
}

const fixtures = fs
  .readdirSync(path.join(workspace, 'oracle-tests/fixtures'))
  .filter((f) => f.endsWith('.json'))
  .map((f) => JSON.parse(fs.readFileSync(path.join(workspace, 'oracle-tests/fixtures', f), 'utf8')))
  .filter((f) => fs.existsSync(path.join(workspace, f.input.urdf)));

test('the wasm dynamics agree with Pinocchio on every committed fixture robot', () => {
  assert.ok(fixtures.length >= 9, `${fixtures.length} fixtures`);
  for (const { input, expected } of fixtures) {
    const name = path.basename(input.urdf);
    const model = new RobotModel(fs.readFileSync(path.join(workspace, input.urdf), 'utf8'), input.root === 'free_flyer');
    assert.equal(model.nq, expected.nq, name);
    assert.equal(model.nv, expected.nv, name);
    assert.deepEqual(model.jointNames(), expected.joint_names, name);
    assert.ok(Math.abs(model.totalMass - expected.total_mass) < 1e-9 * expected.total_mass, name);
    const frames = model.frameNames();
    input.states.forEach(({ q, v, a, tau }, k) => {
      const r = expected.results[k];
      const at = `${name} state ${k}`;
      // A quantity Pinocchio returned as NaN (ABA on Romeo's inertias) is left out of the
      // fixture and named in its errors: there the wasm must refuse it, naming the joint.
      const check = (key, compute) => {
        if (key in r) {
          close(compute(), r[key], `${at} ${key}`);
        } else {
          assert.ok(r.errors && key in r.errors, `${at}: ${key} is neither given nor explained`);
          assert.throws(compute, /joint '/, `${at} ${key}`);
        }
      };
      check('M', () => model.massMatrix(q));
      check('rnea', () => model.rnea(q, v, a));
      check('nle', () => model.nonlinearEffects(q, v));
      check('aba', () => model.aba(q, v, tau));
      check('Ag', () => model.centroidalMap(q));
      check('hg', () => model.centroidalMomentum(q, v));
      check('com', () => model.centerOfMass(q));
      const placements = model.framePlacements(q);
      assert.equal(placements.length, 16 * frames.length);
      for (const frame of input.frames) {
        const i = frames.indexOf(frame);
        assert.ok(i >= 0, `${at}: frame ${frame}`);
        close(placements.slice(16 * i, 16 * i + 16), r.frames[frame].placement, `${at} ${frame} placement`);
      }
    });
    model.free();
  }
});

test('typed arrays and plain arrays both go in; results are Float64Arrays', () => {
  const model = new RobotModel(fs.readFileSync(path.join(workspace, 'models/vehicle.urdf'), 'utf8'));
  const q = model.neutral();
  assert.ok(q instanceof Float64Array && q.length === 19 && q[6] === 1);
  const m = model.massMatrix(q);
  assert.ok(m instanceof Float64Array && m.length === 18 * 18);
  assert.ok(Math.abs(m[0] - 210) < 1e-9, `M[0][0] = ${m[0]}, the total mass`);
  assert.deepEqual(Array.from(model.massMatrix(Array.from(q))), Array.from(m));
});

test('bad input is a JavaScript Error with the library\'s message', () => {
  const vehicle = new RobotModel(fs.readFileSync(path.join(workspace, 'models/vehicle.urdf'), 'utf8'));
  const cases = [
    [() => new RobotModel('<robot'), /^URDF: malformed XML/],
    [() => new RobotModel('<robot name="r"><link name="a"/><link name="b"/></robot>'), /URDF/],
    [() => new RobotModel('<robot name="r"><link name="a"><inertial><mass value="-1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link></robot>'), /mass/],
    [() => vehicle.massMatrix(new Float64Array(3)), /^q has length 3, but the model needs 19$/],
    [() => vehicle.rnea(vehicle.neutral(), new Float64Array(18), new Float64Array(17)), /^a has length 17/],
    [() => vehicle.aba(Array(19).fill(0), new Float64Array(18), new Float64Array(18)), /norm 0, which should be 1/],
    [() => vehicle.centroidalMap([0, 0, 0, 0, 0, 0, 1, NaN, ...Array(11).fill(0)]), /^q\[7\] is not finite \(NaN\)$/],
    [() => new Simulation('moon'), /^unknown terrain 'moon'/],
    [() => new KernelBench('<robot', 1), /^URDF/],
    [() => new KernelBench(fs.readFileSync(path.join(workspace, 'models/vehicle.urdf'), 'utf8'), 1).run('fft', 1), /^unknown kernel 'fft'/],
  ];
  for (const [f, pattern] of cases) {
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  }
  // The model still works after refusing.
  assert.equal(vehicle.massMatrix(vehicle.neutral()).length, 324);
});

test('the simulation refuses out-of-range values with a message and keeps running', () => {
  const sim = new Simulation();
  const cases = [
    [() => sim.setCommand(5, 0), /^forward speed 5 m\/s is outside \[-1.5, 1.5\]$/],
    [() => sim.setCommand(0, Infinity), /^lateral speed inf m\/s is outside/],
    [() => sim.dropLoad(0), /^load mass 0 kg is outside \[1\.05\d*, 315(\.0*\d*)?\]$/],
    [() => sim.dropLoad(NaN), /^load mass NaN kg/],
    [() => sim.dropLoad(30, 2), /^drop height 2 m is outside \[0, 1\]$/],
    [() => sim.removeLoad(), /no load on the robot to remove/],
    [() => sim.setSmcParams(30, 0, 30, 150), /^sliding-mode parameter eta = 0 is outside \(0, 100000\]$/],
    [() => sim.setSmcParams(30, 1500, 30, -1), /^sliding-mode parameter gamma_1 = -1 is outside \[0, 10000\]$/],
    [() => sim.setController('lqr'), /^unknown controller 'lqr'/],
    [() => sim.advance(NaN), /^cannot advance by NaN s/],
    [() => sim.advance(1e6), /^cannot advance by 1000000 s/],
  ];
  for (const [f, pattern] of cases) {
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  }
  sim.advance(1);
  const s = sim.state();
  assert.ok(Math.abs(s.t - 1) < 1e-9 && !s.fallen && s.fault === null, JSON.stringify(s));
  const [lambda, eta, D, gamma] = sim.smcParams();
  assert.deepEqual([lambda, eta, D, gamma], [30, 1500, 30, 150]);
  const m = sim.transforms();
  assert.ok(m instanceof Float32Array);
  assert.equal(m.length, 16 * (sim.scene().links.length + 1));
  assert.ok(m.slice(-16).every((x) => x === 0), 'no load: zero matrix');
  assert.equal(sim.takeSamples().length % 7, 0);
  sim.free();
});

test('every built-in robot is a Simulation; a URDF is described on the fly, or refused naming why', () => {
  const robots = Simulation.robots();
  assert.deepEqual(robots, ['vehicle', 'go1', 'a1', 'solo12', 'anymal_c', 'hyq']);
  for (const name of robots) {
    const sim = new Simulation('flat', name);
    assert.equal(sim.robot, name);
    const scene = sim.scene();
    const mass = sim.state().massTrue;
    assert.equal(scene.robot, name);
    assert.ok(scene.standingHeight > 0.1 && scene.standingHeight < 1, `${name} stands ${scene.standingHeight} m`);
    assert.ok(Math.abs(scene.load.range[0] - 0.005 * mass) < 1e-9 * mass && Math.abs(scene.load.range[1] - 1.5 * mass) < 1e-9 * mass, `${name}: ${scene.load.range} for ${mass} kg`);
    assert.equal(scene.load.size.length, 3);
    assert.ok(scene.shapes.every((s) => ['box', 'cylinder', 'sphere'].includes(s.shape.type)), `${name}: primitives only`);
    assert.ok(scene.shapes.filter((s) => s.shape.type === 'sphere').length >= 4, `${name}: a sphere at each foot`);
    // Drawn along the links where the visuals are meshes: a torso box, and rods down each leg.
    assert.ok(scene.shapes.some((s) => s.link === 0 && s.shape.type === 'box' && s.shape.size[0] > 0.2), `${name}: a torso box`);
    assert.ok(scene.shapes.filter((s) => s.shape.type === 'cylinder').length >= 12, `${name}: three rods a leg at least`);
    const [vx, vy] = [sim.state().vxTarget, sim.state().vyTarget];
    assert.deepEqual([vx, vy], name === 'vehicle' ? [0.8, -0.2] : [0.3, 0]);
    sim.free();
  }
  assert.throws(() => new Simulation('flat', 'spot'), (e) => e instanceof Error && /spot/.test(e.message));
  const go1 = Simulation.fromUrdf('my_go1', fs.readFileSync(path.join(workspace, 'models/urdf/go1.urdf'), 'utf8'), 'slope');
  assert.equal(go1.robot, 'my_go1');
  assert.equal(go1.terrain, 'slope');
  go1.advance(1);
  assert.ok(!go1.state().fallen && go1.state().trotting);
  go1.free();
  const vehicle = fs.readFileSync(path.join(workspace, 'models/vehicle.urdf'), 'utf8');
  const threeLegs = `${vehicle.slice(0, vehicle.indexOf('<joint name="RR_hip_roll"'))}</robot>`;
  assert.throws(() => Simulation.fromUrdf('three', threeLegs), (e) => e instanceof Error && /found 3 legs/.test(e.message));
  assert.throws(() => Simulation.fromUrdf('bad', '<robot'), (e) => e instanceof Error && /URDF/.test(e.message));
});

test('the panic hook writes the panic\'s message to the console', () => {
  const logged = [];
  const original = console.error;
  console.error = (...args) => logged.push(args.join(' '));
  try {
    assert.throws(() => debugPanic('checking the hook'), (e) => e instanceof WebAssembly.RuntimeError);
  } finally {
    console.error = original;
  }
  assert.equal(logged.length, 1);
  assert.match(logged[0], /^trot_wasm panicked: panicked at .*bindings\.rs.*checking the hook/s);
});

test('every benchmark kernel runs in WebAssembly', () => {
  for (const file of ['models/vehicle.urdf', 'oracle-tests/urdf/hyq.urdf']) {
    const bench = new KernelBench(fs.readFileSync(path.join(workspace, file), 'utf8'), 7);
    assert.equal(bench.nv, 18);
    for (const kernel of ['fk', 'rnea', 'crba', 'aba', 'ccrba', 'jacobians', 'dccrba']) {
      assert.ok(Number.isFinite(bench.run(kernel, 70)), `${file} ${kernel}`);
    }
    bench.free();
  }
});
