// `npm run build`: the release WebAssembly of the `wasm` crate, its JavaScript glue, and the page,
// bundled into dist/ (relative paths only, nothing fetched from the network at run time); then the
// npm package of the dynamics library alone, wasm/pkg (the `spatial-wasm` crate).
// `npm run build:pkg` (`--pkg`) builds the package only, `--wasm-only` the demo's pkg/ only,
// `--replay-only` the replay page's bundle only (examples/replay/replay.js, which needs no wasm).
//
// Installs what it needs when it is missing: the wasm32-unknown-unknown target (rustup) and
// wasm-bindgen-cli at the exact version the crate pins (cargo install, into target/tools of the
// workspace, or the binary named by $WASM_BINDGEN).

import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import * as esbuild from 'esbuild';

const web = path.dirname(fileURLToPath(import.meta.url));
const workspace = path.resolve(web, '../..');
const targetDir = process.env.CARGO_TARGET_DIR ? path.resolve(process.env.CARGO_TARGET_DIR) : path.join(workspace, 'target');
const pkg = path.join(web, 'pkg');
const dist = path.join(web, 'dist');
/** The npm package `spatial-wasm`: its package.json, README and example are committed; the
 * files wasm-bindgen writes (git-ignored there) are these. */
export const libraryPkg = path.join(workspace, 'wasm/pkg');
export const LIBRARY_FILES = ['spatial_wasm.js', 'spatial_wasm.d.ts', 'spatial_wasm_bg.wasm', 'spatial_wasm_bg.wasm.d.ts'];

function run(cmd, args, options = {}) {
  console.log(`$ ${cmd} ${args.join(' ')}`);
  const r = spawnSync(cmd, args, { stdio: 'inherit', cwd: workspace, ...options });
  if (r.error) throw new Error(`${cmd}: ${r.error.message}`);
  if (r.status !== 0) throw new Error(`${cmd} ${args.join(' ')} exited with ${r.status}`);
}

/** The wasm-bindgen version the crates pin (`wasm-bindgen = "=X"` in the workspace's Cargo.toml). */
export function pinnedWasmBindgen() {
  const manifest = fs.readFileSync(path.join(workspace, 'Cargo.toml'), 'utf8');
  const m = manifest.match(/^wasm-bindgen\s*=\s*"=([0-9.]+)"/m);
  if (!m) throw new Error('Cargo.toml does not pin wasm-bindgen with "=X.Y.Z" in [workspace.dependencies]');
  return m[1];
}

function versionOf(binary) {
  try {
    return execFileSync(binary, ['--version'], { encoding: 'utf8' }).trim().split(/\s+/)[1];
  } catch {
    return null;
  }
}

/** The path of a wasm-bindgen CLI of the pinned version, installed if need be. */
export function wasmBindgen() {
  const version = pinnedWasmBindgen();
  if (process.env.WASM_BINDGEN) {
    const found = versionOf(process.env.WASM_BINDGEN);
    if (found !== version) throw new Error(`$WASM_BINDGEN (${process.env.WASM_BINDGEN}) is version ${found}, the crate pins ${version}`);
    return process.env.WASM_BINDGEN;
  }
  const root = path.join(targetDir, 'tools');
  const binary = path.join(root, 'bin', 'wasm-bindgen');
  if (versionOf(binary) !== version) {
    console.log(`wasm-bindgen-cli ${version} is not in ${root}: installing it (about 3 minutes)`);
    run('cargo', ['install', 'wasm-bindgen-cli', '--version', version, '--root', root, '--force']);
  }
  return binary;
}

function ensureWasmTarget() {
  const installed = spawnSync('rustup', ['target', 'list', '--installed'], { encoding: 'utf8', cwd: workspace });
  if (installed.status === 0 && installed.stdout.split('\n').includes('wasm32-unknown-unknown')) return;
  run('rustup', ['target', 'add', 'wasm32-unknown-unknown']);
}

