// How smoothly the viewer plays a run in headless Chromium (docs/performance.md, "Viewer"): the
// time the page takes to start, and the frames a second it draws while it plays and fast-plays,
// counted with requestAnimationFrame. Not a test: a measurement.
//
//   node tests/viewer/measure_fps.js --run RUN --node-modules build/render/viewer-npm/node_modules [--seconds 10]
//        [--width 1600 --height 900] [--query antialias=0]
//
// Chromium draws with SwiftShader here (software WebGL on the CPU): a desktop browser with a GPU
// draws far faster, so these figures are a floor.
'use strict';
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['run', 'node-modules']);
const seconds = Number(options.seconds || 10);
const width = Number(options.width || 1600), height = Number(options.height || 900);

(async () => {
  const browser = await h.launchChromium(h.packages(options['node-modules']));
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  const t0 = Date.now();
  await page.goto(`file://${path.resolve(options.run, 'viewer', 'index.html')}${options.query ? `?${options.query}` : ''}`);
  await page.waitForFunction(() => window.rubiconViewer && window.rubiconViewer.ready && window.rubiconViewer.frames() > 0, null, { timeout: 300000 });
  const started = (Date.now() - t0) / 1000;
  const info = await page.evaluate(() => {
    const gl = document.querySelector('canvas').getContext('webgl2');
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return { renderer: debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER), canvas: [gl.drawingBufferWidth, gl.drawingBufferHeight] };
  });
  console.log(`started in ${started.toFixed(1)} s; ${info.renderer}; canvas ${info.canvas.join('x')}`);

  // Counts animation frames and the viewer's drawn frames over `seconds` while playing.
  const measure = (mode) => page.evaluate(async ({ mode, seconds }) => {
    const v = window.rubiconViewer;
    v.seek(v.end() * 0.6);  // most of the building standing
    const speed = document.getElementById('speed');
    speed.value = '600';  // fast play: 6000 s a second, so that it does not reach the end
    speed.dispatchEvent(new Event('change'));
    document.getElementById(mode).click();
    const frames0 = v.frames(), time0 = v.time();
    let ticks = 0, worst = 0, last = performance.now();
    const start = last;
    await new Promise((resolve) => {
      const tick = (now) => {
        ++ticks;
        worst = Math.max(worst, now - last);
        last = now;
        if (now - start < seconds * 1000) requestAnimationFrame(tick); else resolve();
      };
      requestAnimationFrame(tick);
    });
    const elapsed = (performance.now() - start) / 1000;
    const result = { mode, fps: ticks / elapsed, drawn: (v.frames() - frames0) / elapsed, worstMs: worst, drawCalls: v.drawCalls(), simulated: v.time() - time0, speed: v.speed() };
    document.getElementById('pause').click();
    return result;
  }, { mode, seconds });

  // Where a frame's time goes: placing the bodies, and drawing (waited for).
  const profile = await page.evaluate(() => {
    const v = window.rubiconViewer;
    const runs = [];
    for (let i = 0; i < 20; ++i) runs.push(v.profile(v.end() * 0.6 + 7 * i));
    const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
    return { update: median(runs.map((r) => r.update)), render: median(runs.map((r) => r.render)), triangles: runs[0].triangles, calls: runs[0].calls };
  });
  console.log(`a frame: ${profile.update.toFixed(2)} ms placing the bodies, ${profile.render.toFixed(1)} ms drawing ${profile.triangles} triangles in ${profile.calls} draw calls (medians of 20)`);
  for (const mode of ['play', 'fast']) {
    const r = await measure(mode);
    console.log(`${r.mode}: ${r.fps.toFixed(1)} animation frames a second, ${r.drawn.toFixed(1)} drawn a second, the longest frame ${r.worstMs.toFixed(0)} ms, ` +
      `${r.drawCalls} draw calls, ${r.simulated.toFixed(0)} s of process time at ×${r.speed}`);
  }
  await browser.close();
})().catch((error) => {
  console.error(error);
  process.exitCode = 1;
});
