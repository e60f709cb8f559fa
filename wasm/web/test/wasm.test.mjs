// The WebAssembly build under Node: the dynamics library against Pinocchio's committed answers
// (oracle-tests/fixtures, the tolerance of the Rust conformance tests), external forces and the
// RNEA and ABA derivatives (against Pinocchio, and against finite differences taken here), errors
// as exceptions with the library's message, the panic hook, the simulation and the kernel
// benchmark.
//
// Needs `npm run build` (or `node build.mjs --wasm-only`) first: it loads pkg/.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { checkAgainstPinocchio, fixtures, web, workspace } from './fixtures.mjs';

const pkg = path.join(web, 'pkg');
assert.ok(fs.existsSync(path.join(pkg, 'trot_wasm.js')), 'pkg/ is not built: run `npm run build` in wasm/web first');
const { initSync, RobotModel, Simulation, KernelBench, debugPanic } = await import(path.join(pkg, 'trot_wasm.js'));
initSync({ module: fs.readFileSync(path.join(pkg, 'trot_wasm_bg.wasm')) });

test('the wasm dynamics agree with Pinocchio on every committed fixture robot', () => {
  assert.ok(fixtures.length >= 9, `${fixtures.length} fixtures`);
  let derivatives = 0;
  for (const fixture of fixtures) derivatives += checkAgainstPinocchio(RobotModel, fixture);
  // The derivatives fixtures (<name>_derivatives.json) are checked where they exist.
  if (fixtures.some((f) => f.input.derivatives)) assert.ok(derivatives > 0);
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

// External forces and the RNEA and ABA derivatives, against finite differences taken here.

const HOPPER = 'spatial/examples/hopper.urdf';
const urdf = (file) => fs.readFileSync(path.join(workspace, file), 'utf8');

/** max |got - expected| <= tolerance (1 + max |expected|). */
function near(got, expected, tolerance, what) {
  const [g, e] = [Array.from(got), Array.from(expected)];
  assert.equal(g.length, e.length, `${what}: ${g.length} values for ${e.length}`);
  const scale = 1 + Math.max(0, ...e.map(Math.abs));
  const worst = Math.max(0, ...g.map((x, i) => Math.abs(x - e[i])));
  assert.ok(worst <= tolerance * scale, `${what}: error ${worst} over ${tolerance * scale}`);
}

/** The row-major product of two row-major n x n matrices. */
function product(x, y, n) {
  const out = new Float64Array(n * n);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < n; k++) {
      for (let j = 0; j < n; j++) out[i * n + j] += x[i * n + k] * y[k * n + j];
    }
  }
  return out;
}

const identity = (n) => Float64Array.from({ length: n * n }, (_, i) => (i % (n + 1) === 0 ? 1 : 0));

/** The row-major n x n Jacobian of f by central differences: column k is
 * (f(step(k, h)) - f(step(k, -h))) / 2h. */
function centralDifference(f, step, n, h = 1e-6) {
  const out = new Float64Array(n * n);
  for (let k = 0; k < n; k++) {
    const [plus, minus] = [f(step(k, h)), f(step(k, -h))];
    for (let i = 0; i < n; i++) out[i * n + k] = (plus[i] - minus[i]) / (2 * h);
  }
  return out;
}

/** x + h e_k. */
const along = (x) => (k, h) => {
  const out = Float64Array.from(x);
  out[k] += h;
  return out;
};

/** q moved by h along tangent direction k, for a free-flyer whose base has the identity
 * orientation followed by 1-dof joints: translation, then rotation about the base's axis k - 3
 * (the quaternion (sin(h/2) e, cos(h/2)), translation unchanged), then q[k + 1]. */
const tangent = (q) => {
  assert.deepEqual(Array.from(q.slice(3, 7)), [0, 0, 0, 1], 'the base orientation is the identity');
  return (k, h) => {
    const out = Float64Array.from(q);
    if (k < 3) out[k] += h;
    else if (k < 6) {
      out[k] = Math.sin(h / 2);
      out[6] = Math.cos(h / 2);
    } else out[k + 1] += h;
    return out;
  };
};

/** A state of a free-flyer with 1-dof joints: the base at p with the identity orientation,
 * the joints bent, a velocity and an acceleration in every direction, and external forces on
 * every body. */
