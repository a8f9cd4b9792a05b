'use strict';
// Draws one moment of a trace on a canvas, seen from above: x east, y north, the nest at the
// centre. The walls, floor grid and nest are drawn once into an offscreen canvas; each frame
// then draws pheromones, seeds, trails and robots over it.
const ForageRender = (() => {
  const PALETTE = ['#2f7fc1', '#e4572e', '#2a9d5c', '#9b59b6', '#d4a017', '#17becf', '#8c564b',
                   '#e377c2', '#7f7f7f', '#bcbd22'];
  const NO_STATE_COLOUR = '#4a6fa5';
  const SEED = '#e0a020';
  const PHEROMONE = [170, 60, 200];  // rgb
  const ALPHA_BANDS = 8;             // pheromones and trails are batched by opacity

  function stateColour(trace, index) {
    if (index === ForageTrace.NO_STATE || trace.states[index] === '') return NO_STATE_COLOUR;
    return PALETTE[index % PALETTE.length];
  }

  class Renderer {
    constructor(canvas) {
      this.canvas = canvas;
      this.ctx = canvas.getContext('2d');
      this.background = document.createElement('canvas');
      this.trace = null;
      this.size = 0;
    }

    setTrace(trace) {
      this.trace = trace;
      this.size = 0;  // forces a new background
    }

    // Matches the canvas to its displayed size (crisp on high-density screens).
    // The canvas is the largest square its parent holds.
    fit() {
      const parent = this.canvas.parentElement;
      const style = getComputedStyle(parent);
      const side = Math.max(64, Math.floor(Math.min(
          parent.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight),
          parent.clientHeight - parseFloat(style.paddingTop) - parseFloat(style.paddingBottom))));
      const dpr = window.devicePixelRatio || 1;
      const size = Math.floor(side * dpr);
      if (size === this.size) return false;
      this.canvas.style.width = this.canvas.style.height = `${side}px`;
      this.size = this.canvas.width = this.canvas.height = size;
      const h = this.trace ? this.trace.header.arenaHalfM : 5;
      const margin = 0.03 * size;
      this.scale = (size - 2 * margin) / (2 * h);  // pixels per metre
      this.centre = size / 2;
      this.drawBackground();
      return true;
    }

    // World metres to canvas pixels.
    px(xm) { return this.centre + xm * this.scale; }
    py(ym) { return this.centre - ym * this.scale; }

    drawBackground() {
      const b = this.background;
      b.width = b.height = this.size;
      const g = b.getContext('2d');
      g.fillStyle = '#1d2126';
      g.fillRect(0, 0, this.size, this.size);
      if (!this.trace) return;
      const h = this.trace.header;
      const a = h.arenaHalfM, s = this.scale;
      g.fillStyle = '#f4f1ea';
      g.fillRect(this.px(-a), this.py(a), 2 * a * s, 2 * a * s);
      // A one-metre grid.
      g.strokeStyle = 'rgba(0,0,0,0.07)';
      g.lineWidth = 1;
      g.beginPath();
      for (let m = Math.ceil(-a); m <= a; ++m) {
        g.moveTo(this.px(m), this.py(-a)); g.lineTo(this.px(m), this.py(a));
        g.moveTo(this.px(-a), this.py(m)); g.lineTo(this.px(a), this.py(m));
      }
      g.stroke();
      g.strokeStyle = '#5b5f66';
      g.lineWidth = Math.max(2, 0.04 * s);
      g.strokeRect(this.px(-a), this.py(a), 2 * a * s, 2 * a * s);
      // The nest, and the glow of its light.
      const nx = this.px(h.nestX), ny = this.py(h.nestY), nr = h.nestRadiusM * s;
      const glow = g.createRadialGradient(nx, ny, 0, nx, ny, nr * 4);
      glow.addColorStop(0, 'rgba(255,230,120,0.55)');
      glow.addColorStop(1, 'rgba(255,230,120,0)');
      g.fillStyle = glow;
      g.beginPath(); g.arc(nx, ny, nr * 4, 0, 2 * Math.PI); g.fill();
      g.fillStyle = 'rgba(120,90,60,0.25)';
      g.strokeStyle = '#7a5c3a';
      g.lineWidth = Math.max(1.5, 0.015 * s);
      g.beginPath(); g.arc(nx, ny, nr, 0, 2 * Math.PI); g.fill(); g.stroke();
      g.fillStyle = '#ffd23f';
      g.beginPath(); g.arc(nx, ny, Math.max(2.5, 0.04 * s), 0, 2 * Math.PI); g.fill();
    }

    // view: {tick, sample, next, frac, trails, trailSeconds, pheromones}
    draw(view) {
      this.fit();
      const c = this.ctx;
      c.drawImage(this.background, 0, 0);
      if (!this.trace) return;
      if (view.pheromones) this.drawPheromones(view.tick);
      this.drawSeeds(view.tick);
      if (view.trails) this.drawTrails(view);
      this.drawRobots(view);
    }

    drawPheromones(tick) {
      const t = this.trace, ph = t.pheromones, h = t.header;
      const hi = ForageTrace.countAtMost(ph.laid, tick), lo = ForageTrace.countAtMost(ph.expired, tick);
      if (hi <= lo) return;
      const c = this.ctx, r = Math.max(1.2, 0.02 * this.scale);
      const decayPerTick = h.pheromoneDecayPerS / h.ticksPerSecond;
      const bands = Array.from({length: ALPHA_BANDS}, () => new Path2D());
      for (let k = lo; k < hi; ++k) {
        const w = Math.exp(-decayPerTick * (tick - ph.birth[k]));
        const band = Math.min(ALPHA_BANDS - 1, Math.floor(w * ALPHA_BANDS));
        // Squares: thousands of markers a frame, and at this size they look round anyway.
        bands[band].rect(this.px(ph.x[k] / 1000) - r, this.py(ph.y[k] / 1000) - r, 2 * r, 2 * r);
      }
      for (let b = 0; b < ALPHA_BANDS; ++b) {
        c.fillStyle = `rgba(${PHEROMONE},${(0.15 + 0.75 * (b + 1) / ALPHA_BANDS).toFixed(3)})`;
        c.fill(bands[b]);
      }
    }

    drawSeeds(tick) {
      const t = this.trace, c = this.ctx, seeds = t.header.seeds;
      const r = Math.max(1.5, t.header.seedRadiusM * this.scale);
      const onGround = new Path2D(), collected = new Path2D();
      for (let s = 0; s < t.seedCount; ++s) {
        const x = this.px(seeds[2 * s] / 1000), y = this.py(seeds[2 * s + 1] / 1000);
        const path = t.pickupTick[s] > tick ? onGround : collected;
        path.moveTo(x + r, y);
        path.arc(x, y, r, 0, 2 * Math.PI);
      }
      // Where a seed was picked up stays visible as a faint ring.
      c.strokeStyle = 'rgba(160,120,40,0.35)';
      c.lineWidth = 1;
      c.stroke(collected);
      c.fillStyle = SEED;
      c.fill(onGround);
    }

    // Each robot's recent path, fading with age, in bands of equal opacity.
    drawTrails(view) {
      const t = this.trace, n = t.robots, c = this.ctx, pose = t.pose;
      const span = Math.max(1, Math.round(view.trailSeconds * t.header.ticksPerSecond / t.header.sampleEvery));
      const first = Math.max(0, view.sample - span);
      if (view.sample <= first) return;
      c.lineWidth = Math.max(1, 0.012 * this.scale);
      c.lineJoin = 'round';
      const perBand = Math.max(1, Math.ceil((view.sample - first) / ALPHA_BANDS));
      for (let start = first; start < view.sample; start += perBand) {
        const end = Math.min(view.sample, start + perBand);
        const age = (view.sample - end) / span;
        c.strokeStyle = `rgba(60,90,140,${(0.55 * (1 - age)).toFixed(3)})`;
        c.beginPath();
        for (let r = 0; r < n; ++r) {
          for (let k = start; k <= end; ++k) {
            const i = (k * n + r) * 3;
            const x = this.px(pose[i] / 1000), y = this.py(pose[i + 1] / 1000);
            if (k === start) c.moveTo(x, y); else c.lineTo(x, y);
          }
        }
        c.stroke();
      }
    }

    drawRobots(view) {
      const t = this.trace, n = t.robots, c = this.ctx, pose = t.pose;
      const rr = Math.max(3, t.header.robotRadiusM * this.scale);
      const sr = Math.max(1.5, t.header.seedRadiusM * this.scale * 0.8);
      const a = view.sample, b = view.next, f = view.frac;
      c.lineWidth = Math.max(1, 0.01 * this.scale);
      for (let r = 0; r < n; ++r) {
        const i = (a * n + r) * 3, j = (b * n + r) * 3;
        // Between two samples the robot glides: smooth motion at any playback speed.
        const xm = (pose[i] + f * (pose[j] - pose[i])) / 1000;
        const ym = (pose[i + 1] + f * (pose[j + 1] - pose[i + 1])) / 1000;
        let dh = pose[j + 2] - pose[i + 2];
        if (dh > 3142) dh -= 6283; else if (dh < -3142) dh += 6283;
        const heading = (pose[i + 2] + f * dh) / 1000;
        const x = this.px(xm), y = this.py(ym);
        c.fillStyle = stateColour(t, t.state[a * n + r]);
        c.strokeStyle = '#1b1b1b';
        c.beginPath(); c.arc(x, y, rr, 0, 2 * Math.PI); c.fill(); c.stroke();
        const hx = Math.cos(heading), hy = -Math.sin(heading);
        c.strokeStyle = '#ffffff';
        c.beginPath(); c.moveTo(x, y); c.lineTo(x + hx * rr, y + hy * rr); c.stroke();
        if (t.carrying[a * n + r]) {
          c.fillStyle = SEED;
          c.strokeStyle = '#1b1b1b';
          c.beginPath(); c.arc(x + hx * rr * 0.55, y + hy * rr * 0.55, sr, 0, 2 * Math.PI);
          c.fill(); c.stroke();
        }
      }
    }

    // The robot under canvas point (cx, cy) in CSS pixels, or -1.
    robotAt(view, cx, cy) {
      if (!this.trace) return -1;
      const t = this.trace, n = t.robots, dpr = this.size / this.canvas.getBoundingClientRect().width;
      const x = cx * dpr, y = cy * dpr;
      const reach = Math.max(6, t.header.robotRadiusM * this.scale * 1.5);
      let best = -1, bestD = reach * reach;
      for (let r = 0; r < n; ++r) {
        const i = (view.sample * n + r) * 3;
        const dx = this.px(t.pose[i] / 1000) - x, dy = this.py(t.pose[i + 1] / 1000) - y;
        if (dx * dx + dy * dy <= bestD) { best = r; bestD = dx * dx + dy * dy; }
      }
      return best;
    }
  }

  return {Renderer, stateColour};
})();
