// The replay viewer in a real browser (Debian's chromium, driven by playwright-core): it loads
// a trace from `forage view`, plays and scrubs it, and its counters must agree with the trace;
// the canvas must be drawn; a screenshot is saved. Also: the server's answers, the file picker,
// a malformed trace, and that the page asks for nothing beyond 127.0.0.1.
//
// Usage: node viewer.test.mjs FORAGE_BINARY OUT_DIR [CHROMIUM]
import assert from 'node:assert/strict';
import {spawn, execFileSync} from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import {fileURLToPath, pathToFileURL} from 'node:url';
import zlib from 'node:zlib';
import {chromium} from 'playwright-core';

const [forage, outDir, chromiumPath = '/usr/bin/chromium'] = process.argv.slice(2);
if (!forage || !outDir) {
  console.error('usage: node viewer.test.mjs FORAGE_BINARY OUT_DIR [CHROMIUM]');
  process.exit(2);
}
const viewerDir = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../viewer');
fs.mkdirSync(outDir, {recursive: true});

let failures = 0;
async function check(name, fn) {
  try {
    await fn();
    console.log(`ok   ${name}`);
  } catch (e) {
    ++failures;
    console.log(`FAIL ${name}\n     ${String(e.stack || e).split('\n').join('\n     ')}`);
  }
}

// --- The trace, recorded and read independently of the viewer -------------------------------
function record(file, extra = []) {
  execFileSync(forage, ['run', '-a', 'random', '-d', 'clustered', '-n', '30', '--duration', '240',
                        '-s', '5', '--trace', file, ...extra], {stdio: ['ignore', 'ignore', 'inherit']});
}
function readTrace(file) {
  let bytes = fs.readFileSync(file);
  if (bytes[0] === 0x1f && bytes[1] === 0x8b) bytes = zlib.gunzipSync(bytes);
  const records = bytes.toString('utf8').trim().split('\n').map((l) => JSON.parse(l));
  const deliveries = records.filter((r) => r.type === 'delivery').map((r) => r.tick);
  const pickups = records.filter((r) => r.type === 'pickup').map((r) => r.tick);
  return {header: records[0], end: records.at(-1), deliveries, pickups};
}
const gzTrace = path.join(outDir, 'viewer-test.jsonl.gz');
const plainTrace = path.join(outDir, 'viewer-test-every4.jsonl');
record(gzTrace);
record(plainTrace, ['--trace-every', '4']);
const expected = readTrace(gzTrace);
const tps = expected.header.ticks_per_second;
const seeds = expected.header.seeds.length / 2;
assert.ok(expected.deliveries.length >= 3, 'the test trace needs a few deliveries');

function countersAt(tick) {
  const delivered = expected.deliveries.filter((t) => t <= tick).length;
  const pickedUp = expected.pickups.filter((t) => t <= tick).length;
  const seconds = tick / tps, m = Math.floor(seconds / 60);
  return {
    tick: String(tick),
    time: `${m}:${(seconds - 60 * m).toFixed(1).padStart(4, '0')}`,
    collected: String(delivered),
    seeds: String(seeds),
    percent: ((100 * delivered) / seeds).toFixed(1),
    pickups: String(pickedUp),
    carried: String(pickedUp - delivered),
  };
}

// --- forage view ------------------------------------------------------------------------------
function startServer(trace) {
  const child = spawn(forage, ['view', trace, '--port', '0'], {stdio: ['ignore', 'pipe', 'inherit']});
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/open (http:\/\/127\.0\.0\.1:\d+\/\?trace=\S+)/);
      if (m) resolve({child, url: m[1]});
    });
    child.on('exit', (code) => reject(new Error(`forage view exited (${code}): ${out}`)));
    setTimeout(() => reject(new Error(`forage view printed no URL: ${out}`)), 15000);
  });
}
// A raw request: the path is sent exactly as given (no URL normalisation).
function request(url, rawPath, method = 'GET') {
  const {hostname, port} = new URL(url);
  return new Promise((resolve, reject) => {
    const req = http.request({hostname, port, path: rawPath, method}, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({status: res.statusCode, type: res.headers['content-type'],
                                   body: Buffer.concat(chunks)}));
    });
    req.on('error', reject);
    req.end();
  });
}

