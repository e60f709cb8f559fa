// The replay page of a `trot run`: the run's recording (replay-data.js, `window.TROT_REPLAY`)
// played in the demo's scene (scene.js) at real time, with pause, scrub and speed (Space plays
// and pauses, the arrows step a frame, with Shift a second), the height,
// mass and speed traces with a cursor at the current time, the events on the timeline, the
// footholds, and the test hook window.trotReplay. Bundled into one script that `trot` inlines
// in replay.html (examples/replay/).

import * as THREE from 'three';
import uPlot from 'uplot';
import uPlotCss from 'uplot/dist/uPlot.min.css';
import pageCss from './replay.css';
import { SceneView } from './scene.js';

const DATA_FILE = 'replay-data.js';
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
const EVENT_COLORS = { 'load-landing': '#c98a43', 'load-lift-off': '#8a5a00', push: '#d0342c', gait: '#2f67b1', fall: '#000', diverged: '#000' };

const style = document.createElement('style');
style.textContent = `${uPlotCss}\n${pageCss}`;
document.head.append(style);

/** Says what is wrong with the data on the page, in place of the replay. */
function fail(message) {
  document.body.innerHTML = '';
  const box = document.createElement('div');
  box.id = 'error';
  box.setAttribute('role', 'alert');
  box.textContent = `This replay cannot be shown: ${message}.`;
  document.body.append(box);
  window.trotReplay = { ready: false, error: message };
}

/** The reason the recording cannot be played, or null. */
function problem() {
  if (window.TROT_REPLAY_ERROR) return window.TROT_REPLAY_ERROR;
  const data = window.TROT_REPLAY;
  if (data === undefined) return `${DATA_FILE} did not define the recording (is it a replay's data file?)`;
  if (window.TROT_REPLAY_END !== true) return `${DATA_FILE} is truncated: its end marker is missing`;
  const n = data.frames;
  const width = 7 * (data.scene?.links?.length + 1);
  if (!(n > 0) || data.poses?.length !== n * width) {
    return `${DATA_FILE} is inconsistent: ${n} frames, but ${data.poses?.length} pose values`;
  }
  // Every series, the times among them, one value a frame.
  const series = Object.entries(data.series ?? {});
  if (!data.series?.t) series.push(['t', null]);
  for (const [name, values] of series) {
    if (values?.length !== n) return `${DATA_FILE} is inconsistent: ${n} frames, but ${values?.length ?? 'no'} values of the series '${name}'`;
  }
  return null;
}

const reason = problem();
if (reason) fail(reason);
else start(window.TROT_REPLAY);

