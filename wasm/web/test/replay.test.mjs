// The replay page `trot run` writes, in headless Chromium through Playwright: the release trot
// binary runs 3 s into target/web/replay-run/, the folder is served statically (and opened from
// the file system), the page plays without console errors, and `trotReplay.seek(t)` then
// `state()` gives back trace.csv's values at those times. Copies of the folder with
// replay-data.js missing, cut in the middle, cut before its end marker and with a series short
// of the frames each show a message naming the file, served and from the file system, without a
// console error. A run pushed over (target/web/replay-fall/) ends fallen, its fall on the
// timeline. Writes target/web/replay.png. Also checks that the committed bundle
// (examples/replay/replay.js) is what `npm run build` makes of src/replay.js now.
//
// Needs cargo (it builds trot in release) and Chromium at /usr/bin/chromium (or $CHROMIUM).

import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { replayBundle, replayBundleFile } from '../build.mjs';
import { serve } from '../serve.mjs';

const web = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const workspace = path.resolve(web, '../..');
const artifacts = path.join(workspace, 'target/web');
const run = path.join(artifacts, 'replay-run');
const fall = path.join(artifacts, 'replay-fall');
const FLAGS = ['--no-sandbox', '--disable-gpu', '--use-gl=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic', '--no-first-run'];

let server;
let browser;
let base;

/** trace.csv as rows of numbers by column name. */
function readTrace(file) {
  const [header, ...lines] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = header.split(',');
  return lines.map((line) => Object.fromEntries(line.split(',').map((v, k) => [names[k], Number(v)])));
}

/** A page on `url`, collecting its console errors and uncaught exceptions into `errors`. */
async function open(url, errors) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`${m.text()} (${m.location().url})`); });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.trotReplay !== undefined, null, { timeout: 60_000 });
  return page;
}

before(async () => {
  // A 3 s trot, and a run pushed over (3000 N for 0.2 s: it tips over at about 1.5 s).
  for (const [out, args] of [[run, []], [fall, ['--no-load', '--push', '3000@0.5-0.7']]]) {
    fs.rmSync(out, { recursive: true, force: true });
    const cargo = spawnSync('cargo', ['run', '--release', '-q', '-p', 'trot', '--', 'run', '--duration', '3', '--no-plots', '--out', out, ...args], { cwd: workspace, stdio: ['ignore', 'inherit', 'inherit'] });
    assert.equal(cargo.status, 0, `trot run ${args.join(' ')} failed`);
  }
  for (const [name, edit] of [
    ['replay-missing', (d) => fs.rmSync(path.join(d, 'replay-data.js'))],
    ['replay-cut', (d) => { const f = path.join(d, 'replay-data.js'); const t = fs.readFileSync(f, 'utf8'); fs.writeFileSync(f, t.slice(0, Math.floor(t.length / 2))); }],
    ['replay-no-end', (d) => { const f = path.join(d, 'replay-data.js'); const t = fs.readFileSync(f, 'utf8'); fs.writeFileSync(f, t.slice(0, t.indexOf('window.TROT_REPLAY_END'))); }],
    // A series one value short of the frames.
    ['replay-short-series', (d) => {
      const f = path.join(d, 'replay-data.js');
      const t = fs.readFileSync(f, 'utf8');
      const [start, end] = [t.indexOf('{'), t.lastIndexOf('};') + 1];
      const data = JSON.parse(t.slice(start, end));
      data.series.vx.pop();
      fs.writeFileSync(f, `${t.slice(0, start)}${JSON.stringify(data)}${t.slice(end)}`);
    }],
  ]) {
    const dir = path.join(artifacts, name);
    fs.rmSync(dir, { recursive: true, force: true });
    fs.cpSync(run, dir, { recursive: true });
    edit(dir);
  }
  server = await serve(artifacts, { port: 0 });
  base = `http://127.0.0.1:${server.address().port}`;
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium', headless: true, args: FLAGS });
});

after(async () => {
  await browser?.close();
  server?.close();
});

test('the committed replay bundle is a fresh build of src/replay.js', async () => {
  const fresh = await replayBundle();
  const committed = fs.readFileSync(replayBundleFile, 'utf8');
  assert.ok(committed === fresh, `${path.relative(workspace, replayBundleFile)} is stale: run \`node build.mjs --replay-only\` (or \`npm run build\`) in wasm/web (${committed.length} bytes committed, ${fresh.length} fresh)`);
});