const {child: server, url} = await startServer(gzTrace);
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'forage-chromium-'));
let context;
try {
  await check('forage view serves the viewer, the trace, and nothing else', async () => {
    const traceName = new URL(url).searchParams.get('trace');
    const page = await request(url, '/');
    assert.equal(page.status, 200);
    assert.equal(page.type, 'text/html; charset=utf-8');
    assert.equal((await request(url, '/main.js')).type, 'text/javascript; charset=utf-8');
    assert.equal((await request(url, '/viewer.css')).type, 'text/css; charset=utf-8');
    const trace = await request(url, `/${traceName}`);
    assert.equal(trace.status, 200);
    assert.equal(trace.type, 'application/gzip');
    assert.deepEqual(trace.body, fs.readFileSync(gzTrace));
    for (const bad of ['/../CMakeLists.txt', '/%2e%2e/CMakeLists.txt', '/..%2fCMakeLists.txt',
                       '/../../etc/passwd', '/.hidden', '/nonexistent.js', '//etc/passwd']) {
      assert.equal((await request(url, bad)).status, 404, bad);
    }
    assert.equal((await request(url, '/', 'POST')).status, 405);
    assert.equal((await request(url, '/', 'HEAD')).status, 200);
  });

  context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: {width: 1280, height: 860},
  });
  const page = context.pages()[0] || await context.newPage();
  const problems = [], foreign = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  // No network: anything not from the local server or the page itself is refused and noted.
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u.startsWith('http://127.0.0.1:') || u.startsWith('file:') || u.startsWith('data:') ||
        u.startsWith('blob:')) {
      return route.continue();
    }
    foreign.push(u);
    return route.abort();
  });

  const counters = () => page.evaluate(() => Object.fromEntries(
      ['tick', 'time', 'collected', 'seeds', 'percent', 'pickups', 'carried'].map(
          (id) => [id, document.getElementById(id).textContent])));
  const scrubTo = (tick) => page.$eval('#scrubber', (el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', {bubbles: true}));
  }, tick);
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  // Waits for this file's error, not for the "Loading <file>…" shown while it is read.
  const loadFailed = (file) => page.waitForFunction((f) => document.body.dataset.loaded === 'error' &&
      document.getElementById('message').textContent.includes(f), file);

  await check('the trace loads from ?trace=URL', async () => {
    await page.goto(url);
    await page.waitForSelector('body[data-loaded="true"]', {timeout: 20000});
    await settle();
    assert.deepEqual(await counters(), countersAt(0));
    assert.match(await page.textContent('#title'), /random, clustered, 30 robots/);
  });

  await check('playing advances the clock and the counters follow the trace', async () => {
    await page.selectOption('#speed', '32');  // 512 ticks a second: 3840 ticks last 7.5 s
    await page.click('#play');
    await page.waitForTimeout(500);
    const fps = await page.evaluate(() => new Promise((resolve) => {
      let frames = 0;
      const start = performance.now();
      const count = (now) => (now - start < 1000 ? (++frames, requestAnimationFrame(count)) : resolve(frames));
      requestAnimationFrame(count);
    }));
    console.log(`     ${fps} frames in one second while playing 30 robots`);
    await page.click('#play');  // pause
    await settle();
    const c = await counters();
    const tick = Number(c.tick);
    assert.ok(tick > 0 && tick < expected.end.tick, `tick ${tick} after playing`);
    assert.deepEqual(c, countersAt(tick));
    assert.equal(await page.evaluate(() => window.forageViewer.playing), false);
    assert.ok(fps >= 20, `only ${fps} frames per second`);
  });

  await check('scrubbing to deliveries and to the end shows the trace\'s totals', async () => {
    for (const tick of [expected.deliveries[0], expected.deliveries[0] - 1, expected.deliveries[2],
                        Math.floor(expected.end.tick / 2), expected.end.tick]) {
      await scrubTo(tick);
      await settle();
      assert.deepEqual(await counters(), countersAt(tick), `at tick ${tick}`);
    }
    const c = await counters();
    assert.equal(c.collected, String(expected.end.result.deliveries));
    assert.equal(c.percent, expected.end.result.percent_collected.toFixed(1));
  });

  await check('step by tick', async () => {
    const t0 = expected.deliveries[1];
    await scrubTo(t0);
    await page.click('#forward');
    await page.click('#forward');
    await page.click('#back');
    await settle();
    assert.deepEqual(await counters(), countersAt(t0 + 1));
    await page.keyboard.press('ArrowLeft');
    await settle();
    assert.deepEqual(await counters(), countersAt(t0));
  });

  await check('the canvas is drawn: arena, seeds, robots', async () => {
    await scrubTo(Math.floor(expected.end.tick / 2));
    await settle();
    const stats = await page.$eval('#arena', (canvas) => {
      const {data} = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      const colours = new Set();
      let floor = 0, seed = 0, robot = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
        colours.add((r << 16) | (g << 8) | b);
        if (r === 0xf4 && g === 0xf1 && b === 0xea) ++floor;
        if (r === 0xe0 && g === 0xa0 && b === 0x20) ++seed;
        if ((r === 0x2f && g === 0x7f && b === 0xc1) || (r === 0xe4 && g === 0x57 && b === 0x2e)) ++robot;
      }
      return {pixels: data.length / 4, colours: colours.size, floor, seed, robot};
    });
    assert.ok(stats.floor > stats.pixels * 0.5, `floor ${JSON.stringify(stats)}`);
    assert.ok(stats.seed > 200, `seeds ${JSON.stringify(stats)}`);
    assert.ok(stats.robot > 200, `robots ${JSON.stringify(stats)}`);
    assert.ok(stats.colours > 50, `colours ${JSON.stringify(stats)}`);
    const shot = path.join(outDir, 'viewer-screenshot.png');
    await page.screenshot({path: shot});
    console.log(`     screenshot: ${shot}`);
  });

  await check('the file picker opens a plain trace sampled every 4 ticks', async () => {
    await page.setInputFiles('#file', plainTrace);
    await page.waitForFunction(() => document.getElementById('title').textContent.includes('every4'));
    await page.waitForSelector('body[data-loaded="true"]');
    await scrubTo(expected.end.tick);
    await settle();
    assert.deepEqual(await counters(), countersAt(expected.end.tick));
    assert.equal(await page.evaluate(() => window.forageViewer.trace.header.sampleEvery), 4);
  });

  await check('a malformed trace is a clear error naming the line', async () => {
    const lines = fs.readFileSync(plainTrace, 'utf8').split('\n');
    const cut = path.join(outDir, 'viewer-test-truncated.jsonl');
    fs.writeFileSync(cut, lines.slice(0, 50).join('\n') + '\n');
    await page.setInputFiles('#file', cut);
    await loadFailed('viewer-test-truncated.jsonl');
    assert.match(await page.textContent('#message'), /viewer-test-truncated\.jsonl: truncated after line 50: no "end" record/);
    const bad = path.join(outDir, 'viewer-test-bad.jsonl');
    fs.writeFileSync(bad, [lines[0], '{"type":"sample","tick":"zero"}', ''].join('\n'));
    await page.setInputFiles('#file', bad);
    await loadFailed('viewer-test-bad.jsonl');
    assert.match(await page.textContent('#message'), /viewer-test-bad\.jsonl: line 2: "tick": expected an integer/);
  });

  await check('the page works from file:// too (gzip through the file picker)', async () => {
    await page.goto(pathToFileURL(path.join(viewerDir, 'index.html')).href);
    await page.setInputFiles('#file', gzTrace);
    await page.waitForSelector('body[data-loaded="true"]');
    await scrubTo(expected.deliveries[1]);
    await settle();
    assert.deepEqual(await counters(), countersAt(expected.deliveries[1]));
  });

  await check('no errors in the page and no requests beyond 127.0.0.1', async () => {
    assert.deepEqual(problems, []);
    assert.deepEqual(foreign, []);
  });
} finally {
  if (context) await context.close();
  server.kill('SIGINT');
  fs.rmSync(profile, {recursive: true, force: true});
}
console.log(failures ? `${failures} check(s) failed` : 'all viewer checks passed');
process.exit(failures ? 1 : 0);
