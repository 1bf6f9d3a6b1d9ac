'use strict';
// The results page (report/results_page.h): every panel drawn from the JSON in #gf-data. Names
// from the results folder are shown with textContent only.
(function () {
  const data = JSON.parse(document.getElementById('gf-data').textContent);
  const $ = (id) => document.getElementById(id);
  const el = (tag, text) => {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2',
                   '#17becf', '#7f7f7f', '#bcbd22'];

  $('gf-title').textContent = 'gaitforge results: ' + data.title;
  const own = data.runs.filter((r) => !r.reference).length;
  $('gf-folder').textContent = 'folder ' + data.folder + ', ' + own + (own === 1 ? ' run' : ' runs') +
      (own < data.runs.length ? ', and the full-budget reference beside them' : '');
  $('gf-study').textContent = data.study || '(no study.toml in the folder)';

  // --- Summary tables, sortable by any column --------------------------------------------------
  for (const table of data.summary) {
    const section = $('gf-summary');
    section.appendChild(el('h2', table.heading));
    const t = el('table');
    t.className = 'summary';
    const head = el('tr');
    table.header.forEach((name, column) => {
      const th = el('th', name);
      th.addEventListener('click', () => sortBy(t, column));
      head.appendChild(th);
    });
    t.appendChild(head);
    for (const row of table.rows) {
      const tr = el('tr');
      for (const cell of row) tr.appendChild(el('td', cell));
      t.appendChild(tr);
    }
    section.appendChild(t);
  }
  function sortBy(table, column) {
    const rows = Array.from(table.querySelectorAll('tr')).slice(1);
    const key = (tr) => {
      const text = tr.children[column].textContent;
      const x = parseFloat(text);
      return isNaN(x) ? text : x;
    };
    const up = table.dataset.sorted !== String(column);
    rows.sort((a, b) => {
      const ka = key(a), kb = key(b);
      const order = typeof ka === 'number' && typeof kb === 'number' ? ka - kb
                                                                      : String(ka).localeCompare(String(kb));
      return up ? order : -order;
    });
    table.dataset.sorted = up ? String(column) : '';
    for (const tr of rows) table.appendChild(tr);
  }

  // --- A line plot on a canvas: axes, series, an optional band and a cursor ----------------------
  function plot(canvas, opts) {
    const ctx = canvas.getContext('2d');
    const W = canvas.width, H = canvas.height, L = 60, R = 10, T = 10, B = 30;
    ctx.clearRect(0, 0, W, H);
    const xs = [], ys = [];
    for (const s of opts.series) { xs.push(...s.x); ys.push(...s.y.filter(Number.isFinite)); }
    for (const b of opts.bands || []) ys.push(...b.low, ...b.high);
    if (!xs.length || !ys.length) return null;
    let x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
    if (x1 === x0) x1 = x0 + 1;
    if (y1 === y0) { y1 += 0.5; y0 -= 0.5; }
    const px = (x) => L + (x - x0) / (x1 - x0) * (W - L - R);
    const py = (y) => H - B - (y - y0) / (y1 - y0) * (H - T - B);
    ctx.strokeStyle = '#888'; ctx.fillStyle = '#444'; ctx.font = '11px sans-serif';
    ctx.strokeRect(L, T, W - L - R, H - T - B);
    for (let k = 0; k <= 4; ++k) {
      const y = y0 + (y1 - y0) * k / 4, x = x0 + (x1 - x0) * k / 4;
      ctx.fillText(y.toPrecision(3), 2, py(y) + 4);
      ctx.fillText(x.toPrecision(3), px(x) - 10, H - B + 14);
    }
    if (opts.xlabel) ctx.fillText(opts.xlabel, W / 2, H - 3);
    (opts.bands || []).forEach((b) => {
      ctx.fillStyle = b.colour + '33';
      ctx.beginPath();
      b.x.forEach((x, i) => (i ? ctx.lineTo(px(x), py(b.high[i])) : ctx.moveTo(px(x), py(b.high[i]))));
      for (let i = b.x.length - 1; i >= 0; --i) ctx.lineTo(px(b.x[i]), py(b.low[i]));
      ctx.fill();
    });
    for (const s of opts.series) {
      ctx.strokeStyle = s.colour; ctx.lineWidth = 1.5;
      ctx.beginPath();
      s.x.forEach((x, i) => {
        if (!i) ctx.moveTo(px(x), py(s.y[i]));
        else if (opts.steps) { ctx.lineTo(px(x), py(s.y[i - 1])); ctx.lineTo(px(x), py(s.y[i])); }
        else ctx.lineTo(px(x), py(s.y[i]));
      });
      ctx.stroke();
    }
    if (opts.cursor !== undefined) {
      const cx = px(opts.cursor);
      ctx.strokeStyle = '#000'; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(cx, T); ctx.lineTo(cx, H - B); ctx.stroke();
      canvas.dataset.cursorX = cx.toFixed(1);
    }
    return { x0, x1, L, R, W, unpx: (cx) => x0 + (cx - L) / (W - L - R) * (x1 - x0) };
  }

  // --- Convergence: median and quartiles of best-so-far per optimizer ---------------------------
  const groups = new Map();
  for (const run of data.runs) {
    if (run.reference) continue;  // not one of the folder's runs: in no curve
    const key = run.phase + ' / ' + run.optimizer;
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(run);
  }
  const shown = new Map();
  let colourIndex = 0;
  const quantile = (sorted, q) => {
    const at = (sorted.length - 1) * q, lo = Math.floor(at), hi = Math.ceil(at);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
  };
  const curves = [];
  for (const [key, runs] of groups) {
    const colour = colours[colourIndex++ % colours.length];
    const withHistory = runs.filter((r) => r.history.length);
    if (!withHistory.length) continue;
    const grid = Array.from(new Set(withHistory.flatMap((r) => r.history.map((p) => p[0]))))
        .sort((a, b) => a - b);
    const at = (history, e) => {  // the best so far at e evaluations: a step function
      let v = NaN;
      for (const [x, y] of history) { if (x <= e) v = y; else break; }
      return v;
    };
    const median = [], low = [], high = [];
    for (const e of grid) {
      const v = withHistory.map((r) => at(r.history, e)).filter(Number.isFinite).sort((a, b) => a - b);
      median.push(v.length ? quantile(v, 0.5) : NaN);
      low.push(v.length ? quantile(v, 0.25) : NaN);
      high.push(v.length ? quantile(v, 0.75) : NaN);
    }
    curves.push({ key, colour, x: grid, median, low, high });
    shown.set(key, true);
    const label = el('label');
    const box = el('input');
    box.type = 'checkbox'; box.checked = true;
    box.addEventListener('change', () => { shown.set(key, box.checked); drawConvergence(); });
    label.appendChild(box);
    const name = el('span', ' ' + key);
    name.style.color = colour;
    label.appendChild(name);
    $('gf-convergence-legend').appendChild(label);
  }
  let convergenceAxes = null;
  function drawConvergence() {
    const visible = curves.filter((c) => shown.get(c.key));
    convergenceAxes = plot($('gf-convergence-plot'), {
      xlabel: 'evaluations', steps: true,
      series: visible.map((c) => ({ x: c.x, y: c.median, colour: c.colour })),
      bands: visible.map((c) => ({ x: c.x, low: c.low, high: c.high, colour: c.colour })),
    });
  }
  drawConvergence();
  $('gf-convergence-plot').addEventListener('mousemove', (e) => {
    if (!convergenceAxes) return;
    const r = e.target.getBoundingClientRect();
    const x = convergenceAxes.unpx((e.clientX - r.left) * e.target.width / r.width);
    const parts = [];
    for (const c of curves) {
      if (!shown.get(c.key)) continue;
      let i = 0;
      while (i + 1 < c.x.length && c.x[i + 1] <= x) ++i;
      parts.push(c.key + ': ' + (Number.isFinite(c.median[i]) ? c.median[i].toFixed(4) : '-'));
    }
    $('gf-convergence-hover').textContent = Math.round(x) + ' evaluations — ' + parts.join(', ');
  });
  if (!curves.length) $('gf-convergence').hidden = true;

  // --- One run: its history, a joint's series, its footfalls, its energy --------------------------
  const runSelect = $('gf-run-select');
  data.runs.forEach((run, i) => {
    const o = el('option', (run.reference ? 'full-budget reference: ' : '') + run.name + '  (' +
                 (run.fitness === null ? 'failed' : run.fitness.toFixed(4)) + ')');
    o.value = String(i);
    runSelect.appendChild(o);
  });
  const quantities = [['_angle_rad', 'angle, rad'], ['_speed_rad_s', 'speed, rad/s'],
                      ['_torque_Nm', 'torque, N·m'], ['_power_W', 'power, W']];
  for (const [suffix, label] of quantities) {
    const o = el('option', label);
    o.value = suffix;
    $('gf-quantity-select').appendChild(o);
  }
  let run = null;
  let time = 0;
  function selectRun(i) {
    run = data.runs[i];
    $('gf-run-fitness').textContent = 'fitness ' + (run.fitness === null ? 'failed' : run.fitness.toFixed(6)) +
        ', ' + run.evaluations + ' evaluations';
    const joints = new Set();
    for (const name of Object.keys(run.series.columns))
      for (const [suffix] of quantities) if (name.endsWith(suffix)) joints.add(name.slice(0, -suffix.length));
    const joint = $('gf-joint-select');
    const previous = joint.value;
    joint.textContent = '';
    for (const j of joints) { const o = el('option', j); o.value = j; joint.appendChild(o); }
    if (joints.has(previous)) joint.value = previous;
    plot($('gf-history-plot'), {
      xlabel: 'evaluations (best so far)', steps: true,
      series: [{ x: run.history.map((p) => p[0]), y: run.history.map((p) => p[1]), colour: colours[0] }],
    });
    const energy = $('gf-energy');
    energy.textContent = '';
    // The body's energy and cost of transport; each joint's own are in the series.
    const perJoint = (key) => Array.from(joints).some((j) => key.startsWith(j + '_'));
    for (const [key, value] of Object.entries(run.metrics)) {
      if (!/cot|energy|work|dissipated/.test(key) || perJoint(key)) continue;
      const tr = el('tr');
      tr.appendChild(el('td', key));
      tr.appendChild(el('td', value === null ? '-' : String(value)));
      energy.appendChild(tr);
    }
    drawRun();
  }
  function drawRun() {
    const columns = run.series.columns;
    const name = $('gf-joint-select').value + $('gf-quantity-select').value;
    const note = $('gf-series-note');
    if (columns[name]) {
      note.textContent = '';
      plot($('gf-series-plot'), { xlabel: 'time, s', cursor: time,
        series: [{ x: run.series.time, y: columns[name], colour: colours[1] }] });
    } else {
      note.textContent = 'This run records no joint series (' + name + ' is missing from its timeseries.csv).';
      $('gf-series-plot').getContext('2d').clearRect(0, 0, 900, 260);
    }
    drawFootfalls();
  }
  function drawFootfalls() {
    const canvas = $('gf-footfall-plot');
    const ctx = canvas.getContext('2d');
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const feet = Object.keys(run.series.columns).filter((c) => c.endsWith('_contact'));
    $('gf-footfall-note').textContent = feet.length ? '' : 'No foot contact columns in this run\'s timeseries.csv.';
    if (!feet.length) return;
    const t = run.series.time, L = 160, W = canvas.width - L - 10;
    const rowH = Math.min(20, (canvas.height - 10) / feet.length);
    const t0 = t[0], t1 = t[t.length - 1] || 1;
    feet.forEach((foot, k) => {
      ctx.fillStyle = '#444'; ctx.font = '11px sans-serif';
      ctx.fillText(foot.replace(/_contact$/, ''), 2, 5 + k * rowH + rowH * 0.7);
      ctx.fillStyle = colours[k % colours.length];
      const c = run.series.columns[foot];
      for (let i = 0; i + 1 < t.length; ++i)
        if (c[i] > 0.5)
          ctx.fillRect(L + (t[i] - t0) / (t1 - t0) * W, 5 + k * rowH, (t[i + 1] - t[i]) / (t1 - t0) * W + 0.5, rowH - 4);
    });
    ctx.strokeStyle = '#000';
    const cx = L + (time - t0) / (t1 - t0) * W;
    ctx.beginPath(); ctx.moveTo(cx, 0); ctx.lineTo(cx, canvas.height); ctx.stroke();
  }
  runSelect.addEventListener('change', () => selectRun(Number(runSelect.value)));
  $('gf-joint-select').addEventListener('change', drawRun);
  $('gf-quantity-select').addEventListener('change', drawRun);

  // --- The replay: a run's recorded geometry in three.js ------------------------------------------
  // Each phase's best, and the full-budget reference when the page has one.
  const replayable = data.runs.filter((r) => r.replayed);
  const replayIndex = data.runs.findIndex((r) => r.replayed && !r.reference);
  const replaySelect = $('gf-replay-select');
  replayable.forEach((r, i) => {
    const o = el('option', (r.reference ? 'full-budget reference: ' : 'best of phase ' + r.phase + ': ') + r.name);
    o.value = String(i);
    replaySelect.appendChild(o);
  });
  const scrubber = $('gf-scrubber');
  const canvas = $('gf-replay-canvas');
  let renderer = null, scene, camera, parts = [];
  let replayed = null, columns = {}, frames = 0, segments = [], feet = [];
  let yaw = 0.6, pitch = 0.35, distance = 1.2;
  if (replayable.length) {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setClearColor(0xf4f4f4);
    scene = new THREE.Scene();
    camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.01, 100);
    scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(1, 3, 2);
    scene.add(sun);
    // The ground: a plane a hair below y = 0 with a 0.1 m grid on it.
    const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(40, 40),
                                  new THREE.MeshBasicMaterial({ color: 0xdedede }));
    ground.rotation.x = -Math.PI / 2;
    ground.position.y = -0.002;
    scene.add(ground);
    scene.add(new THREE.GridHelper(40, 400, 0x777777, 0x9a9a9a));
    // Turned by dragging, zoomed by the wheel; it follows the body.
    let drag = null;
    canvas.addEventListener('mousedown', (e) => { drag = [e.clientX, e.clientY]; });
    window.addEventListener('mouseup', () => { drag = null; });
    window.addEventListener('mousemove', (e) => {
      if (!drag) return;
      yaw -= (e.clientX - drag[0]) * 0.01;
      pitch = Math.max(-0.2, Math.min(1.5, pitch + (e.clientY - drag[1]) * 0.01));
      drag = [e.clientX, e.clientY];
      draw();
    });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      distance = Math.max(0.2, Math.min(10, distance * Math.exp(e.deltaY * 0.001)));
      draw();
    });
  } else {
    $('gf-replay-note').textContent = 'No run to replay.';
  }
  function loadReplay(r) {
    replayed = r;
    columns = r.series.columns;
    frames = r.series.time.length;
    scrubber.max = String(Math.max(frames - 1, 0));
    for (const p of parts) scene.remove(p.mesh);
    parts = [];
    segments = [];
    for (const name of Object.keys(columns)) {
      const link = name.match(/^(.*)_from_x_m$/);
      if (link && columns[link[1] + '_to_x_m']) segments.push([link[1] + '_from', link[1] + '_to', link[1]]);
      const spring = name.match(/^(.*)_top_x_m$/);
      if (spring && columns[spring[1] + '_bottom_x_m']) segments.push([spring[1] + '_top', spring[1] + '_bottom', spring[1]]);
    }
    feet = Object.keys(columns).filter((c) => c.endsWith('_contact')).map((c) => c.slice(0, -8))
        .filter((f) => columns[f + '_x_m']);
    $('gf-replay-label').textContent = (r.reference ? 'The full-budget reference (stored with the program, not this folder\'s): '
                                                    : 'The best run of phase ' + r.phase + ': ') +
        r.name + ' (fitness ' + (r.fitness === null ? 'failed' : r.fitness.toFixed(4)) + ').';
    $('gf-replay-note').textContent = segments.length ? '' :
        'This run records no geometry (no *_from_x_m columns in its timeseries.csv): nothing to replay.';
    for (const [, , name] of segments) {
      const torso = name === 'torso';
      const mesh = new THREE.Mesh(new THREE.CylinderBufferGeometry(0.006, 0.006, 1, 8),
                                  new THREE.MeshLambertMaterial({ color: torso ? 0x4466aa : /spring/.test(name) ? 0xaa8844 : 0x777777 }));
      parts.push({ kind: 'link', name, mesh, torso });
      scene.add(mesh);
    }
    for (const f of feet) {
      const mesh = new THREE.Mesh(new THREE.SphereBufferGeometry(0.015, 12, 8),
                                  new THREE.MeshLambertMaterial({ color: 0x333333 }));
      parts.push({ kind: 'foot', name: f, mesh });
      scene.add(mesh);
    }
    if (columns.com_x_m) {
      const points = [];
      for (let i = 0; i < frames; ++i)
        points.push(new THREE.Vector3(columns.com_x_m[i], columns.com_y_m[i], columns.com_z_m[i]));
      const mesh = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                                  new THREE.LineBasicMaterial({ color: 0xcc3333 }));
      parts.push({ kind: 'path', mesh });
      scene.add(mesh);
    }
    time = Math.min(time, r.series.time[frames - 1] || 0);
  }
  const frameAt = (t) => {
    const times = replayed.series.time;
    let i = 0;
    while (i + 1 < times.length && times[i + 1] <= t) ++i;
    return i;
  };
  function drawScene(i) {
    if (!renderer || !segments.length) return;
    const v = (name) => new THREE.Vector3(columns[name + '_x_m'][i], columns[name + '_y_m'][i], columns[name + '_z_m'][i]);
    const up = new THREE.Vector3(0, 1, 0);
    let s = 0;
    for (const part of parts) {
      if (part.kind === 'link') {
        const [from, to] = segments[s++];
        const a = v(from), b = v(to);
        const d = b.clone().sub(a), length = Math.max(d.length(), 1e-6);
        part.mesh.position.copy(a.clone().add(b).multiplyScalar(0.5));
        part.mesh.scale.set(part.torso ? 3 : 1, length, part.torso ? 3 : 1);
        part.mesh.quaternion.setFromUnitVectors(up, d.normalize());
      } else if (part.kind === 'foot') {
        part.mesh.position.copy(v(part.name));
        part.mesh.material.color.setHex(columns[part.name + '_contact'][i] > 0.5 ? 0xdd5500 : 0x333333);
      }
    }
    const target = columns.com_x_m ? new THREE.Vector3(columns.com_x_m[i], columns.com_y_m[i], columns.com_z_m[i])
                                   : v(segments[0][0]);
    camera.position.set(target.x + distance * Math.cos(pitch) * Math.sin(yaw), target.y + distance * Math.sin(pitch),
                        target.z + distance * Math.cos(pitch) * Math.cos(yaw));
    camera.lookAt(target);
    renderer.render(scene, camera);
  }
  function draw() {
    if (!replayed) { if (run) drawRun(); return; }
    const i = frameAt(time);
    scrubber.value = String(i);
    $('gf-time').textContent = time.toFixed(2) + ' s';
    drawScene(i);
    if (run) drawRun();
  }
  scrubber.addEventListener('input', () => {
    time = replayed ? replayed.series.time[Number(scrubber.value)] || 0 : 0;
    draw();
  });
  replaySelect.addEventListener('change', () => { loadReplay(replayable[Number(replaySelect.value)]); draw(); });
  let playing = false, last = null;
  $('gf-play').addEventListener('click', () => {
    playing = !playing;
    $('gf-play').textContent = playing ? 'pause' : 'play';
    last = null;
    if (playing) requestAnimationFrame(step);
  });
  function step(now) {
    if (!playing || !replayed) return;
    if (last !== null) {
      const times = replayed.series.time;
      time += (now - last) / 1000 * Number($('gf-speed').value);
      if (time > times[times.length - 1]) time = times[0];
    }
    last = now;
    draw();
    requestAnimationFrame(step);
  }
  if (replayable.length) loadReplay(replayable[0]);

  selectRun(Math.max(replayIndex, 0));
  runSelect.value = String(Math.max(replayIndex, 0));
  draw();

  // --- #selftest: what a headless browser checks (tests/app/report_test.cpp) --------------------
  if (location.hash === '#selftest') {
    const result = { errors: window.gfErrors, frames, segments: segments.length,
                     replayable: replayable.map((r) => r.name) };
    // Pixels of neither the background nor the ground plane: the body, its path, the grid.
    const background = (pixels) => {
      const far = (k, c) => Math.abs(pixels[k] - c) + Math.abs(pixels[k + 1] - c) + Math.abs(pixels[k + 2] - c) > 30;
      let n = 0;
      for (let k = 0; k < pixels.length; k += 4)
        if (far(k, 0xf4) && far(k, 0xde)) ++n;
      return n;
    };
    const grab = () => {
      const gl = renderer.getContext();
      const pixels = new Uint8Array(canvas.width * canvas.height * 4);
      gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      return pixels;
    };
    if (renderer && segments.length) {
      const setFrame = (i) => { scrubber.value = String(i); scrubber.dispatchEvent(new Event('input')); };
      setFrame(0);
      const first = grab();
      const cursorFirst = $('gf-series-plot').dataset.cursorX;
      setFrame(Math.floor((frames - 1) * 0.6));
      const later = grab();
      const cursorLater = $('gf-series-plot').dataset.cursorX;
      let changed = 0;
      for (let k = 0; k < first.length; k += 4)
        if (first[k] !== later[k] || first[k + 1] !== later[k + 1] || first[k + 2] !== later[k + 2]) ++changed;
      Object.assign(result, { drawn: background(first), changed, cursorFirst, cursorLater });
    }
    const out = $('gf-selftest');
    out.textContent = JSON.stringify(result);
    out.hidden = false;
  }
})();
