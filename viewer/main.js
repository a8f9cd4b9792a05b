'use strict';
// The page: loading a trace (file picker, drag and drop, or ?trace=URL as `forage view`
// serves it), the playback clock and the controls. The clock is a tick number, fractional
// while playing, so that robots glide between samples.
(() => {
  const $ = (id) => document.getElementById(id);
  const renderer = new ForageRender.Renderer($('arena'));
  const player = {trace: null, tick: 0, playing: false, lastFrame: 0, dirty: true, drawMs: 0};

  // The samples around `tick`: drawing interpolates between sample and next.
  function viewAt(tick) {
    const t = player.trace;
    const k = Math.max(0, ForageTrace.countAtMost(t.sampleTicks, tick) - 1);
    const next = Math.min(k + 1, t.samples - 1);
    const span = t.sampleTicks[next] - t.sampleTicks[k];
    return {
      tick: Math.floor(tick), sample: k, next,
      frac: span > 0 ? Math.min(1, (tick - t.sampleTicks[k]) / span) : 0,
      trails: $('show-trails').checked,
      trailSeconds: Math.max(1, Number($('trail-seconds').value) || 20),
      pheromones: $('show-pheromones').checked,
    };
  }

  function formatTime(seconds) {
    const m = Math.floor(seconds / 60), s = seconds - 60 * m;
    return `${m}:${s.toFixed(1).padStart(4, '0')}`;
  }

  function showCounters(view) {
    const t = player.trace, totals = ForageTrace.totalsAt(t, view.tick);
    $('time').textContent = formatTime(view.tick / t.header.ticksPerSecond);
    $('tick').textContent = String(view.tick);
    $('collected').textContent = String(totals.delivered);
    $('seeds').textContent = String(t.seedCount);
    $('percent').textContent = totals.percent.toFixed(1);
    $('pickups').textContent = String(totals.pickedUp);
    $('carried').textContent = String(totals.carried);
    $('pheromones').textContent = String(totals.pheromones);
    $('fitness').textContent = String(totals.fitness);
    $('scrubber').value = String(view.tick);
    const counts = new Map();
    for (let r = 0; r < t.robots; ++r) {
      const s = t.state[view.sample * t.robots + r];
      counts.set(s, (counts.get(s) || 0) + 1);
    }
    for (const li of $('legend').children) {
      li.querySelector('.count').textContent = String(counts.get(Number(li.dataset.state)) || 0);
    }
  }

  function buildLegend(t) {
    const legend = $('legend');
    legend.replaceChildren();
    const entries = t.states.length ? t.states.map((name, i) => [name || '(none)', i])
                                    : [['robot (no states reported)', ForageTrace.NO_STATE]];
    for (const [name, index] of entries) {
      const li = document.createElement('li');
      li.dataset.state = String(index);
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = ForageRender.stateColour(t, index);
      const label = document.createElement('span');
      label.textContent = name;
      const count = document.createElement('span');
      count.className = 'count';
      li.append(swatch, label, count);
      legend.append(li);
    }
  }

  function frame(now) {
    const t = player.trace;
    if (t && player.playing) {
      const dt = Math.min(0.25, (now - player.lastFrame) / 1000);  // a hidden tab must not jump
      player.tick += dt * Number($('speed').value) * t.header.ticksPerSecond;
      if (player.tick >= t.lastTick) {
        player.tick = t.lastTick;
        setPlaying(false);
      }
      player.dirty = true;
    }
    player.lastFrame = now;
    if (player.dirty && t) {
      const start = performance.now();
      const view = viewAt(player.tick);
      renderer.draw(view);
      showCounters(view);
      player.drawMs = performance.now() - start;
      player.dirty = false;
    }
    requestAnimationFrame(frame);
  }

  function setPlaying(playing) {
    const t = player.trace;
    if (playing && t && player.tick >= t.lastTick) player.tick = 0;  // play again from the start
    player.playing = playing && !!t;
    $('play').textContent = player.playing ? 'Pause' : 'Play';
    document.body.dataset.playing = String(player.playing);
  }

  function seek(tick) {
    if (!player.trace) return;
    player.tick = Math.max(0, Math.min(player.trace.lastTick, Math.round(tick)));
    player.dirty = true;
  }

  function step(delta) {
    setPlaying(false);
    seek(Math.floor(player.tick) + delta);
  }

  function showMessage(text, isError) {
    const m = $('message');
    m.textContent = text;
    m.hidden = !text;
    m.classList.toggle('error', !!isError);
    document.body.dataset.error = isError ? text : '';
  }

  function showTrace(trace) {
    const h = trace.header;
    player.trace = trace;
    player.tick = 0;
    renderer.setTrace(trace);
    buildLegend(trace);
    $('title').textContent = `${trace.name}: ${h.algorithm}, ${h.distribution}, ${h.robots} robots`;
    $('info').textContent =
        `algorithm ${h.algorithm}\ndistribution ${h.distribution}\nphysics ${h.physics}\n` +
        `trial seed ${h.trialSeed}\n${trace.lastTick} ticks (${formatTime(trace.lastTick / h.ticksPerSecond)})` +
        `, poses every ${h.sampleEvery} tick${h.sampleEvery > 1 ? 's' : ''}\n` +
        `result: ${trace.result.deliveries} of ${trace.seedCount} seeds ` +
        `(${Number(trace.result.percent_collected).toFixed(2)} %)`;
    const scrubber = $('scrubber');
    scrubber.max = String(trace.lastTick);
    for (const id of ['play', 'back', 'forward', 'scrubber']) $(id).disabled = false;
    showMessage('');
    setPlaying(false);
    player.dirty = true;
    document.body.dataset.loaded = 'true';
  }

  async function open(bytesPromise, name) {
    setPlaying(false);
    document.body.dataset.loaded = 'false';
    showMessage(`Loading ${name}…`);
    try {
      showTrace(await ForageTrace.load(await bytesPromise, name));
    } catch (e) {
      player.trace = null;
      showMessage(e instanceof ForageTrace.TraceError ? e.message : `${name}: ${e.message}`, true);
      document.body.dataset.loaded = 'error';
    }
  }

  function openFile(file) {
    open(file.arrayBuffer().then((b) => new Uint8Array(b)), file.name);
  }

  async function fetchBytes(url) {
    const response = await fetch(url, {cache: 'no-store'});
    if (!response.ok) throw new Error(`cannot load (HTTP ${response.status})`);
    return new Uint8Array(await response.arrayBuffer());
  }

  // Controls.
  $('file').addEventListener('change', (e) => { if (e.target.files[0]) openFile(e.target.files[0]); });
  $('play').addEventListener('click', () => setPlaying(!player.playing));
  $('back').addEventListener('click', () => step(-1));
  $('forward').addEventListener('click', () => step(1));
  $('scrubber').addEventListener('input', (e) => seek(Number(e.target.value)));
  for (const id of ['show-trails', 'trail-seconds', 'show-pheromones']) {
    $(id).addEventListener('input', () => { player.dirty = true; });
  }
  document.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
    if (e.key === ' ') setPlaying(!player.playing);
    else if (e.key === 'ArrowLeft') step(-1);
    else if (e.key === 'ArrowRight') step(1);
    else if (e.key === 'Home') seek(0);
    else if (e.key === 'End' && player.trace) seek(player.trace.lastTick);
    else return;
    e.preventDefault();
  });
  $('arena').addEventListener('mousemove', (e) => {
    if (!player.trace) return;
    const view = viewAt(player.tick), rect = e.target.getBoundingClientRect();
    const r = renderer.robotAt(view, e.clientX - rect.left, e.clientY - rect.top);
    const t = player.trace;
    if (r < 0) { $('hover').textContent = ''; return; }
    const s = t.state[view.sample * t.robots + r];
    $('hover').textContent = `robot ${r}: ${s === ForageTrace.NO_STATE ? '' : t.states[s]}` +
                             `${t.carrying[view.sample * t.robots + r] ? ', carrying a seed' : ''}`;
  });
  // Drag and drop anywhere on the page.
  document.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
  document.addEventListener('dragleave', () => document.body.classList.remove('dragging'));
  document.addEventListener('drop', (e) => {
    e.preventDefault();
    document.body.classList.remove('dragging');
    if (e.dataTransfer.files[0]) openFile(e.dataTransfer.files[0]);
  });
  window.addEventListener('resize', () => { player.dirty = true; });

  // For scripts and the browser test: the loaded trace and the clock.
  window.forageViewer = {
    get trace() { return player.trace; },
    get tick() { return Math.floor(player.tick); },
    get playing() { return player.playing; },
    get drawMs() { return player.drawMs; },  // the last frame's drawing time
    seek, step, setPlaying,
    totalsAt: (tick) => ForageTrace.totalsAt(player.trace, tick),
  };

  const traceUrl = new URLSearchParams(location.search).get('trace');
  if (traceUrl) open(fetchBytes(traceUrl), decodeURIComponent(traceUrl.split('/').pop()));
  requestAnimationFrame(frame);
})();