function start(data) {
  document.body.innerHTML = `
  <main id="app">
    <section id="view"><canvas id="scene" aria-label="The robot, its load, the ground and the footholds"></canvas>
      <div id="overlay"><div id="status" class="line"></div></div></section>
    <aside id="panel">
      <h1>Replay</h1><p id="title" class="lead"></p>
      <figure><figcaption>Height (m)</figcaption><div id="plot-z"></div></figure>
      <figure><figcaption>Mass (kg)</figcaption><div id="plot-mass"></div></figure>
      <figure><figcaption>Forward speed (m/s)</figcaption><div id="plot-vx"></div></figure>
      <h2>Events</h2><ol id="events"></ol>
    </aside>
    <footer id="controls">
      <button id="play" type="button">Play</button>
      <div id="timeline"><input id="time" type="range" min="0" step="0.001" aria-label="Time"><div id="marks"></div></div>
      <output id="clock"></output>
      <label>Speed <select id="speed"></select></label>
    </footer>
  </main>`;
  const $ = (id) => document.getElementById(id);
  const { scene: description, series, rate, duration } = data;
  const n = data.frames;
  const linkCount = description.links.length;
  const width = 7 * (linkCount + 1);
  $('title').textContent = data.title;

  // ------------------------------------------------------------ the scene

  const view3d = new SceneView($('scene'));
  view3d.buildBodies(description);
  view3d.scaleView(description.standingHeight);
  view3d.buildGround(description.terrain);

  /** The transforms of the time `t`: each link's and the load's pose, between the two frames
   * around it, as column-major 4 x 4 matrices (the demo's `transforms()`). */
  const transforms = new Float32Array(16 * (linkCount + 1));
  const [p, pa, pb, q, qb, one, m] = [new THREE.Vector3(), new THREE.Vector3(), new THREE.Vector3(), new THREE.Quaternion(), new THREE.Quaternion(), new THREE.Vector3(1, 1, 1), new THREE.Matrix4()];
  const unit = data.poseUnit;
  const P = data.poses;
  /** Whether the pose at `i` is the load's while there is none (all zeros). */
  const absent = (i) => P[i + 3] === 0 && P[i + 4] === 0 && P[i + 5] === 0 && P[i + 6] === 0;
  function posesAt(t) {
    const k = Math.max(0, Math.min(n - 1, upperBound(series.t, t) - 1));
    const k1 = Math.min(n - 1, k + 1);
    const span = series.t[k1] - series.t[k];
    const f = span > 0 ? Math.min(1, Math.max(0, (t - series.t[k]) / span)) : 0;
    for (let b = 0; b <= linkCount; b++) {
      const [i, j] = [k * width + 7 * b, k1 * width + 7 * b];
      if (absent(i)) {
        transforms.fill(0, 16 * b, 16 * b + 16); // no load
        continue;
      }
      pa.set(P[i], P[i + 1], P[i + 2]).multiplyScalar(unit);
      q.set(P[i + 3], P[i + 4], P[i + 5], P[i + 6]).normalize();
      if (f > 0 && !absent(j)) {
        pb.set(P[j], P[j + 1], P[j + 2]).multiplyScalar(unit);
        qb.set(P[j + 3], P[j + 4], P[j + 5], P[j + 6]).normalize();
        p.lerpVectors(pa, pb, f);
        q.slerp(qb, f);
      } else {
        p.copy(pa);
      }
      m.compose(p, q, one).toArray(transforms, 16 * b);
    }
    return transforms;
  }

  // The footholds: a small disc at each touchdown, shown from its time on.
  const footholds = data.footholds;
  const disc = new THREE.CylinderGeometry(0.045 * view3d.view.scale, 0.045 * view3d.view.scale, 0.004 * view3d.view.scale, 16).rotateX(Math.PI / 2);
  const marks = new THREE.InstancedMesh(disc, new THREE.MeshBasicMaterial({ color: 0xd35400 }), Math.max(1, footholds.length));
  footholds.forEach(([, , x, y, z], i) => marks.setMatrixAt(i, m.makeTranslation(x, y, z + 0.002 * view3d.view.scale)));
  marks.count = 0;
  // Its bounding sphere would be computed over the footholds shown at the first frame: none.
  marks.frustumCulled = false;
  view3d.scene.add(marks);
  const footholdTimes = footholds.map((f) => f[0]);

  // ------------------------------------------------------------ the traces

  const events = data.events;
  let now = 0;
  /** uPlot's hook drawing the events as vertical lines and the cursor at the current time. */
  const marksPlugin = {
    hooks: {
      draw: (u) => {
        const ctx = u.ctx;
        const { top, height } = u.bbox;
        ctx.save();
        for (const e of events) {
          const x = u.valToPos(e.t, 'x', true);
          ctx.strokeStyle = EVENT_COLORS[e.kind] ?? '#555';
          ctx.setLineDash([4, 3]);
          ctx.lineWidth = 1;
          ctx.beginPath();
          ctx.moveTo(x, top);
          ctx.lineTo(x, top + height);
          ctx.stroke();
        }
        ctx.restore();
      },
    },
  };
  function plot(el, keys, specs) {
    const chart = new uPlot({
      width: 300,
      height: 130,
      legend: { live: false },
      cursor: { show: false },
      scales: { x: { time: false, range: [0, duration] } },
      axes: [{ size: 24, font: '11px system-ui' }, { size: 48, font: '11px system-ui' }],
      series: [{ label: 't (s)' }, ...specs],
      plugins: [marksPlugin],
    }, [series.t, ...keys.map((k) => series[k])], el);
    const cursor = document.createElement('div');
    cursor.className = 'cursor';
    chart.over.append(cursor);
    chart.over.addEventListener('click', (e) => seek(chart.posToVal(e.offsetX, 'x')));
    return { el, chart, cursor };
  }
  const plots = [
    plot($('plot-z'), ['z', 'z_des'], [{ label: 'z', stroke: '#2f67b1', width: 1.5 }, { label: 'desired', stroke: '#888', dash: [6, 4] }]),
    plot($('plot-mass'), ['mass_est', 'mass_true'], [{ label: 'estimate', stroke: '#c0392b', width: 1.5 }, { label: 'true', stroke: '#555', dash: [6, 4] }]),
    plot($('plot-vx'), ['vx', 'vx_des'], [{ label: 'vx', stroke: '#16a085', width: 1.2 }, { label: 'commanded', stroke: '#888', dash: [6, 4] }]),
  ];
  function resizePlots() {
    for (const pl of plots) {
      const w = pl.el.parentElement.clientWidth;
      if (w > 0) pl.chart.setSize({ width: w, height: 130 });
    }
  }

  // ------------------------------------------------------------ the events and the timeline

  for (const e of events) {
    const item = document.createElement('li');
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = `${e.t.toFixed(2)} s: ${e.label}`;
    button.style.borderLeftColor = EVENT_COLORS[e.kind] ?? '#555';
    button.addEventListener('click', () => seek(e.t));
    item.append(button);
    $('events').append(item);
    const mark = document.createElement('div');
    mark.className = `mark ${e.kind}`;
    mark.title = `${e.t.toFixed(2)} s: ${e.label}`;
    mark.style.left = `${(100 * e.t) / duration}%`;
    mark.style.background = EVENT_COLORS[e.kind] ?? '#555';
    if (e.t1 !== undefined) mark.style.width = `${(100 * (Math.min(e.t1, duration) - e.t)) / duration}%`;
    $('marks').append(mark);
  }
  if (events.length === 0) $('events').textContent = 'none';

  const time = $('time');
  time.max = duration;
  for (const s of SPEEDS) $('speed').add(new Option(`${s}×`, String(s)));
  $('speed').value = '1';

  let playing = !new URLSearchParams(location.search).has('paused');
  let dirty = true;
  $('play').addEventListener('click', () => {
    if (!playing && now >= duration) now = 0;
    playing = !playing;
    dirty = true;
  });
  time.addEventListener('input', () => seek(Number(time.value)));
  // Space plays and pauses; the arrows step a frame back and forth (with Shift, a second).
  document.addEventListener('keydown', (e) => {
    // The controls' own keys stay theirs (the time slider's arrows step it already).
    if (e.target instanceof HTMLSelectElement || e.target instanceof HTMLButtonElement || (e.target === time && e.key !== ' ')) return;
    if (e.key === ' ') $('play').click();
    else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      playing = false;
      seek(now + (e.key === 'ArrowLeft' ? -1 : 1) * (e.shiftKey ? 1 : 1 / rate));
    } else return;
    e.preventDefault();
  });
  view3d.controls.addEventListener('change', () => { dirty = true; });

  /** The index of the first element of sorted `a` above `x`. */
  function upperBound(a, x) {
    let [lo, hi] = [0, a.length];
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= x) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** The frame nearest to time `t`. */
  function nearest(t) {
    const k = upperBound(series.t, t);
    if (k === 0) return 0;
    if (k >= n) return n - 1;
    return t - series.t[k - 1] <= series.t[k] - t ? k - 1 : k;
  }

  function seek(t) {
    now = Math.min(duration, Math.max(0, Number(t) || 0));
    dirty = true;
  }

  function state() {
    const k = nearest(now);
    return {
      t: series.t[k],
      x: series.x[k],
      y: series.y[k],
      z: series.z[k],
      zDes: series.z_des[k],
      vx: series.vx[k],
      vxDes: series.vx_des[k],
      massEstimate: series.mass_est[k],
      massTrue: series.mass_true[k],
      fallen: series.fallen[k] === 1,
    };
  }

  function draw() {
    marks.count = upperBound(footholdTimes, now);
    view3d.render(posesAt(now));
    for (const pl of plots) {
      pl.cursor.style.left = `${pl.chart.valToPos(now, 'x')}px`;
    }
    time.value = now;
    const s = state();
    $('clock').textContent = `${now.toFixed(2)} / ${duration.toFixed(2)} s`;
    $('play').textContent = playing ? 'Pause' : 'Play';
    const fallen = events.find((e) => e.kind === 'fall' || e.kind === 'diverged');
    const parts = [`t = ${now.toFixed(2)} s`, `height ${s.z.toFixed(3)} m`, `mass estimate ${s.massEstimate.toFixed(1)} kg (true ${s.massTrue.toFixed(1)})`, `vx ${s.vx.toFixed(2)} m/s`];
    if (fallen && now >= fallen.t) parts.push(fallen.label);
    $('status').textContent = parts.join(' · ');
  }

  let last = performance.now();
  function frame(stamp) {
    const wall = Math.min(Math.max((stamp - last) / 1000, 0), 0.25);
    last = stamp;
    if (playing) {
      now += wall * Number($('speed').value);
      if (now >= duration) {
        now = duration;
        playing = false;
      }
      dirty = true;
    }
    if (dirty) {
      dirty = false;
      draw();
    }
    requestAnimationFrame(frame);
  }

  new ResizeObserver(() => { view3d.resize(); resizePlots(); dirty = true; }).observe(document.body);
  view3d.resize();
  resizePlots();
  view3d.resetCamera(posesAt(0));
  draw();
  requestAnimationFrame(frame);

  window.trotReplay = {
    ready: true,
    error: null,
    /** The run's simulated time (s). */
    duration,
    /** Frames per simulated second. */
    rate,
    /** The events on the timeline: {t, kind, label} (and t1 for a push). */
    events,
    /** Goes to time `t` (s), clamped to the run, and draws it. */
    seek: (t) => {
      seek(t);
      dirty = false;
      draw();
      return now;
    },
    /** The recorded state of the frame nearest to the current time: {t, x, y, z, zDes, vx,
     * vxDes, massEstimate, massTrue, fallen}, as trace.csv rounds them. */
    state,
    play: () => { playing = true; },
    pause: () => { playing = false; },
    /** Whether it plays, and the current time and speed. */
    playback: () => ({ playing, t: now, speed: Number($('speed').value) }),
    /** The footholds drawn now. */
    footholdsShown: () => marks.count,
  };
}