/** The release wasm of the crate `crate` (library `lib`), built with fat LTO: its path. */
function cargoWasm(crate, lib) {
  ensureWasmTarget();
  // Fat LTO and one codegen unit for this build only (the workspace's release profile is
  // thin LTO, which the native builds keep).
  run('cargo', ['build', '--release', '--target', 'wasm32-unknown-unknown', '-p', crate, '--config', 'profile.release.lto="fat"']);
  return path.join(targetDir, 'wasm32-unknown-unknown', 'release', `${lib}.wasm`);
}

/** Builds trot_wasm_bg.wasm and its glue into pkg/. */
export function buildWasm() {
  const bindgen = wasmBindgen();
  const wasm = cargoWasm('wasm', 'trot_wasm');
  fs.rmSync(pkg, { recursive: true, force: true });
  run(bindgen, ['--target', 'web', '--no-typescript', '--out-dir', pkg, wasm]);
}

/** Builds the library alone (spatial_wasm_bg.wasm, its glue and its TypeScript declarations)
 * into wasm/pkg, beside the package's committed files. */
export function buildLibraryPkg() {
  const bindgen = wasmBindgen();
  const wasm = cargoWasm('spatial-wasm', 'spatial_wasm');
  for (const f of LIBRARY_FILES) fs.rmSync(path.join(libraryPkg, f), { force: true });
  run(bindgen, ['--target', 'web', '--out-name', 'spatial_wasm', '--out-dir', libraryPkg, wasm]);
}

/** How both pages are bundled: one minified file with everything it imports. */
const BUNDLING = { bundle: true, target: 'es2022', minify: true, logLevel: 'warning', legalComments: 'eof' };

async function bundle() {
  fs.rmSync(dist, { recursive: true, force: true });
  fs.mkdirSync(dist, { recursive: true });
  await esbuild.build({
    ...BUNDLING,
    entryPoints: [path.join(web, 'src/main.js')],
    format: 'esm',
    outfile: path.join(dist, 'main.js'),
    loader: { '.css': 'css' },
  });
  fs.copyFileSync(path.join(web, 'src/index.html'), path.join(dist, 'index.html'));
  fs.copyFileSync(path.join(pkg, 'trot_wasm_bg.wasm'), path.join(dist, 'trot_wasm_bg.wasm'));
}

/** The replay page's committed bundle, which `trot` inlines in every replay.html. */
export const replayBundleFile = path.join(workspace, 'examples/replay/replay.js');

/** The replay page's script (src/replay.js with three.js, scene.js, uPlot and the css), one
 * minified IIFE, safe to inline in a <script> element. */
export async function replayBundle() {
  const result = await esbuild.build({
    ...BUNDLING,
    entryPoints: [path.join(web, 'src/replay.js')],
    format: 'iife',
    write: false,
    loader: { '.css': 'text' },
  });
  // Inlined in replay.html: no "</script" may end the element early.
  return result.outputFiles[0].text.replaceAll('</script', '<\\/script');
}

function kib(file) {
  return `${(fs.statSync(file).size / 1024).toFixed(0)} KiB`;
}

function megabytes(file) {
  const bytes = fs.statSync(file).size;
  return `${(bytes / 1e6).toFixed(3)} MB (${bytes} bytes)`;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const wasmOnly = process.argv.includes('--wasm-only');
  const pkgOnly = process.argv.includes('--pkg');
  // --replay-only: the replay page's bundle alone (no wasm is needed for it).
  if (!wasmOnly && !pkgOnly) {
    fs.writeFileSync(replayBundleFile, await replayBundle());
    console.log(`${path.relative(workspace, replayBundleFile)}: ${kib(replayBundleFile)}`);
    if (process.argv.includes('--replay-only')) process.exit(0);
  }
  if (!pkgOnly) {
    buildWasm();
    if (!wasmOnly) await bundle();
    console.log(`wasm: ${megabytes(path.join(pkg, 'trot_wasm_bg.wasm'))}; goal under 1.5 MB`);
    if (!wasmOnly) {
      for (const f of fs.readdirSync(dist)) console.log(`dist/${f}: ${kib(path.join(dist, f))}`);
    }
  }
  if (!wasmOnly) {
    buildLibraryPkg();
    console.log(`wasm/pkg (spatial-wasm, the library alone): ${megabytes(path.join(libraryPkg, 'spatial_wasm_bg.wasm'))}`);
  }
}
