// The npm package of the dynamics library, wasm/pkg, as a user gets it: packed by `npm pack`,
// installed from the tarball into a fresh directory with no network, imported by its name
// under Node and checked against Pinocchio's committed answers; its example run and its output
// checked; the example type-checked against the package's TypeScript declarations; and no demo
// in it.
//
// Needs `npm run build` (or `npm run build:pkg`) first: it packs wasm/pkg as built.

import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, test } from 'node:test';
import { pathToFileURL } from 'node:url';

import { LIBRARY_FILES, libraryPkg } from '../build.mjs';
import { checkAgainstPinocchio, fixtures, web, workspace } from './fixtures.mjs';

for (const f of LIBRARY_FILES) {
  assert.ok(fs.existsSync(path.join(libraryPkg, f)), `wasm/pkg/${f} is not built: run \`npm run build:pkg\` in wasm/web first`);
}

/** Runs `cmd args` in `cwd`; returns its standard output, or throws with its standard error. */
function run(cmd, args, cwd) {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8' });
  if (r.error) throw r.error;
  assert.equal(r.status, 0, `${cmd} ${args.join(' ')} exited with ${r.status}:\n${r.stdout}\n${r.stderr}`);
  return r.stdout;
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'spatial-wasm-'));
after(() => fs.rmSync(tmp, { recursive: true, force: true }));

const [packed] = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', tmp], libraryPkg));
const manifest = JSON.parse(fs.readFileSync(path.join(libraryPkg, 'package.json'), 'utf8'));
fs.writeFileSync(path.join(tmp, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', path.join(tmp, packed.filename)], tmp);
const installed = path.join(tmp, 'node_modules', 'spatial-wasm');
// Imported by name from the user's directory, as `import ... from 'spatial-wasm'` there does.
fs.writeFileSync(path.join(tmp, 'load.mjs'), "export * from 'spatial-wasm';\nexport { default } from 'spatial-wasm';\n");
const lib = await import(pathToFileURL(path.join(tmp, 'load.mjs')).href);

test('the tarball holds the library, its declarations, README and example, and nothing else', () => {
  assert.equal(packed.name, 'spatial-wasm');
  assert.equal(packed.version, '0.1.0');
  const files = packed.files.map((f) => f.path).sort();
  assert.deepEqual(files, ['README.md', 'package.json', ...manifest.files].sort());
  for (const f of files) assert.ok(fs.existsSync(path.join(installed, f)), `installed ${f}`);
  const wasm = fs.statSync(path.join(installed, 'spatial_wasm_bg.wasm')).size;
  const demo = fs.statSync(path.join(web, 'pkg', 'trot_wasm_bg.wasm')).size;
  console.log(`spatial-wasm: ${wasm} bytes of wasm (the demo's: ${demo}), tarball ${packed.size} bytes`);
  assert.ok(wasm < demo / 2, `the library's wasm (${wasm} bytes) is not the demo's (${demo} bytes)`);
});

test('no demo: RobotModel and the panic check are exported, Simulation and KernelBench are not', () => {
  assert.deepEqual(Object.keys(lib).sort(), ['RobotModel', 'debugPanic', 'default', 'initSync', 'start']);
  const declarations = fs.readFileSync(path.join(installed, 'spatial_wasm.d.ts'), 'utf8');
  assert.doesNotMatch(declarations, /Simulation|KernelBench/);
  assert.match(declarations, /export class RobotModel/);
});

test('imported by name in Node, the package is ready and agrees with Pinocchio on every committed fixture robot', async () => {
  // Node's entry has instantiated the module; init() is then a no-op that resolves.
  await lib.default();
  assert.ok(fixtures.length >= 9, `${fixtures.length} fixtures`);
  let derivatives = 0;
  for (const fixture of fixtures) derivatives += checkAgainstPinocchio(lib.RobotModel, fixture);
  if (fixtures.some((f) => f.input.derivatives)) assert.ok(derivatives > 0);
});

test('the TypeScript declarations type the derivatives as interfaces and the inputs as array-likes', () => {
  const d = fs.readFileSync(path.join(installed, 'spatial_wasm.d.ts'), 'utf8');
  assert.match(d, /export interface RneaDerivatives \{[^}]*tau: Float64Array;[^}]*dtauDq: Float64Array;[^}]*dtauDv: Float64Array;/);
  assert.match(d, /export interface AbaDerivatives \{[^}]*ddq: Float64Array;[^}]*ddqDq: Float64Array;[^}]*ddqDv: Float64Array;[^}]*ddqDtau: Float64Array;/);
  const any = 'ArrayLike<number>';
  assert.ok(d.includes(`rneaDerivatives(q: ${any}, v: ${any}, a: ${any}, fext?: ${any} | null): RneaDerivatives;`), 'rneaDerivatives');
  assert.ok(d.includes(`abaDerivatives(q: ${any}, v: ${any}, tau: ${any}, fext?: ${any} | null): AbaDerivatives;`), 'abaDerivatives');
  assert.ok(d.includes('constructor(urdf: string, floatingBase?: boolean | null);'), 'constructor');
  // The Rust docs are carried over, Pinocchio's names among them.
  assert.match(d, /computeRNEADerivatives/);
});

