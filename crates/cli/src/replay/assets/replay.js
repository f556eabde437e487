// standoff replay player: reads the scene, summary and trajectory embedded in this page and
// draws them on a canvas. No network, no libraries. See docs/replay.md.
(function () {
  'use strict';
  const errors = [];
  window.addEventListener('error', (e) => errors.push('error: ' + (e.message || String(e))));
  window.addEventListener('unhandledrejection', (e) => errors.push('unhandled rejection: ' + String(e.reason)));
  const consoleError = console.error.bind(console);
  console.error = (...args) => { errors.push(args.map(String).join(' ')); consoleError(...args); };

  const $ = (id) => document.getElementById(id);
  const hash = new URLSearchParams(location.hash.replace(/^#/, ''));
  const autotest = hash.get('autotest');

  // ---- data --------------------------------------------------------------------------
  const scene = JSON.parse($('standoff-scene').textContent);
  const summary = JSON.parse($('standoff-summary').textContent);
  const csvLines = $('standoff-trajectory').textContent.split('\n').filter((l) => l.length > 0);
  const header = csvLines[0].split(',');
  const col = {};
  header.forEach((h, j) => { col[h] = j; });
  const N = csvLines.length - 1;
  const numeric = {};
  const text = {};
  header.forEach((h) => { if (h.endsWith('_mode')) text[h] = new Array(N); else numeric[h] = new Float64Array(N); });
  for (let k = 0; k < N; k++) {
    const f = csvLines[k + 1].split(',');
    for (let j = 0; j < header.length; j++) {
      const h = header[j];
      if (text[h]) text[h][k] = f[j];
      else numeric[h][k] = f[j] === '' || f[j] === undefined ? NaN : Number(f[j]);
    }
  }
  const T = numeric.t_s;
  const uavs = scene.uavs.map((u, i) => {
    const c = (name) => numeric['uav' + i + '_' + name];
    return {
      cfg: u, i,
      x: c('x_m'), y: c('y_m'), heading: c('heading_deg'), speed: c('speed_m_s'), range: c('range_m'),
      inFov: c('in_fov'), detected: c('detected'), refX: c('ref_x_m'), refY: c('ref_y_m'),
      estX: c('est_x_m'), estY: c('est_y_m'), spread: c('est_spread_m'), destX: c('dest_x_m'), destY: c('dest_y_m'),
      searching: c('searching'), avoiding: c('avoiding'), mode: text['uav' + i + '_mode'],
      color: ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf'][i % 8],
    };
  });
  const tx = numeric.target_x_m, ty = numeric.target_y_m;
  const dtRec = N > 1 ? (T[N - 1] - T[0]) / (N - 1) : 1;
  const TRAIL_S = 120;

  // Per-sample lookups of the recorded layers: the cloud of sample k is the last recorded at
  // or before k; candidates and detours hold from their `from` sample to the next change.
  function lastAtOrBefore(list, k, key) {
    let lo = 0, hi = list.length - 1, best = -1;
    while (lo <= hi) { const m = (lo + hi) >> 1; if (list[m][key] <= k) { best = m; lo = m + 1; } else hi = m - 1; }
    return best < 0 ? null : list[best];
  }

  // ---- events ------------------------------------------------------------------------
  const events = [];
  uavs.forEach((u) => {
    const name = u.cfg.name;
    const s = summary.uavs && summary.uavs[u.i];
    const tOrbit = s && s.metrics ? s.metrics.time_to_orbit_s : null;
    if (typeof tOrbit === 'number') events.push({ k: sampleAt(tOrbit), label: name + ': orbit reached' });
    for (let k = 1; k < N; k++) {
      if (u.inFov[k] !== u.inFov[k - 1]) events.push({ k, label: name + (u.inFov[k] ? ': target found' : ': target lost') });
      if (u.searching && u.searching[k] !== u.searching[k - 1]) events.push({ k, label: name + (u.searching[k] ? ': searching' : ': tracking') });
      if (u.avoiding && u.avoiding[k] !== u.avoiding[k - 1]) events.push({ k, label: name + (u.avoiding[k] ? ': detour starts' : ': detour ends') });
    }
  });
  scene.obstacles.forEach((o, j) => {
    if (o.appears_at_s > 0) events.push({ k: sampleAt(o.appears_at_s), label: 'no-fly zone ' + j + ' appears' });
  });
  events.sort((a, b) => a.k - b.k);

  function sampleAt(t) {
    let lo = 0, hi = N - 1;
    if (!(t > T[0])) return 0;
    while (lo < hi) { const m = (lo + hi + 1) >> 1; if (T[m] <= t + 1e-9) lo = m; else hi = m - 1; }
    return lo;
  }

  // ---- state -------------------------------------------------------------------------
  let current = 0, playing = false, speed = 1, simTime = T[0] || 0, lastFrame = null;
  const drawn = new Uint8Array(N);
  let drawnCount = 0, framesDrawn = 0;
  const frameMs = [];
  const view = { cx: 0, cy: 0, scale: 1 };
  let follow = 'none';

  // ---- controls ----------------------------------------------------------------------
  const canvas = $('view');
  const ctx = canvas.getContext('2d');
  const scrub = $('scrub');
  scrub.max = String(Math.max(0, N - 1));
  $('title').textContent = summary.name || scene.name || 'run';
  $('subtitle').textContent = (scene.description ? scene.description + ' · ' : '') +
    N + ' samples, ' + fmt(T[N - 1] - T[0], 1) + ' s, seed ' + summary.seed;
  const followSel = $('follow');
  addOption(followSel, 'none', 'nothing (pan freely)');
  addOption(followSel, 'target', 'the target');
  uavs.forEach((u) => addOption(followSel, 'uav' + u.i, 'UAV ' + u.cfg.name));
  const eventSel = $('events');
  addOption(eventSel, '', events.length ? 'jump to an event (' + events.length + ')' : 'no events');
  events.slice(0, 2000).forEach((e, j) => addOption(eventSel, String(j), 't = ' + fmt(T[e.k], 1) + ' s  ' + e.label));

  const layerNames = [
    ['grid', 'axes and grid (m)'], ['roads', 'roads'], ['nofly', 'no-fly zones'], ['margins', 'safety margins'],
    ['truth', 'target true track'], ['estimate', 'target estimate'], ['particles', 'particle cloud'],
    ['uav', 'UAVs and heading'], ['trail', 'trails (' + TRAIL_S + ' s)'], ['fov', 'field of view'],
    ['standoff', 'standoff circle'], ['detour', 'detour path'], ['destination', 'destination'], ['candidates', 'candidates'],
  ];
  const layers = {};
  const layerBox = $('layers');
  layerNames.forEach(([key, label]) => {
    layers[key] = true;
    const l = document.createElement('label');
    const cb = document.createElement('input');
    cb.type = 'checkbox'; cb.checked = true; cb.id = 'layer-' + key;
    cb.addEventListener('change', () => { layers[key] = cb.checked; draw(); });
    l.appendChild(cb); l.appendChild(document.createTextNode(' ' + label));
    layerBox.appendChild(l);
  });

  // The metrics table: one column per UAV.
  const metricRows = [['range error (m)', 'range_error'], ['in view', 'in_view'], ['airspeed (m/s)', 'airspeed'],
    ['guidance mode', 'mode'], ['detected', 'detected'], ['estimate error (m)', 'estimate_error']];
  const table = $('metrics');
  const headRow = table.insertRow();
  headRow.appendChild(document.createElement('th'));
  uavs.forEach((u) => { const th = document.createElement('th'); th.textContent = u.cfg.name; th.style.color = u.color; headRow.appendChild(th); });
  const cells = {};
  metricRows.forEach(([label, key]) => {
    const r = table.insertRow();
    const th = document.createElement('th'); th.textContent = label; r.appendChild(th);
    cells[key] = uavs.map((u) => { const td = r.insertCell(); td.id = 'metric-' + key + '-' + u.i; return td; });
  });

  function addOption(sel, value, label) { const o = document.createElement('option'); o.value = value; o.textContent = label; sel.appendChild(o); }
  function fmt(v, d) { return Number.isFinite(v) ? v.toFixed(d) : 'n/a'; }

  // What the metrics table shows for sample k (also the state object's `shown`).
  function metricsAt(k) {
    return uavs.map((u) => {
      const R = u.cfg.standoff_radius_m;
      let mode = u.mode ? u.mode[k] : 'nominal';
      if (u.searching && u.searching[k]) mode += ', searching';
      if (u.avoiding && u.avoiding[k]) mode += ', avoiding';
      const estErr = u.estX ? Math.hypot(u.estX[k] - tx[k], u.estY[k] - ty[k]) : NaN;
      return {
        range_error: fmt(u.range[k] - R, 2), in_view: u.inFov[k] ? 'yes' : 'no', airspeed: fmt(u.speed[k], 2),
        mode, detected: u.detected[k] ? 'yes' : 'no', estimate_error: u.estX ? fmt(estErr, 2) : 'n/a',
      };
    });
  }

  function setSample(k) {
    current = Math.max(0, Math.min(N - 1, k | 0));
    simTime = T[current];
    draw();
  }
  function setPlaying(p) {
    playing = p && N > 1;
    if (playing && current >= N - 1) { current = 0; simTime = T[0]; }
    $('play').textContent = playing ? 'pause' : 'play';
    lastFrame = null;
    if (playing) schedule(tick);
  }
  $('play').addEventListener('click', () => setPlaying(!playing));
  $('back').addEventListener('click', () => { setPlaying(false); setSample(current - 1); });
  $('forward').addEventListener('click', () => { setPlaying(false); setSample(current + 1); });
  $('speed').addEventListener('change', () => { speed = Number($('speed').value); });
  scrub.addEventListener('input', () => { setPlaying(false); setSample(Number(scrub.value)); });
  eventSel.addEventListener('change', () => {
    const e = events[Number(eventSel.value)];
    if (e) { setPlaying(false); setSample(e.k); }
  });
  function jumpEvent(dir) {
    const next = dir > 0 ? events.find((e) => e.k > current) : [...events].reverse().find((e) => e.k < current);
    if (next) { setPlaying(false); setSample(next.k); }
  }
  $('prev-event').addEventListener('click', () => jumpEvent(-1));
  $('next-event').addEventListener('click', () => jumpEvent(1));
  followSel.addEventListener('change', () => { follow = followSel.value; draw(); });
  $('zoom-in').addEventListener('click', () => { view.scale *= 1.5; draw(); });
  $('zoom-out').addEventListener('click', () => { view.scale /= 1.5; draw(); });
  $('fit').addEventListener('click', () => { fit(); draw(); });
  document.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); }
    if (e.key === 'ArrowRight') { setPlaying(false); setSample(current + 1); }
    if (e.key === 'ArrowLeft') { setPlaying(false); setSample(current - 1); }
  });
  let drag = null;
  canvas.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY, cx: view.cx, cy: view.cy }; });
  window.addEventListener('mouseup', () => { drag = null; });
  canvas.addEventListener('mousemove', (e) => {
    const r = canvas.getBoundingClientRect();
    const w = toWorld(e.clientX - r.left, e.clientY - r.top);
    $('cursor').textContent = 'x ' + fmt(w[0], 1) + ' m, y ' + fmt(w[1], 1) + ' m';
    if (drag) {
      if (follow !== 'none') { follow = 'none'; followSel.value = 'none'; }
      view.cx = drag.cx - (e.clientX - drag.x) / view.scale;
      view.cy = drag.cy + (e.clientY - drag.y) / view.scale;
      draw();
    }
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    const before = toWorld(e.clientX - r.left, e.clientY - r.top);
    view.scale *= Math.exp(-e.deltaY * 0.0015);
    const after = toWorld(e.clientX - r.left, e.clientY - r.top);
    if (follow === 'none') { view.cx += before[0] - after[0]; view.cy += before[1] - after[1]; }
    draw();
  }, { passive: false });
  window.addEventListener('resize', () => draw());

  // In the browser test (`#autotest=...`, headless with virtual time, where animation frames
  // do not fire) the player ticks on a 16 ms timer instead, and its clock advances exactly
  // 16 ms per tick (a loaded machine must not make it skip samples); everything else is the
  // same.
  let autoClock = 0;
  const schedule = autotest ? (f) => setTimeout(() => f((autoClock += 16)), 16) : (f) => requestAnimationFrame(f);
  function tick(now) {
    if (!playing) return;
    if (lastFrame !== null) simTime += ((now - lastFrame) / 1000) * speed;
    lastFrame = now;
    const k = sampleAt(simTime);
    current = k;
    if (k >= N - 1) { current = N - 1; draw(); setPlaying(false); return; }
    draw();
    schedule(tick);
  }

  // ---- geometry ----------------------------------------------------------------------
  function size() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return [r.width, r.height];
  }
  let W = 1, H = 1;
  function sx(x) { return (x - view.cx) * view.scale + W / 2; }
  function sy(y) { return H / 2 - (y - view.cy) * view.scale; }
  function toWorld(px, py) { return [(px - W / 2) / view.scale + view.cx, view.cy - (py - H / 2) / view.scale]; }
  function fit() {
    [W, H] = size();
    let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    const add = (x, y) => { if (Number.isFinite(x) && Number.isFinite(y)) { lo = [Math.min(lo[0], x), Math.min(lo[1], y)]; hi = [Math.max(hi[0], x), Math.max(hi[1], y)]; } };
    for (let k = 0; k < N; k++) { add(tx[k], ty[k]); uavs.forEach((u) => add(u.x[k], u.y[k])); }
    scene.obstacles.forEach((o) => { add(o.circle[0] - o.circle[2], o.circle[1] - o.circle[2]); add(o.circle[0] + o.circle[2], o.circle[1] + o.circle[2]); });
    if (!Number.isFinite(lo[0])) { lo = [-100, -100]; hi = [100, 100]; }
    const pad = 40;
    view.cx = (lo[0] + hi[0]) / 2; view.cy = (lo[1] + hi[1]) / 2;
    view.scale = Math.min((W - 2 * pad) / Math.max(hi[0] - lo[0], 10), (H - 2 * pad) / Math.max(hi[1] - lo[1], 10));
  }

  // ---- drawing -----------------------------------------------------------------------
  function circle(x, y, r) { ctx.beginPath(); ctx.arc(sx(x), sy(y), Math.max(r * view.scale, 0.5), 0, 2 * Math.PI); }
  // A polyline of samples from..to of (xs, ys), skipping points closer than a pixel on screen.
  function polyline(xs, ys, from, to) {
    ctx.beginPath();
    let started = false, px = 0, py = 0;
    for (let k = from; k <= to; k++) {
      const x = xs[k], y = ys[k];
      if (!Number.isFinite(x) || !Number.isFinite(y)) { started = false; continue; }
      const X = sx(x), Y = sy(y);
      if (!started) { ctx.moveTo(X, Y); started = true; px = X; py = Y; } else if (Math.abs(X - px) + Math.abs(Y - py) >= 1 || k === to) { ctx.lineTo(X, Y); px = X; py = Y; }
    }
  }
  function flatPath(pts, close) {
    ctx.beginPath();
    for (let j = 0; j + 1 < pts.length; j += 2) { const X = sx(pts[j]), Y = sy(pts[j + 1]); if (j === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y); }
    if (close) ctx.closePath();
  }
  function niceStep(px) {
    const raw = px / view.scale, p = Math.pow(10, Math.floor(Math.log10(raw)));
    return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) || 10 * p;
  }
  function drawGrid() {
    const step = niceStep(90);
    const [x0, y1] = toWorld(0, 0), [x1, y0] = toWorld(W, H);
    ctx.strokeStyle = '#e6e6e6'; ctx.lineWidth = 1; ctx.fillStyle = '#666'; ctx.font = '11px sans-serif';
    ctx.beginPath();
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) { ctx.moveTo(sx(x), 0); ctx.lineTo(sx(x), H); }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) { ctx.moveTo(0, sy(y)); ctx.lineTo(W, sy(y)); }
    ctx.stroke();
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) ctx.fillText(label(x), sx(x) + 2, H - 4);
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) ctx.fillText(label(y), 2, sy(y) - 2);
    ctx.fillText('east x (m) →', W - 80, H - 16);
    ctx.fillText('↑ north y (m)', 4, 12);
    function label(v) { return String(Math.round(v * 1000) / 1000); }
  }

  function draw() {
    const t0 = performance.now();
    [W, H] = size();
    const k = current;
    if (follow === 'target') { view.cx = tx[k]; view.cy = ty[k]; } else if (follow.startsWith('uav')) { const u = uavs[Number(follow.slice(3))]; view.cx = u.x[k]; view.cy = u.y[k]; }
    ctx.clearRect(0, 0, W, H);
    ctx.fillStyle = '#fff'; ctx.fillRect(0, 0, W, H);
    if (layers.grid) drawGrid();
    if (layers.roads && scene.roads.length) {
      ctx.strokeStyle = '#b9b9b9'; ctx.lineWidth = 2; ctx.beginPath();
      const r = scene.roads;
      for (let j = 0; j + 3 < r.length; j += 4) { ctx.moveTo(sx(r[j]), sy(r[j + 1])); ctx.lineTo(sx(r[j + 2]), sy(r[j + 3])); }
      ctx.stroke();
    }
    const t = T[k];
    scene.obstacles.forEach((o) => {
      const known = t >= o.appears_at_s;
      if (layers.margins) {
        uavs.forEach((u) => {
          if (u.cfg.margin_m === null) return;
          circle(o.circle[0], o.circle[1], o.circle[2] + u.cfg.margin_m);
          ctx.setLineDash([4, 4]); ctx.strokeStyle = known ? 'rgba(200,0,0,0.45)' : 'rgba(120,120,120,0.3)'; ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
        });
      }
      if (layers.nofly) {
        flatPath(o.outline, true);
        ctx.fillStyle = known ? 'rgba(220,40,40,0.25)' : 'rgba(150,150,150,0.12)'; ctx.fill();
        ctx.strokeStyle = known ? '#b00' : '#999'; ctx.lineWidth = 1.5; ctx.stroke();
      }
    });
    if (layers.truth) {
      ctx.strokeStyle = 'rgba(0,0,0,0.18)'; ctx.lineWidth = 1; polyline(tx, ty, 0, N - 1); ctx.stroke();
      ctx.strokeStyle = '#222'; ctx.lineWidth = 1.5; polyline(tx, ty, Math.max(0, k - Math.round(TRAIL_S / dtRec)), k); ctx.stroke();
    }
    uavs.forEach((u) => {
      const rec = u.cfg;
      if (layers.candidates) {
        const c = lastAtOrBefore(rec.candidates, k, 'from');
        if (c) { ctx.fillStyle = 'rgba(255,140,0,0.7)'; for (let j = 0; j + 1 < c.points.length; j += 2) ctx.fillRect(sx(c.points[j]) - 1.5, sy(c.points[j + 1]) - 1.5, 3, 3); }
      }
      if (layers.particles && rec.clouds.samples.length) {
        const ci = lastIndexAtOrBefore(rec.clouds.samples, k);
        if (ci >= 0) {
          const p = rec.clouds.points[ci];
          for (let j = 0; j + 2 < p.length; j += 3) {
            ctx.fillStyle = 'rgba(40,90,200,' + (0.08 + 0.92 * p[j + 2] / 255).toFixed(3) + ')';
            ctx.fillRect(sx(p[j] / 10) - 2, sy(p[j + 1] / 10) - 2, 4, 4);
          }
        }
      }
      if (layers.estimate && u.estX) {
        ctx.strokeStyle = u.color; ctx.globalAlpha = 0.6; ctx.setLineDash([2, 3]); ctx.lineWidth = 1.2;
        polyline(u.estX, u.estY, Math.max(0, k - Math.round(TRAIL_S / dtRec)), k); ctx.stroke(); ctx.setLineDash([]); ctx.globalAlpha = 1;
        if (Number.isFinite(u.estX[k])) { ctx.strokeStyle = u.color; ctx.lineWidth = 2; ctx.beginPath(); const X = sx(u.estX[k]), Y = sy(u.estY[k]); ctx.moveTo(X - 5, Y - 5); ctx.lineTo(X + 5, Y + 5); ctx.moveTo(X - 5, Y + 5); ctx.lineTo(X + 5, Y - 5); ctx.stroke(); }
      }
      if (layers.detour) {
        const d = lastAtOrBefore(rec.detours, k, 'from');
        if (d && d.points.length >= 4) { flatPath(d.points, false); ctx.strokeStyle = '#8b00c9'; ctx.lineWidth = 2; ctx.setLineDash([6, 3]); ctx.stroke(); ctx.setLineDash([]); }
      }
      if (layers.destination && u.destX && Number.isFinite(u.destX[k])) {
        const X = sx(u.destX[k]), Y = sy(u.destY[k]);
        ctx.strokeStyle = u.color; ctx.lineWidth = 2; ctx.strokeRect(X - 5, Y - 5, 10, 10);
      }
      const x = u.x[k], y = u.y[k];
      if (layers.standoff) {
        const cx = u.searching && u.searching[k] && u.estX ? u.estX[k] : u.refX[k];
        const cy = u.searching && u.searching[k] && u.estY ? u.estY[k] : u.refY[k];
        circle(cx, cy, rec.standoff_radius_m); ctx.strokeStyle = u.color; ctx.lineWidth = 1; ctx.globalAlpha = 0.7; ctx.stroke(); ctx.globalAlpha = 1;
      }
      if (layers.fov) { circle(x, y, rec.fov_radius_m); ctx.fillStyle = u.inFov[k] ? 'rgba(60,180,60,0.10)' : 'rgba(120,120,120,0.07)'; ctx.fill(); ctx.strokeStyle = 'rgba(60,140,60,0.5)'; ctx.lineWidth = 1; ctx.stroke(); }
      if (layers.trail) { ctx.strokeStyle = u.color; ctx.lineWidth = 1.5; polyline(u.x, u.y, Math.max(0, k - Math.round(TRAIL_S / dtRec)), k); ctx.stroke(); }
      if (layers.uav) {
        const a = -(u.heading[k] * Math.PI) / 180, X = sx(x), Y = sy(y);
        ctx.save(); ctx.translate(X, Y); ctx.rotate(a);
        ctx.beginPath(); ctx.moveTo(11, 0); ctx.lineTo(-7, 6); ctx.lineTo(-3, 0); ctx.lineTo(-7, -6); ctx.closePath();
        ctx.fillStyle = u.color; ctx.fill(); ctx.restore();
        ctx.fillStyle = u.color; ctx.font = '11px sans-serif'; ctx.fillText(rec.name, X + 10, Y - 8);
      }
    });
    if (layers.truth) {
      const X = sx(tx[k]), Y = sy(ty[k]);
      ctx.fillStyle = '#111'; ctx.beginPath(); ctx.arc(X, Y, 4.5, 0, 2 * Math.PI); ctx.fill();
    }
    // Scale bar.
    const bar = niceStep(100);
    ctx.strokeStyle = '#000'; ctx.lineWidth = 2; ctx.beginPath(); ctx.moveTo(W - 20 - bar * view.scale, H - 30); ctx.lineTo(W - 20, H - 30); ctx.stroke();
    ctx.fillStyle = '#000'; ctx.font = '11px sans-serif'; ctx.fillText(bar + ' m', W - 20 - bar * view.scale, H - 34);

    // Numbers of this sample.
    $('time').textContent = 't = ' + fmt(T[k], 2) + ' s  (sample ' + k + ' of ' + (N - 1) + ')';
    scrub.value = String(k);
    const shown = metricsAt(k);
    metricRows.forEach(([, key]) => uavs.forEach((u) => { cells[key][u.i].textContent = shown[u.i][key]; }));
    const cloudNote = uavs.map((u) => {
      const ci = lastIndexAtOrBefore(u.cfg.clouds.samples, k);
      return ci < 0 ? null : u.cfg.name + ': ' + Math.round(u.cfg.clouds.points[ci].length / 3) + ' of ' + u.cfg.clouds.counts[ci] + ' particles (sample ' + u.cfg.clouds.samples[ci] + ')';
    }).filter(Boolean).join('; ');
    $('cloud-note').textContent = cloudNote;
    if (!drawn[k]) { drawn[k] = 1; drawnCount++; }
    framesDrawn++;
    const ms = performance.now() - t0;
    if (frameMs.length < 100000) frameMs.push(ms);
  }
  function lastIndexAtOrBefore(arr, k) {
    let lo = 0, hi = arr.length - 1, best = -1;
    while (lo <= hi) { const m = (lo + hi) >> 1; if (arr[m] <= k) { best = m; lo = m + 1; } else hi = m - 1; }
    return best;
  }

  // ---- the read-only state object for tests and scripts -------------------------------
  function frameStats(list) {
    if (!list.length) return { count: 0, mean_ms: 0, p95_ms: 0, max_ms: 0 };
    const s = [...list].sort((a, b) => a - b);
    return { count: s.length, mean_ms: s.reduce((a, b) => a + b, 0) / s.length, p95_ms: s[Math.min(s.length - 1, Math.floor(0.95 * s.length))], max_ms: s[s.length - 1] };
  }
  const api = {
    get samples() { return N; },
    get current() { return current; },
    get time_s() { return T[current]; },
    get playing() { return playing; },
    get speed() { return speed; },
    get drawnCount() { return drawnCount; },
    get allDrawn() { return drawnCount === N; },
    get framesDrawn() { return framesDrawn; },
    get follow() { return follow; },
    get layers() { return Object.assign({}, layers); },
    get events() { return events.map((e) => ({ k: e.k, t_s: T[e.k], label: e.label })); },
    get errors() { return errors.slice(); },
    get shown() { return metricsAt(current); },
    get shownText() { return uavs.map((u) => { const o = {}; metricRows.forEach(([, key]) => { o[key] = cells[key][u.i].textContent; }); return o; }); },
    get frameTimes() { return frameStats(frameMs); },
    drawnAt(k) { return drawn[k] === 1; },
  };
  Object.defineProperty(window, 'standoffReplay', { value: Object.freeze(api), writable: false, configurable: false });

  // The view to open with, from the address: #t=120&follow=target&zoom=3 (for sharing a
  // moment of a run); layers=-particles,-roads turns layers off.
  fit();
  if (hash.has('zoom') && Number(hash.get('zoom')) > 0) view.scale *= Number(hash.get('zoom'));
  const wantFollow = hash.get('follow');
  if (wantFollow && [...followSel.options].some((o) => o.value === wantFollow)) { follow = wantFollow; followSel.value = wantFollow; }
  (hash.get('layers') || '').split(',').filter((s) => s.startsWith('-')).forEach((s) => {
    const cb = $('layer-' + s.slice(1));
    if (cb) { cb.checked = false; layers[s.slice(1)] = false; }
  });
  setSample(hash.has('t') ? sampleAt(Number(hash.get('t'))) : 0);

  // ---- the browser test's driver (only with #autotest=...) ---------------------------
  function report(result) {
    const pre = document.createElement('pre');
    pre.id = 'autotest-result';
    pre.hidden = true;
    pre.textContent = JSON.stringify(result);
    document.body.appendChild(pre);
  }
  if (autotest === 'play') {
    // Play to the end through the page's controls at 16x, then read the metrics table at the
    // requested samples by moving the scrubber.
    const checks = (hash.get('check') || '').split(',').filter((s) => s !== '').map(Number);
    const sel = $('speed'); sel.value = hash.get('speed') || '16'; sel.dispatchEvent(new Event('change'));
    $('play').click();
    const wait = () => {
      if (playing) { setTimeout(wait, 50); return; }
      const ended = current === N - 1;
      const drawnAll = drawnCount === N;
      const seen = checks.map((k) => { scrub.value = String(k); scrub.dispatchEvent(new Event('input')); return { k, current, shown: api.shownText }; });
      const missing = [];
      for (let j = 0; j < N && missing.length < 20; j++) if (!drawn[j]) missing.push(j);
      report({ ended, drawnAll, drawnCount, samples: N, missing, framesDrawn, checks: seen, errors: errors.slice(), resources: performance.getEntriesByType('resource').length, events: events.length });
    };
    setTimeout(wait, 50);
  } else if (autotest === 'perf') {
    // Frame time in real time (no virtual time): 100 frames at each of three places of the
    // run, as playing at 16x draws them, following the target (the whole view moves), each
    // frame forced to pixels by reading one back.
    followSel.value = 'target'; followSel.dispatchEvent(new Event('change'));
    const times = [];
    [0, Math.floor(N / 2), Math.max(0, N - 101)].forEach((start) => {
      for (let f = 0; f < 100; f++) {
        const s = performance.now();
        current = sampleAt(T[start] + (f * 16 * 16.7) / 1000);
        draw();
        ctx.getImageData(0, 0, 1, 1);
        times.push(performance.now() - s);
      }
    });
    report({ samples: N, frames: frameStats(times), errors: errors.slice() });
  }
})();
