'use strict';
// Reads a forage trace (docs/trace-format.md) into flat typed arrays, so that drawing any tick
// is a few array look-ups: poses per sample, a pickup and delivery tick per seed, and per
// pheromone its position, birth and expiry. Malformed files throw a TraceError naming the line.
const ForageTrace = (() => {
  class TraceError extends Error {}

  const NONE = 0x7fffffff;  // "never" for pickup, delivery and expiry ticks
  const NO_STATE = 255;

  function isGzip(bytes) {
    return bytes.length >= 2 && bytes[0] === 0x1f && bytes[1] === 0x8b;
  }

  // The file's text: gzip is recognised by its magic bytes, whatever the file is called.
  async function textOf(bytes, name) {
    try {
      if (isGzip(bytes)) {
        const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
        return await new Response(stream).text();
      }
      return new TextDecoder('utf-8', {fatal: true}).decode(bytes);
    } catch (e) {
      throw new TraceError(`${name}: ${isGzip(bytes) ? 'corrupt or truncated gzip data'
                                                     : 'not UTF-8 text (not a forage trace?)'}`);
    }
  }

  // Typed field access for one record; errors name the file and line.
  function checker(name, lineNo, obj) {
    const fail = (msg) => { throw new TraceError(`${name}: line ${lineNo}: ${msg}`); };
    const get = (key) => {
      if (!(key in obj)) fail(`missing "${key}"`);
      return obj[key];
    };
    const int = (key, lo, hi) => {
      const v = get(key);
      if (!Number.isInteger(v)) fail(`"${key}": expected an integer`);
      if (v < lo || v > hi) fail(`"${key}": ${v} is outside [${lo}, ${hi}]`);
      return v;
    };
    const num = (key) => {
      const v = get(key);
      if (typeof v !== 'number' || !Number.isFinite(v)) fail(`"${key}": expected a number`);
      return v;
    };
    const str = (key) => {
      const v = get(key);
      if (typeof v !== 'string') fail(`"${key}": expected a string`);
      return v;
    };
    const ints = (key, length) => {
      const v = get(key);
      if (!Array.isArray(v)) fail(`"${key}": expected an array`);
      if (length !== undefined && v.length !== length) {
        fail(`"${key}": expected ${length} values, got ${v.length}`);
      }
      for (const x of v) if (!Number.isInteger(x)) fail(`"${key}": expected integers`);
      return v;
    };
    return {fail, get, int, num, str, ints, has: (key) => key in obj};
  }

  function readHeader(c) {
    if (!c.has('format') || c.get('format') !== 'forage-trace') {
      c.fail('not a forage trace (expected "format": "forage-trace" in the first line)');
    }
    const version = c.int('version', 0, 1e9);
    if (version !== 1) c.fail(`trace format version ${version} is not supported (this viewer reads 1)`);
    const h = {
      algorithm: c.str('algorithm'),
      distribution: c.str('distribution'),
      physics: c.str('physics'),
      robots: c.int('robots', 1, 1e6),
      trialSeed: c.str('trial_seed'),
      ticksPerSecond: c.int('ticks_per_second', 1, 1e5),
      sampleEvery: c.int('sample_every', 1, 1e6),
      durationS: c.num('duration_s'),
      arenaHalfM: c.num('arena_half_m'),
      lightHeightM: c.num('light_height_m'),
      robotRadiusM: c.num('robot_radius_m'),
      seedRadiusM: c.num('seed_radius_m'),
      pheromoneDecayPerS: c.num('pheromone_decay_per_s'),
      pheromoneMinWeight: c.num('pheromone_min_weight'),
    };
    const nest = c.get('nest');
    if (typeof nest !== 'object' || nest === null) c.fail('"nest": expected an object');
    h.nestRadiusM = nest.radius_m;
    h.nestX = nest.x_m;
    h.nestY = nest.y_m;
    if (![h.nestRadiusM, h.nestX, h.nestY].every(Number.isFinite)) c.fail('"nest": expected numbers');
    const seeds = c.ints('seeds');
    if (seeds.length % 2) c.fail('"seeds": expected x, y pairs');
    h.seeds = Int32Array.from(seeds);
    return h;
  }

  // A growable Int32Array (pheromones: their number is not known in advance).
  class IntColumn {
    constructor() { this.data = new Int32Array(1024); this.length = 0; }
    push(v) {
      if (this.length === this.data.length) {
        const bigger = new Int32Array(this.data.length * 2);
        bigger.set(this.data);
        this.data = bigger;
      }
      this.data[this.length++] = v;
    }
    done() { return this.data.subarray(0, this.length); }
  }

  function parse(text, name) {
    const lines = text.split('\n');
    if (lines.length && lines[lines.length - 1] === '') lines.pop();
    else if (lines.length) {
      throw new TraceError(`${name}: line ${lines.length}: truncated (the file ends in the middle of a line)`);
    }
    if (!lines.length) throw new TraceError(`${name}: empty file (not a forage trace)`);
    const records = (i) => {
      let obj;
      try {
        obj = JSON.parse(lines[i]);
      } catch (e) {
        throw new TraceError(`${name}: line ${i + 1}: not JSON${i === 0 ? ' (not a forage trace?)' : ''}`);
      }
      if (typeof obj !== 'object' || obj === null || Array.isArray(obj)) {
        throw new TraceError(`${name}: line ${i + 1}: expected a JSON object`);
      }
      return [obj, checker(name, i + 1, obj)];
    };
    const header = readHeader(records(0)[1]);
    const n = header.robots;
    const seedCount = header.seeds.length / 2;
    const capacity = lines.length;  // an upper bound on the number of samples
    const sampleTicks = new Int32Array(capacity);
    const pose = new Int32Array(capacity * n * 3);
    const carrying = new Uint8Array(capacity * n);
    const state = new Uint8Array(capacity * n).fill(NO_STATE);
    const states = [];
    const pickupTick = new Int32Array(seedCount).fill(NONE);
    const deliveryTick = new Int32Array(seedCount).fill(NONE);
    const carrier = new Int32Array(seedCount).fill(-1);
    const deliveries = [], pickups = [];
    const ph = {x: new IntColumn(), y: new IntColumn(), birth: new IntColumn(),
                laid: new IntColumn(), expired: new IntColumn()};
    let serialBase = -1;  // serial of the first pheromone in the columns
    let samples = 0, lastTick = 0, result = null;
    let currentCarrying = null, currentState = null;

    for (let i = 1; i < lines.length; ++i) {
      const [obj, c] = records(i);
      if (result) c.fail('a record after the "end" record');
      const type = c.str('type');
      if (type === 'state') {
        if (c.int('index', 0, 254) !== states.length) c.fail('state index out of order');
        states.push(c.str('name'));
        continue;
      }
      const tick = c.int('tick', 0, NONE - 1);
      if (tick < lastTick) c.fail(`tick ${tick} comes after tick ${lastTick}`);
      lastTick = tick;
      if (type === 'sample') {
        if (samples && sampleTicks[samples - 1] === tick) c.fail(`a second sample at tick ${tick}`);
        sampleTicks[samples] = tick;
        pose.set(c.ints('pose', 3 * n), samples * n * 3);
        if (c.has('carrying')) currentCarrying = c.ints('carrying', n);
        if (!currentCarrying) c.fail('missing "carrying" (required in the first sample)');
        carrying.set(currentCarrying, samples * n);
        if (c.has('state')) {
          currentState = c.ints('state', n);
          for (const s of currentState) if (s < 0 || s >= states.length) c.fail(`unknown state ${s}`);
        }
        if (currentState) state.set(currentState, samples * n);
        ++samples;
      } else if (type === 'pickup' || type === 'delivery') {
        const robot = c.int('robot', 0, n - 1), seed = c.int('seed', 0, seedCount - 1);
        if (type === 'pickup') {
          if (pickupTick[seed] !== NONE) c.fail(`seed ${seed} is picked up twice`);
          pickupTick[seed] = tick;
          carrier[seed] = robot;
          pickups.push(tick);
        } else {
          if (carrier[seed] !== robot || deliveryTick[seed] !== NONE) {
            c.fail(`robot ${robot} delivers seed ${seed} it does not carry`);
          }
          deliveryTick[seed] = tick;
          deliveries.push(tick);
        }
      } else if (type === 'laid') {
        const first = c.int('first_serial', 0, Number.MAX_SAFE_INTEGER);
        const birth = c.int('birth_tick', 0, tick);
        const xy = c.ints('xy');
        if (!xy.length || xy.length % 2) c.fail('"xy": expected x, y pairs');
        if (serialBase < 0) serialBase = first;
        // Serials skipped (markers that lived under a tick) get an entry that is never live.
        while (serialBase + ph.x.length < first) {
          ph.x.push(0); ph.y.push(0); ph.birth.push(birth); ph.laid.push(tick); ph.expired.push(tick);
        }
        if (serialBase + ph.x.length !== first) c.fail(`pheromone serial ${first} was already laid`);
        for (let k = 0; k < xy.length; k += 2) {
          ph.x.push(xy[k]); ph.y.push(xy[k + 1]); ph.birth.push(birth); ph.laid.push(tick);
          ph.expired.push(NONE);
        }
      } else if (type === 'expired') {
        const first = c.int('first_serial', 0, Number.MAX_SAFE_INTEGER);
        const count = c.int('count', 1, Number.MAX_SAFE_INTEGER);
        const expired = ph.expired.data;
        for (let s = Math.max(first, serialBase); s < first + count; ++s) {
          const k = s - serialBase;
          if (k >= ph.x.length) c.fail(`pheromone ${s} expires but was never laid`);
          if (expired[k] === NONE) expired[k] = tick;
        }
      } else if (type === 'second') {
        c.int('pickups', 0, NONE);
        if (c.int('deliveries', 0, NONE) !== deliveries.length) {
          c.fail('per-second totals disagree with the delivery records');
        }
      } else if (type === 'end') {
        const r = c.get('result');
        if (typeof r !== 'object' || r === null) c.fail('"result": expected an object');
        if (r.deliveries !== deliveries.length || r.pickups !== pickups.length) {
          c.fail('the result disagrees with the pickup and delivery records');
        }
        result = r;
      } else {
        c.fail(`unknown record type "${type}"`);
      }
    }
    if (!result) {
      throw new TraceError(`${name}: truncated after line ${lines.length}: no "end" record (the run did not finish?)`);
    }
    if (!samples) throw new TraceError(`${name}: no samples`);
    return {
      name, header, states, result,
      robots: n, seedCount, samples, lastTick,
      sampleTicks: sampleTicks.subarray(0, samples),
      pose: pose.subarray(0, samples * n * 3),
      carrying: carrying.subarray(0, samples * n),
      state: state.subarray(0, samples * n),
      pickupTick, deliveryTick, carrier,
      pickups: Int32Array.from(pickups), deliveries: Int32Array.from(deliveries),
      pheromones: {x: ph.x.done(), y: ph.y.done(), birth: ph.birth.done(), laid: ph.laid.done(),
                   expired: ph.expired.done()},
    };
  }

  // Number of entries of the sorted array `a` that are <= v.
  function countAtMost(a, v) {
    let lo = 0, hi = a.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (a[mid] <= v) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  // What the counters show at `tick`.
  function totalsAt(trace, tick) {
    const delivered = countAtMost(trace.deliveries, tick);
    const pickedUp = countAtMost(trace.pickups, tick);
    const ph = trace.pheromones;
    let live = 0;
    // Markers are laid and expire in serial order: the live ones are a contiguous range.
    const hi = countAtMost(ph.laid, tick), lo = countAtMost(ph.expired, tick);
    live = Math.max(0, hi - lo);
    return {
      delivered, pickedUp, carried: pickedUp - delivered, pheromones: live,
      percent: trace.seedCount ? (100 * delivered) / trace.seedCount : 0,
      fitness: pickedUp + 2 * delivered,
    };
  }

  async function load(bytes, name) {
    return parse(await textOf(bytes, name), name);
  }

  return {load, parse, totalsAt, countAtMost, TraceError, NONE, NO_STATE};
})();