const HOPPER = path.join(workspace, 'spatial/examples/hopper.urdf');
const G = 9.81;

/** The numbers of the output line that starts with `label`, between its brackets. */
function numbers(output, label) {
  const line = output.split('\n').find((l) => l.startsWith(label));
  assert.ok(line, `no line starting with ${label} in:\n${output}`);
  const m = line.slice(label.length).match(/\[([^\]]*)\]/);
  assert.ok(m, line);
  return m[1].split(', ').map(Number);
}

/** Every |got[i] - expected[i]| within `tolerance`. */
function within(got, expected, tolerance, what) {
  assert.equal(got.length, expected.length, what);
  got.forEach((x, i) => assert.ok(Math.abs(x - expected[i]) <= tolerance, `${what}[${i}]: ${x} for ${expected[i]}`));
}

test('the example runs from the installed package and prints the hopper\'s dynamics', () => {
  const out = run(process.execPath, [path.join(installed, 'example.mjs'), HOPPER], tmp);
  console.log(out.trimEnd());
  assert.match(out, /^hopper: nq 9, nv 8, joints root_joint, hip, knee, total mass 12 kg$/m);
  // The first entry of M is the total mass; at rest the base's vertical torque is the weight,
  // and with no torque the hopper falls freely.
  assert.match(out, /^M\[0\]\[0\] = 12\.000000,/m);
  const rest = numbers(out, 'rnea(q, 0, 0) =');
  within(rest.slice(0, 4), [0, 0, 12 * G, 0], 1e-6, 'rnea at rest');
  within(numbers(out, 'aba(q, 0, 0) ='), [0, 0, -G, 0, 0, 0, 0, 0], 1e-6, 'free fall');
  // Held at the centre of mass by the base: no base torque left, the legs' unchanged.
  const held = numbers(out, 'rnea(q, 0, 0, fext) =');
  within(held, [0, 0, 0, 0, 0, 0, ...rest.slice(6)], 1e-6, 'held');
  assert.ok(Math.abs(rest[6]) > 0.1, `the bent hip holds its leg: ${rest[6]}`);
  // ABA's derivatives at RNEA's torques give back the accelerations, and ddqDtau M = I.
  assert.match(out, /dtauDq and dtauDv 64 and 64 numbers \(8 x 8\)/);
  within(numbers(out, 'abaDerivatives: ddq'), Array.from({ length: 8 }, (_, i) => 0.2 - 0.05 * i), 1e-6, 'ddq');
  const worst = Number(out.match(/max \|ddqDtau M - I\| = (\S+)/)[1]);
  assert.ok(worst < 1e-9, `ddqDtau M - I: ${worst}`);
  assert.match(out, /^caught: q has length 3, but the model needs 9$/m);
});

test('the example type-checks against the package\'s declarations (tsc --strict --checkJs)', () => {
  const tsc = path.join(web, 'node_modules', 'typescript', 'bin', 'tsc');
  const types = path.join(web, 'node_modules', '@types');
  const flags = ['--noEmit', '--strict', '--checkJs', '--allowJs', '--module', 'nodenext', '--target', 'es2022', '--typeRoots', types, '--types', 'node'];
  run(process.execPath, [tsc, ...flags, path.join(installed, 'example.mjs')], tmp);
  // And a misuse is caught: a string where a vector goes, a field the derivatives lack.
  fs.writeFileSync(path.join(tmp, 'misuse.mjs'), "import { RobotModel } from 'spatial-wasm';\nconst r = new RobotModel('');\nr.massMatrix('q');\nconsole.log(r.rneaDerivatives([], [], []).ddq);\n");
  const r = spawnSync(process.execPath, [tsc, ...flags, path.join(tmp, 'misuse.mjs')], { cwd: tmp, encoding: 'utf8' });
  assert.equal(r.status, 2, r.stdout);
  assert.match(r.stdout, /misuse\.mjs\(3,14\): error TS2345: Argument of type 'string' is not assignable to parameter of type 'ArrayLike<number>'/);
  assert.match(r.stdout, /misuse\.mjs\(4,43\): error TS2339: Property 'ddq' does not exist on type 'RneaDerivatives'/);
});