test('trot run writes a replay that plays and gives back the trace at the times sought', async () => {
  for (const f of ['replay.html', 'replay-data.js', 'trace.csv']) assert.ok(fs.existsSync(path.join(run, f)), `${f} written`);
  const sizes = Object.fromEntries(['replay.html', 'replay-data.js'].map((f) => [f, fs.statSync(path.join(run, f)).size]));
  console.log('replay of 3 s:', JSON.stringify(sizes));
  const trace = readTrace(path.join(run, 'trace.csv'));
  const errors = [];
  const page = await open(`${base}/replay-run/replay.html`, errors);
  const info = await page.evaluate(() => ({ ready: window.trotReplay.ready, error: window.trotReplay.error, duration: window.trotReplay.duration, rate: window.trotReplay.rate, webgl2: !!document.getElementById('scene').getContext('webgl2') }));
  assert.deepEqual([info.ready, info.error, info.webgl2], [true, null, true], JSON.stringify(info));
  assert.equal(info.rate, 100);
  assert.ok(Math.abs(info.duration - trace.at(-1).t) < 1e-9, `duration ${info.duration}, trace to ${trace.at(-1).t}`);
  // It plays by itself at real time.
  const t0 = await page.evaluate(() => window.trotReplay.playback().t);
  await page.waitForTimeout(1000);
  const played = await page.evaluate(() => window.trotReplay.playback());
  assert.ok(played.playing && played.t - t0 > 0.3 && played.t - t0 < 1.5, `played ${JSON.stringify(played)} from ${t0}`);
  await page.evaluate(() => window.trotReplay.pause());
  const byTime = new Map(trace.map((row) => [row.t.toFixed(4), row]));
  for (const t of [0, 0.5, 1.234, 2.0, 2.71, 3.0]) {
    const s = await page.evaluate((t) => { window.trotReplay.seek(t); return window.trotReplay.state(); }, t);
    assert.ok(Math.abs(s.t - t) <= 0.005 + 1e-9, `the frame nearest ${t} s: ${s.t}`);
    const row = byTime.get(s.t.toFixed(4));
    assert.ok(row, `trace.csv has a row at ${s.t}`);
    // The same samples, rounded by trace.csv's rule: its very numbers.
    for (const [key, column] of [['x', 'x'], ['y', 'y'], ['z', 'z'], ['zDes', 'z_des'], ['vx', 'vx'], ['vxDes', 'vx_des'], ['massEstimate', 'mass_est'], ['massTrue', 'mass_true']]) {
      assert.equal(s[key], row[column], `${key} at ${s.t}: replay ${s[key]}, trace.csv ${row[column]}`);
    }
    assert.equal(s.fallen, false);
  }
  const moved = await page.evaluate(() => { window.trotReplay.seek(2.5); return [window.trotReplay.state().x, window.trotReplay.footholdsShown()]; });
  assert.ok(moved[0] > 1.0 && moved[1] > 8, `2.5 s in: x ${moved[0]} m, ${moved[1]} footholds drawn`);
  fs.mkdirSync(artifacts, { recursive: true });
  await page.screenshot({ path: path.join(artifacts, 'replay.png') });
  assert.deepEqual(errors, []);
  await page.close();
});

test('the replay opens from the file system too', async () => {
  const errors = [];
  const page = await open(pathToFileURL(path.join(run, 'replay.html')).href, errors);
  const s = await page.evaluate(() => { window.trotReplay.seek(1); return [window.trotReplay.ready, window.trotReplay.state().t]; });
  assert.deepEqual(s, [true, 1]);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a replay whose data file is missing, cut short or inconsistent says so, naming the file, served or from the file system', async () => {
  const cases = [
    ['replay-missing', /replay-data\.js is missing/],
    ['replay-cut', /replay-data\.js is truncated or damaged/],
    ['replay-no-end', /replay-data\.js is truncated: its end marker is missing/],
    ['replay-short-series', /replay-data\.js is inconsistent: \d+ frames, but \d+ values of the series 'vx'/],
  ];
  for (const [dir, expected] of cases) {
    for (const url of [`${base}/${dir}/replay.html`, pathToFileURL(path.join(artifacts, dir, 'replay.html')).href]) {
      const errors = [];
      const page = await open(url, errors);
      const shown = await page.evaluate(() => [window.trotReplay.ready, document.getElementById('error')?.textContent ?? '']);
      assert.equal(shown[0], false, url);
      assert.match(shown[1], expected, `${url}: ${shown[1]}`);
      // No exception: only the browser's own line for the missing file (a 404 when served).
      const others = errors.filter((e) => !(dir === 'replay-missing' && /404|ERR_FILE_NOT_FOUND/.test(e)));
      assert.deepEqual(others, [], url);
      await page.close();
    }
  }
});

test('the replay of a run that falls ends fallen, the fall on its timeline', async () => {
  const errors = [];
  const page = await open(`${base}/replay-fall/replay.html?paused`, errors);
  const end = await page.evaluate(() => {
    const r = window.trotReplay;
    r.seek(r.duration);
    return { duration: r.duration, state: r.state(), fall: r.events.find((e) => e.kind === 'fall') };
  });
  const trace = readTrace(path.join(fall, 'trace.csv'));
  assert.ok(end.duration < 2.9 && Math.abs(end.duration - trace.at(-1).t) < 1e-9, `the run stopped at its fall: ${end.duration} s, trace to ${trace.at(-1).t}`);
  assert.equal(end.state.fallen, true, JSON.stringify(end.state));
  assert.ok(end.fall && /^fell: ./.test(end.fall.label), JSON.stringify(end.fall));
  const start = await page.evaluate(() => { window.trotReplay.seek(0); return window.trotReplay.state().fallen; });
  assert.equal(start, false);
  assert.deepEqual(errors, []);
  await page.close();
});