function state(model) {
  const q = model.neutral();
  q.set([0.1, -0.2, 0.4]);
  for (let i = 7; i < model.nq; i++) q[i] = 0.6 * Math.sin(1.7 * i) - 0.3;
  const v = Float64Array.from({ length: model.nv }, (_, i) => Math.cos(2.3 * i + 0.5));
  const a = Float64Array.from({ length: model.nv }, (_, i) => 0.8 * Math.sin(1.1 * i + 0.2));
  const fext = Float64Array.from({ length: 6 * model.jointCount }, (_, i) => 4 * Math.sin(0.9 * i + 1));
  return { q, v, a, fext };
}

test('jointCount sizes fext: jointNames().length, the free-flyer counted', () => {
  const hopper = new RobotModel(urdf(HOPPER));
  assert.equal(hopper.jointCount, 3);
  assert.deepEqual(hopper.jointNames(), ['root_joint', 'hip', 'knee']);
  assert.equal(new RobotModel(urdf(HOPPER), false).jointCount, 2);
  const vehicle = new RobotModel(urdf('models/vehicle.urdf'));
  assert.equal(vehicle.jointCount, vehicle.jointNames().length);
  assert.equal(vehicle.jointCount, 13);
});

test('fext: a force on the free-flyer base changes its 6 torques by minus that force', () => {
  const model = new RobotModel(urdf(HOPPER));
  const zero = new Float64Array(model.nv);
  const f = [3, -2, 5, 0.4, -0.7, 0.2];
  const fext = [...f, ...Array(12).fill(0)];
  const bent = model.neutral();
  bent.set([0.5, -0.8], 7);
  for (const q of [model.neutral(), bent]) {
    for (const [v, a] of [[zero, zero], [state(model).v, state(model).a]]) {
      const free = model.rnea(q, v, a);
      const pushed = model.rnea(q, v, a, fext);
      // J^T f on the base body is f itself (the free-flyer's velocity is in the base's frame);
      // the joints below it feel nothing.
      near(Array.from(pushed, (x, i) => x - free[i]), [...f.map((x) => -x), 0, 0], 1e-12, 'tau(fext) - tau');
    }
    // No forces, and null or undefined, are the same as none.
    near(model.rnea(q, zero, zero, new Float64Array(18)), model.rnea(q, zero, zero), 1e-15, 'zero fext');
    near(model.rnea(q, zero, zero, null), model.rnea(q, zero, zero), 0, 'null fext');
    near(model.rnea(q, zero, zero, undefined), model.rnea(q, zero, zero), 0, 'undefined fext');
  }
  // Holding the whole hopper up by its base, at the centre of mass: no torque is left for the
  // base to need (the base frame is the world's at neutral).
  const q = model.neutral();
  const weight = model.totalMass * 9.81;
  const [cx, cy] = model.centerOfMass(q);
  const held = model.rnea(q, zero, zero, [0, 0, weight, cy * weight, -cx * weight, 0, ...Array(12).fill(0)]);
  near(held.slice(0, 6), new Float64Array(6), 1e-12, 'held by the base');
  // ABA with the same forces inverts RNEA with them; a plain array is the same as a typed one.
  const { v, a, fext: forces } = state(model);
  const tau = model.rnea(bent, v, a, forces);
  near(model.aba(bent, v, tau, Array.from(forces)), a, 1e-9, 'aba(rnea(a, fext), fext)');
  assert.deepEqual(Array.from(model.rnea(bent, v, a, Array.from(forces))), Array.from(tau));
});

