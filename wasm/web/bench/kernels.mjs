// `npm run bench`: the dynamics kernels (fk, rnea, crba, aba, ccrba, jacobians, dccrba) in
// WebAssembly under Node against the same kernels native (a release build), on the same
// states, for the paper's vehicle and HyQ. Prints ns per call and the wasm/native ratio.
//
//   npm run bench                  # builds pkg/ first if it is missing
//   npm run bench -- --json        # also the raw figures as JSON
//
// Both sides: the best of 30 batches of 2000 calls, cycling through 64 states drawn by the
// crate's seeded SplitMix64 (wasm/src/kernels.rs), seed 7.

import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildWasm } from '../build.mjs';

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const workspace = path.resolve(web, '../..');
const MODELS = { vehicle: 'models/vehicle.urdf', hyq: 'oracle-tests/urdf/hyq.urdf' };
const KERNELS = ['fk', 'rnea', 'crba', 'aba', 'ccrba', 'jacobians', 'dccrba'];
const BATCH = 2000;
const REPEATS = 30;
const SEED = 7;
const STATES = 64;

function native() {
  const args = ['run', '--quiet', '--release', '-p', 'wasm', '--bin', 'kernels', '--', ...Object.values(MODELS)];
  const r = spawnSync('cargo', args, { cwd: workspace, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) throw new Error(`cargo ${args.join(' ')} failed`);
  return JSON.parse(r.stdout);
}

async function wasm() {
  const glue = path.join(web, 'pkg', 'trot_wasm.js');
  if (!fs.existsSync(glue)) buildWasm();
  const { initSync, KernelBench } = await import(glue);
  initSync({ module: fs.readFileSync(path.join(web, 'pkg', 'trot_wasm_bg.wasm')) });
  const out = {};
  for (const [name, file] of Object.entries(MODELS)) {
    const bench = new KernelBench(fs.readFileSync(path.join(workspace, file), 'utf8'), SEED);
    const kernels = {};
    const checksums = {};
    for (const kernel of KERNELS) {
      checksums[kernel] = bench.run(kernel, STATES);
      bench.run(kernel, BATCH);
      let best = Infinity;
      for (let k = 0; k < REPEATS; k++) {
        const start = performance.now();
        bench.run(kernel, BATCH);
        best = Math.min(best, performance.now() - start);
      }
      kernels[kernel] = (best / BATCH) * 1e6;
    }
    out[name] = { nv: bench.nv, kernels, checksums };
    bench.free();
  }
  return out;
}

const nativeFigures = native();
const wasmFigures = await wasm();
const pad = (s, n) => String(s).padStart(n);
console.log(`dynamics kernels, ns per call (best of ${REPEATS} x ${BATCH}); wasm in Node ${process.version}, native release build`);
for (const name of Object.keys(MODELS)) {
  console.log(`\n${name} (nv = ${wasmFigures[name].nv})`);
  console.log(`${'kernel'.padEnd(10)}${pad('native', 10)}${pad('wasm', 10)}${pad('wasm/native', 13)}`);
  for (const kernel of KERNELS) {
    const n = nativeFigures[name].kernels[kernel];
    const w = wasmFigures[name].kernels[kernel];
    console.log(`${kernel.padEnd(10)}${pad(n.toFixed(0), 10)}${pad(w.toFixed(0), 10)}${pad((w / n).toFixed(2), 13)}`);
  }
}
// The same states on both sides: the kernels' sums over them agree to round-off.
for (const name of Object.keys(MODELS)) {
  for (const kernel of KERNELS) {
    const [n, w] = [nativeFigures[name].checksums[kernel], wasmFigures[name].checksums[kernel]];
    if (!(Math.abs(n - w) <= 1e-9 * (1 + Math.abs(n)))) throw new Error(`${name} ${kernel}: native sum ${n}, wasm ${w}: not the same states`);
  }
}
console.log('\nsame states on both sides: every kernel\'s sum over the 64 states agrees to 1e-9');
if (process.argv.includes('--json')) console.log(JSON.stringify({ native: nativeFigures, wasm: wasmFigures }));
