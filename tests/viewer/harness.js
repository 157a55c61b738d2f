// What the browser tests share: arguments, running rubicon, launching Debian's Chromium with
// software WebGL through playwright-core, named checks with a closing "N passed, M failed" line,
// and a reader of replay files (docs/replay-format.md) to check the pages against.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync, spawnSync } = require('child_process');
const { createRequire } = require('module');

// --name value pairs.
function parseArguments(argv, required) {
  const options = {};
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith('--') || i + 1 >= argv.length) throw new Error(`bad argument '${argv[i]}'`);
    options[argv[i].slice(2)] = argv[i + 1];
  }
  for (const name of required) if (!options[name]) throw new Error(`missing --${name}`);
  return options;
}

// require() from the node_modules `npm ci` made in the build folder (render/CMakeLists.txt).
function packages(nodeModules) {
  const req = createRequire(path.join(path.resolve(nodeModules), 'noop.js'));
  return (name) => {
    try {
      return req(name);
    } catch (error) {
      throw new Error(`cannot load the npm package '${name}' from ${nodeModules} (the build runs npm ci there): ${error.message}`);
    }
  };
}

function temporaryFolder(name) {
  return fs.mkdtempSync(path.join(os.tmpdir(), `rubicon-${name}-`));
}

// Runs rubicon; returns its exit status and output. `expect` is the status it must exit with.
function rubicon(binary, args, expect = 0) {
  const r = spawnSync(binary, args, { encoding: 'utf8', timeout: 300000 });
  if (r.error) throw r.error;
  if (r.status !== expect) throw new Error(`rubicon ${args.join(' ')} exited ${r.status}, expected ${expect}:\n${r.stdout}${r.stderr}`);
  return r;
}

const chromiumArguments = [
  '--no-sandbox',                   // CI runs as root
  '--use-angle=swiftshader',        // software WebGL: no GPU, no X server
  '--enable-unsafe-swiftshader',    // (Chromium 137 on asks for this before it falls back to it)
  '--ignore-gpu-blocklist',
  '--disable-gpu-vsync',
  '--font-render-hinting=none',
];

async function launchChromium(require_) {
  const executablePath = process.env.RUBICON_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(executablePath))
    throw new Error(`no Chromium at ${executablePath}: .ci/setup installs Debian's chromium package (or set RUBICON_CHROMIUM)`);
  const { chromium } = require_('playwright-core');
  return chromium.launch({ executablePath, args: chromiumArguments, headless: true, timeout: 120000 });
}

