// spatial-wasm in a few lines: a URDF robot's mass matrix, inverse and forward dynamics (with an
// external force), their derivatives, and an error caught.
//
//   node example.mjs [hopper.urdf]
//
// The default URDF is the repository's spatial/examples/hopper.urdf (a 10 kg torso, a thigh and
// a shank: 12 kg); outside the repository, give its path.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { RobotModel } from 'spatial-wasm';

const file = process.argv[2] ?? fileURLToPath(new URL('../../spatial/examples/hopper.urdf', import.meta.url));
const robot = new RobotModel(readFileSync(file, 'utf8')); // floating base: a free-flyer root_joint
const { nq, nv } = robot;
console.log(`${robot.name}: nq ${nq}, nv ${nv}, joints ${robot.jointNames().join(', ')}, total mass ${robot.totalMass} kg`);

/** A vector printed with 6 decimals. @param {ArrayLike<number>} x */
const show = (x) => `[${Array.from(x, (y) => y.toFixed(6)).join(', ')}]`;

// q: the base at the origin, upright ([x, y, z, qx, qy, qz, qw]), then the hip and the knee bent.
const q = robot.neutral();
q.set([0.4, -0.7], 7);
const zero = new Float64Array(nv);

// M(q), nv x nv row-major: M[i][j] is m[i * nv + j]. Its first entry is the total mass.
const m = robot.massMatrix(q);
console.log(`M[0][0] = ${m[0].toFixed(6)}, diagonal ${show(Array.from({ length: nv }, (_, i) => m[i * nv + i]))}`);

// Inverse dynamics at rest: the torques that hold the robot against gravity, g(q). The base's
// vertical one is its weight, 12 kg x 9.81 m/s^2.
console.log(`rnea(q, 0, 0) = ${show(robot.rnea(q, zero, zero))}`);

// Forward dynamics with no torque: the whole robot falls freely, its base at -9.81 m/s^2.
console.log(`aba(q, 0, 0) = ${show(robot.aba(q, zero, zero))}`);

// External forces: 6 numbers per joint (force, then moment, in the joint's frame), root_joint
// first. Holding the robot up at its centre of mass by the base leaves the base nothing to do.
const weight = robot.totalMass * 9.81;
const [cx, cy] = robot.centerOfMass(q);
const fext = new Float64Array(6 * robot.jointCount);
fext.set([0, 0, weight, cy * weight, -cx * weight, 0]);
console.log(`rnea(q, 0, 0, fext) = ${show(robot.rnea(q, zero, zero, fext))}`);

// Derivatives at a moving state: nv x nv row-major matrices, column j along v's direction j.
const v = Float64Array.from({ length: nv }, (_, i) => 0.1 * (i + 1));
const a = Float64Array.from({ length: nv }, (_, i) => 0.2 - 0.05 * i);
const { tau, dtauDq, dtauDv } = robot.rneaDerivatives(q, v, a);
console.log(`rneaDerivatives: tau ${show(tau)}, dtauDq and dtauDv ${dtauDq.length} and ${dtauDv.length} numbers (${nv} x ${nv})`);
const { ddq, ddqDtau } = robot.abaDerivatives(q, v, tau);
// ddq inverts the RNEA, and ddqDtau is M^-1: ddqDtau M is the identity.
let worst = 0;
for (let i = 0; i < nv; i++) {
  for (let j = 0; j < nv; j++) {
    let sum = 0;
    for (let k = 0; k < nv; k++) sum += ddqDtau[i * nv + k] * m[k * nv + j];
    worst = Math.max(worst, Math.abs(sum - (i === j ? 1 : 0)));
  }
}
console.log(`abaDerivatives: ddq ${show(ddq)}, max |ddqDtau M - I| = ${worst.toExponential(1)}`);

// Bad input throws an Error naming the culprit; the model stays usable.
try {
  robot.massMatrix([0, 0, 0]);
} catch (e) {
  console.log(`caught: ${e instanceof Error ? e.message : e}`);
}
robot.free();