test('rneaDerivatives agree with central differences of rnea, with and without fext', () => {
  for (const file of [HOPPER, 'models/vehicle.urdf']) {
    const model = new RobotModel(urdf(file));
    const { nv } = model;
    const { q, v, a, fext: forces } = state(model);
    for (const fext of [undefined, forces]) {
      const at = `${path.basename(file)} ${fext ? 'with' : 'without'} fext`;
      const d = model.rneaDerivatives(q, v, a, fext);
      assert.deepEqual(Object.keys(d).sort(), ['dtauDq', 'dtauDv', 'tau']);
      assert.ok(d.dtauDq instanceof Float64Array && d.dtauDq.length === nv * nv && d.dtauDv.length === nv * nv);
      near(d.tau, model.rnea(q, v, a, fext), 1e-12, `${at}: tau`);
      const dv = centralDifference((x) => model.rnea(q, x, a, fext), along(v), nv);
      near(d.dtauDv, dv, 1e-6, `${at}: dtauDv`);
      const dq = centralDifference((x) => model.rnea(x, v, a, fext), tangent(q), nv);
      near(d.dtauDq, dq, 1e-6, `${at}: dtauDq`);
      // d tau / da is the mass matrix.
      near(centralDifference((x) => model.rnea(q, v, x, fext), along(a), nv), model.massMatrix(q), 1e-6, `${at}: dtau/da`);
    }
    model.free();
  }
});

test('abaDerivatives: ddqDtau times the mass matrix is the identity, and central differences of aba', () => {
  for (const file of [HOPPER, 'models/vehicle.urdf']) {
    const model = new RobotModel(urdf(file));
    const { nv } = model;
    const { q, v, a, fext: forces } = state(model);
    for (const fext of [undefined, forces]) {
      const at = `${path.basename(file)} ${fext ? 'with' : 'without'} fext`;
      const tau = model.rnea(q, v, a, fext);
      const d = model.abaDerivatives(q, v, tau, fext);
      assert.deepEqual(Object.keys(d).sort(), ['ddq', 'ddqDq', 'ddqDtau', 'ddqDv']);
      near(d.ddq, a, 1e-9, `${at}: ddq`);
      near(d.ddq, model.aba(q, v, tau, fext), 1e-12, `${at}: ddq is aba's`);
      const m = model.massMatrix(q);
      near(product(d.ddqDtau, m, nv), identity(nv), 1e-9, `${at}: ddqDtau M`);
      near(product(m, d.ddqDtau, nv), identity(nv), 1e-9, `${at}: M ddqDtau`);
      near(d.ddqDtau, centralDifference((x) => model.aba(q, v, x, fext), along(tau), nv), 1e-6, `${at}: ddqDtau`);
      near(d.ddqDv, centralDifference((x) => model.aba(q, x, tau, fext), along(v), nv), 1e-6, `${at}: ddqDv`);
      near(d.ddqDq, centralDifference((x) => model.aba(x, v, tau, fext), tangent(q), nv), 1e-6, `${at}: ddqDq`);
      // d ddq / dv = -M^-1 d tau / dv at the accelerations ABA gives.
      const { dtauDv } = model.rneaDerivatives(q, v, d.ddq, fext);
      near(d.ddqDv, product(d.ddqDtau, dtauDv, nv).map((x) => -x), 1e-9, `${at}: ddqDv = -M^-1 dtauDv`);
    }
    model.free();
  }
});

test('a bad fext, or a bad state for the derivatives, is an Error naming it', () => {
  const model = new RobotModel(urdf(HOPPER));
  const { q, v, a, fext } = state(model);
  const tau = model.rnea(q, v, a);
  const spoiled = (k, x) => {
    const out = Float64Array.from(fext);
    out[k] = x;
    return out;
  };
  const cases = [
    [() => model.rnea(q, v, a, new Float64Array(5)), /^fext has length 5, but the model needs 18$/],
    [() => model.rnea(q, v, a, []), /^fext has length 0, but the model needs 18$/],
    [() => model.aba(q, v, tau, Array(24).fill(0)), /^fext has length 24, but the model needs 18$/],
    [() => model.rneaDerivatives(q, v, a, fext.slice(0, 12)), /^fext has length 12, but the model needs 18$/],
    [() => model.abaDerivatives(q, v, tau, [...fext, 0]), /^fext has length 19, but the model needs 18$/],
    [() => model.rnea(q, v, a, spoiled(7, NaN)), /^fext\[7\] is not finite \(NaN\)$/],
    [() => model.aba(q, v, tau, spoiled(0, NaN)), /^fext\[0\] is not finite \(NaN\)$/],
    [() => model.rneaDerivatives(q, v, a, spoiled(17, Infinity)), /^fext\[17\] is not finite \(inf\)$/],
    [() => model.abaDerivatives(q, v, tau, spoiled(9, -Infinity)), /^fext\[9\] is not finite \(-inf\)$/],
    [() => model.rnea(q, v, a, ['x', ...Array(17).fill(0)]), /^fext\[0\] is not finite \(NaN\)$/],
    [() => model.rneaDerivatives(new Float64Array(3), v, a), /^q has length 3, but the model needs 9$/],
    [() => model.rneaDerivatives(q, v, a.slice(1)), /^a has length 7, but the model needs 8$/],
    [() => model.abaDerivatives(q, [NaN, ...v.slice(1)], tau), /^v\[0\] is not finite \(NaN\)$/],
    [() => model.abaDerivatives(q, v, tau.slice(2)), /^tau has length 6, but the model needs 8$/],
    [() => model.abaDerivatives(new Float64Array(9), v, tau), /norm 0, which should be 1/],
  ];
  for (const [f, pattern] of cases) {
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message), String(pattern));
  }
  // The model still works after refusing.
  near(model.abaDerivatives(q, v, tau, fext).ddq, model.aba(q, v, tau, fext), 1e-12, 'after errors');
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
  assert.equal(sim.scene().sampleWidth, 9);
  assert.equal(sim.takeSamples().length % 9, 0);
  sim.free();
});

