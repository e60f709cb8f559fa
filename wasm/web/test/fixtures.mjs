// What the Node tests share: the workspace's path, and Pinocchio's committed answers
// (oracle-tests/fixtures) with the check of a RobotModel class against them, at the tolerance of
// the Rust conformance tests. test/wasm.test.mjs runs it on the demo's build, test/pkg.test.mjs
// on the npm package installed from its tarball.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const workspace = path.resolve(web, '../..');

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

/** Every fixture whose URDF is committed. */
export const fixtures = fs
  .readdirSync(path.join(workspace, 'oracle-tests/fixtures'))
  .filter((f) => f.endsWith('.json'))
  .map((f) => JSON.parse(fs.readFileSync(path.join(workspace, 'oracle-tests/fixtures', f), 'utf8')))
  .filter((f) => fs.existsSync(path.join(workspace, f.input.urdf)));

/** Checks `RobotModel` (the class of a build) against one fixture, every state of it: M, RNEA,
 * nonlinear effects, ABA, Ag, hg, the centre of mass, frame placements, and in a derivatives
 * fixture RNEA's and ABA's derivatives. Returns the number of states whose derivatives it checked. */
export function checkAgainstPinocchio(RobotModel, { input, expected }) {
  let derivatives = 0;
  const name = path.basename(input.urdf);
  const model = new RobotModel(fs.readFileSync(path.join(workspace, input.urdf), 'utf8'), input.root === 'free_flyer');
  assert.equal(model.nq, expected.nq, name);
  assert.equal(model.nv, expected.nv, name);
  assert.deepEqual(model.jointNames(), expected.joint_names, name);
  assert.ok(Math.abs(model.totalMass - expected.total_mass) < 1e-9 * expected.total_mass, name);
  const frames = model.frameNames();
  input.states.forEach(({ q, v, a, tau, fext: forces }, k) => {
    const r = expected.results[k];
    const at = `${name} state ${k}`;
    // A derivatives fixture's odd states carry external forces, one [6] per joint: there
    // Pinocchio's rnea and aba (and their derivatives) are with them.
    const fext = forces === undefined ? undefined : forces.flat();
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
    check('rnea', () => model.rnea(q, v, a, fext));
    check('nle', () => model.nonlinearEffects(q, v));
    check('aba', () => model.aba(q, v, tau, fext));
    if (input.derivatives) {
      const rnea = model.rneaDerivatives(q, v, a, fext);
      close(rnea.tau, r.rnea, `${at} rneaDerivatives tau`);
      check('rnea_dq', () => rnea.dtauDq);
      check('rnea_dv', () => rnea.dtauDv);
      // Computed once; where Pinocchio's ABA gave NaN (Romeo) every call throws.
      let found;
      const aba = () => (found ??= model.abaDerivatives(q, v, tau, fext));
      check('aba_dq', () => aba().ddqDq);
      check('aba_dv', () => aba().ddqDv);
      check('aba_dtau', () => aba().ddqDtau);
      if (found) close(found.ddq, r.aba, `${at} abaDerivatives ddq`);
      derivatives += 1;
    }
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
  return derivatives;
}