// Named checks: each prints "ok" or "not ok" with why; finish() prints the totals and sets the
// exit status.
class Checks {
  constructor() { this.passed = 0; this.failed = 0; this.started = Date.now(); }
  async check(name, body) {
    const t0 = Date.now();
    try {
      await body();
      ++this.passed;
      console.log(`ok - ${name} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    } catch (error) {
      ++this.failed;
      console.log(`not ok - ${name}\n  ${String(error && error.stack ? error.stack : error).split('\n').join('\n  ')}`);
    }
  }
  finish() {
    console.log(`${this.passed} passed, ${this.failed} failed (${((Date.now() - this.started) / 1000).toFixed(1)} s)`);
    process.exitCode = this.failed ? 1 : 0;
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}
function near(actual, expected, tolerance, what) {
  const a = Array.isArray(actual) ? actual : [actual];
  const e = Array.isArray(expected) ? expected : [expected];
  const far = a.some((v, i) => !(Math.abs(v - e[i]) <= tolerance));
  if (far) throw new Error(`${what}: ${JSON.stringify(actual)}, expected ${JSON.stringify(expected)} within ${tolerance}`);
}

// A replay file's header and frames (the Python sketch of docs/replay-format.md, in JavaScript).
function readReplay(file) {
  const b = fs.readFileSync(file);
  assert(b.toString('latin1', 0, 14) === 'RUBICON-REPLAY' && b.readUInt32LE(16) === 2, `${file} is not a rubicon replay of version 2`);
  const length = b.readUInt32LE(20);
  const header = JSON.parse(b.toString('utf8', 24, 24 + length));
  const frames = [];
  let at = 24 + length;
  while (b[at] === 1) {
    const time = b.readDoubleLE(at + 1);
    let n = b.readUInt32LE(at + 9);
    at += 13;
    const poses = [];
    for (let i = 0; i < n; ++i, at += 32) {
      const f = (k) => b.readFloatLE(at + 4 + 4 * k);
      poses.push({ body: b.readUInt32LE(at), p: [f(0), f(1), f(2)], q: [f(3), f(4), f(5), f(6)] });
    }
    n = b.readUInt32LE(at);
    at += 4 + 28 * n;
    n = b.readUInt32LE(at);
    const events = [];
    for (let i = 0; i < n; ++i) events.push({ kind: b[at + 4 + 9 * i], task: b.readUInt32LE(at + 5 + 9 * i), body: b.readUInt32LE(at + 9 + 9 * i) });
    at += 4 + 9 * n;
    frames.push({ time, poses, events });
  }
  // The end record: its type, then the run id (16 bytes).
  assert(b[at] === 0 && at + 17 === b.length, `${file}: no end record`);
  return { header, frames, runId: b.toString('hex', at + 1, at + 17) };
}

// Every pose a body was given, in time order.
function posesOf(replay, name) {
  const body = replay.header.bodies.findIndex((b) => b.name === name);
  assert(body >= 0, `the replay has no body '${name}'`);
  const out = [];
  for (const f of replay.frames) for (const p of f.poses) if (p.body === body) out.push({ time: f.time, p: p.p, q: p.q });
  return out;
}

// ---- the viewer page -------------------------------------------------------------------------

const timeout = 60000;  // generous: a 2-core CI machine drawing in software

async function openViewer(browser, folder) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  page.setDefaultTimeout(timeout);
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') page.errors.push(m.text()); });
  await page.goto(`file://${path.join(folder, 'viewer', 'index.html')}`);
  await page.waitForFunction(() => window.rubiconViewer && (window.rubiconViewer.ready || window.rubiconViewer.error), null, { timeout });
  const error = await page.evaluate(() => window.rubiconViewer.error);
  if (error) throw new Error(`the viewer did not start: ${error}`);
  return page;
}

// Waits until the page has drawn `count` more frames (the page draws only when something changed,
// so this waits on animation frames instead).
const animationFrames = (page, count = 3) =>
  page.evaluate((n) => new Promise((resolve) => {
    const step = (k) => (k === 0 ? resolve() : requestAnimationFrame(() => step(k - 1)));
    step(n);
  }), count);

// Compares two PNGs (base64) in the page: the share of pixels that differ by more than
// `threshold` in a channel, and the mean difference.
function comparePictures(page, actual, expected, threshold = 48) {
  return page.evaluate(async ({ actual, expected, threshold }) => {
    const pixels = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, img.width, img.height);
    };
    const a = await pixels(actual), e = await pixels(expected);
    if (a.width !== e.width || a.height !== e.height) return { size: `${a.width}x${a.height} against ${e.width}x${e.height}` };
    let differing = 0, sum = 0;
    for (let i = 0; i < a.data.length; i += 4) {
      let most = 0;
      for (let c = 0; c < 3; ++c) {
        const d = Math.abs(a.data[i + c] - e.data[i + c]);
        sum += d;
        most = Math.max(most, d);
      }
      if (most > threshold) ++differing;
    }
    const n = a.width * a.height;
    return { differing: differing / n, mean: sum / (3 * n) };
  }, { actual: actual.toString('base64'), expected: expected.toString('base64'), threshold });
}

// The RGB of a PNG (a Buffer) at points ([x, y], clamped into the picture), decoded in the page.
function pixelsAt(page, png, points) {
  return page.evaluate(async ({ b64, points }) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height);
    return points.map(([x, y]) => {
      const i = 4 * (Math.min(Math.max(Math.round(y), 0), d.height - 1) * d.width + Math.min(Math.max(Math.round(x), 0), d.width - 1));
      return [d.data[i], d.data[i + 1], d.data[i + 2]];
    });
  }, { b64: png.toString('base64'), points });
}

// Runs a test script's main, counts an error it throws as a failed check, prints the summary, and
// keeps the work folder only when something failed (to look at its runs and pictures).
function runChecks(main, checks, work) {
  return main()
    .catch((error) => {
      console.log(`not ok - the browser tests could not run\n  ${String(error.stack || error)}`);
      ++checks.failed;
    })
    .finally(() => {
      checks.finish();
      if (!checks.failed) fs.rmSync(work, { recursive: true, force: true });
      else console.log(`(the runs and pictures are kept in ${work})`);
    });
}

module.exports = { runChecks, timeout, openViewer, animationFrames, comparePictures, pixelsAt, parseArguments, packages, temporaryFolder, rubicon, launchChromium, Checks, assert, near, readReplay, posesOf, execFileSync };