test('with the estimator ("kf") the estimated height and speed follow the true ones; a bad name is refused', () => {
  const sim = new Simulation();
  assert.equal(sim.estimator, 'truth', 'the default');
  assert.equal(sim.state().estimator, 'truth');
  sim.advance(0.5);
  sim.setEstimator('kf');
  assert.equal(sim.estimator, 'kf');
  const s0 = sim.state();
  assert.equal(s0.estimator, 'kf');
  assert.equal(s0.t, 0, 'switching starts the run again');
  assert.equal(sim.takeSamples().length, 0, 'and its plot samples');
  sim.advance(4);
  const width = sim.scene().sampleWidth;
  const flat = sim.takeSamples();
  const rows = [];
  for (let i = 0; i + width <= flat.length; i += width) rows.push(flat.subarray(i, i + width));
  // [t, z, zDes, massEstimate, massTrue, vxError, vyError, zEstimate, vxErrorEstimate]; the
  // trot has started from 1 s on. The speed errors are against the same command, so their
  // difference is estimated minus true speed.
  const trot = rows.filter((r) => r[0] > 1);
  assert.ok(trot.length > 290, `${trot.length} samples`);
  const mean = (f) => trot.reduce((a, r) => a + f(r), 0) / trot.length;
  const dz = mean((r) => Math.abs(r[7] - r[1]));
  const dvx = mean((r) => Math.abs(r[8] - r[5]));
  const maxDz = Math.max(...trot.map((r) => Math.abs(r[7] - r[1])));
  console.log(`kf on the vehicle, 1 to 4 s of trot: mean |z estimate - z| ${(1000 * dz).toFixed(2)} mm (max ${(1000 * maxDz).toFixed(2)} mm), mean |vx estimate - vx| ${dvx.toFixed(4)} m/s`);
  assert.ok(dz < 0.02, `mean height error ${dz} m`);
  assert.ok(maxDz < 0.02, `largest height error ${maxDz} m`);
  assert.ok(dvx < 0.1, `mean forward speed error ${dvx} m/s`);
  assert.ok(dz > 0, 'the estimate is not the truth itself');
  const s = sim.state();
  assert.ok(!s.fallen && s.trotting && s.fault === null, JSON.stringify(s));
  assert.ok(Math.abs(s.zEstimate - s.z) < 0.02 && Math.abs(s.vxEstimate - s.vx) < 0.2, JSON.stringify(s));
  assert.throws(() => sim.setEstimator('bogus'), (e) => e instanceof Error && /^unknown estimator 'bogus': use "kf" or "truth"$/.test(e.message));
  assert.equal(sim.estimator, 'kf', 'a refused name changes nothing');
  assert.ok(sim.state().t > 3.9, 'and does not start again');
  sim.reset();
  assert.equal(sim.estimator, 'kf', 'reset keeps it');
  sim.setEstimator('truth');
  sim.advance(1);
  assert.equal(sim.state().estimator, 'truth');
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
  assert.match(logged[0], /^spatial-wasm panicked: panicked at .*bindings\.rs.*checking the hook/s);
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
