// The viewer in a real browser (docs/viewer.md, "Browser tests"): headless Chromium with software
// WebGL loads the viewer of the paper's panel, presses each control and checks the process time
// and the panel's position, clicks the task list and the Gantt chart, orbits, zooms and pans,
// compares a picture with the expected one, shows a rejected task's reason; then three.js's
// GLTFLoader loads `rubicon export`'s glTF and its animation is checked against the replay.
//
//   node browser_test.js --rubicon build/bin/rubicon --root . --node-modules build/render/viewer-npm/node_modules
//
// RUBICON_UPDATE_GOLDEN=1 writes the expected picture (tests/data/viewer/) instead of comparing.
// The page is waited on through window.rubiconViewer, never with sleeps.
'use strict';
const fs = require('fs');
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['rubicon', 'root', 'node-modules']);
const need = h.packages(options['node-modules']);
const root = path.resolve(options.root);
const work = h.temporaryFolder('viewer-test');
const golden = path.join(root, 'tests/data/viewer/panel-640x400.png');
const timeout = h.timeout;
const checks = new h.Checks();

function clockText(seconds) {
  const s = Math.round(Math.max(0, seconds));
  return `${Math.floor(s / 3600)}:${String(Math.floor(s / 60) % 60).padStart(2, '0')}:${String(s % 60).padStart(2, '0')}`;
}

const { openViewer, animationFrames, comparePictures } = h;
const api = (page, expression, arg) => page.evaluate(expression, arg);

async function main() {
  const rubicon = path.resolve(options.rubicon);
  const panel = path.join(work, 'panel');
  const rejected = path.join(work, 'rejected');
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/paper-panel/panel.plan.yaml'), '-o', panel, '--viewer', '-q']);
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/infeasible/predecessor-rejected.plan.yaml'), '-o', rejected, '--viewer', '-q'], 1);
  h.rubicon(rubicon, ['export', panel, '--gltf', path.join(work, 'panel.glb'), '-q']);
  const traced = path.join(work, 'traced');
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/paper-panel/panel.plan.yaml'), '-o', traced, '--trace', '--viewer', '-q']);
  const report = JSON.parse(fs.readFileSync(path.join(panel, 'report.json'), 'utf8'));
  const replay = h.readReplay(path.join(panel, 'replay.rbr'));
  const [standing, placed] = report.tasks;

  const browser = await h.launchChromium(need);
  try {
    const page = await openViewer(browser, panel);

    await checks.check('the page starts at 0:00:00, paused, with WebGL drawing', async () => {
      h.assert((await api(page, () => window.rubiconViewer.time())) === 0, 'not at time 0');
      h.assert(!(await api(page, () => window.rubiconViewer.isPlaying())), 'playing at the start');
      h.assert((await page.textContent('#time')) === '0:00:00', `shown time ${await page.textContent('#time')}`);
      h.assert((await page.textContent('#end')) === clockText(report.totals.makespan_s), 'the end time');
      await page.waitForFunction(() => window.rubiconViewer.frames() > 0);
      const calls = await api(page, () => window.rubiconViewer.drawCalls());
      h.assert(calls > 0 && calls < 60, `${calls} draw calls`);
      h.assert(!(await api(page, () => window.rubiconViewer.bodyVisible('W-panel'))), 'the panel is shown before its delivery');
      h.assert(await api(page, () => window.rubiconViewer.bodyVisible('crane jib')), 'the crane is not shown');
    });

    await checks.check('play advances the process time and the shown time', async () => {
      await page.click('#play');
      await page.waitForFunction(() => window.rubiconViewer.isPlaying() && window.rubiconViewer.time() > 2);
      const t = await api(page, () => window.rubiconViewer.time());
      await page.waitForFunction((t0) => window.rubiconViewer.time() > t0 + 2, t);
      h.assert((await page.textContent('#time')) !== '0:00:00', 'the shown time did not change');
      h.assert((await api(page, () => window.rubiconViewer.mode())) === 'play', 'not in play mode');
    });

    await checks.check('pause stops the time', async () => {
      await page.click('#pause');
      await page.waitForFunction(() => !window.rubiconViewer.isPlaying());
      const t = await api(page, () => window.rubiconViewer.time());
      await animationFrames(page, 10);
      h.assert((await api(page, () => window.rubiconViewer.time())) === t, 'the time moved while paused');
      h.assert((await page.textContent('#time')) === clockText(t), `shown ${await page.textContent('#time')} for ${t}`);
    });

    const placements = await api(page, () => window.rubiconViewer.placements());
    await checks.check('next component jumps to each placement, with the component at its place', async () => {
      h.assert(placements.length === 2, `${placements.length} placements`);
      await page.click('#stop');
      await page.click('#next');
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placements[0].time);
      h.assert(placements[0].body === 'W-standing', placements[0].body);
      h.near(await api(page, () => window.rubiconViewer.bodyPosition('W-standing')), [1.6211, 18.5292, 1.55], 0.003, 'W-standing placed');
      await page.click('#next');
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placements[1].time);
      h.near(await api(page, () => window.rubiconViewer.bodyPosition('W-panel')), [18, 8, 1.55], 0.003, 'W-panel placed');
      h.assert(await api(page, () => window.rubiconViewer.bodyVisible('W-panel')), 'the placed panel is hidden');
      h.assert((await page.textContent('#time')) === clockText(placements[1].time), 'the shown time');
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === 'T-panel', 'the placing task is not selected');
    });

    await checks.check('previous component jumps back to the one before', async () => {
      await page.click('#prev');
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placements[0].time);
      await page.click('#prev');
      await page.waitForFunction(() => window.rubiconViewer.time() === 0);
    });

    await checks.check("the panel moves while it is carried, as the replay has it", async () => {
      const poses = h.posesOf(replay, 'W-panel').filter((p) => p.time > placed.start_s && p.time < placed.end_s);
      const mid = poses[Math.floor(poses.length / 2)];
      await api(page, (t) => window.rubiconViewer.seek(t), mid.time);
      h.near(await api(page, () => window.rubiconViewer.bodyPosition('W-panel')), mid.p, 0.012, `W-panel at ${mid.time} s`);
      const before = await api(page, () => window.rubiconViewer.bodyPosition('W-panel'));
      await page.click('#play');
      await page.waitForFunction((t) => window.rubiconViewer.time() > t + 20, mid.time);
      await page.click('#pause');
      const after = await api(page, () => window.rubiconViewer.bodyPosition('W-panel'));
      const moved = Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]);
      h.assert(moved > 0.5, `the panel moved ${moved} m in 20 s of transport`);
    });

    await checks.check('fast play hides the robots and runs ten times faster', async () => {
      await page.click('#stop');
      const speed = await api(page, () => window.rubiconViewer.speed());
      await page.click('#fast');
      await page.waitForFunction(() => window.rubiconViewer.isPlaying() && window.rubiconViewer.mode() === 'fast');
      h.assert((await api(page, () => window.rubiconViewer.speed())) === 10 * speed, 'fast play is not ten times the speed');
      h.assert(!(await api(page, () => window.rubiconViewer.robotsShown())), 'the robots are shown');
      h.assert(!(await api(page, () => window.rubiconViewer.bodyVisible('crane jib'))), 'the crane is shown');
      await page.waitForFunction(() => window.rubiconViewer.time() > 60);
      await page.click('#pause');
    });

    await checks.check('stop goes back to the start, with the robots', async () => {
      await page.click('#stop');
      await page.waitForFunction(() => window.rubiconViewer.time() === 0 && !window.rubiconViewer.isPlaying());
      h.assert(await api(page, () => window.rubiconViewer.robotsShown()), 'the robots are still hidden');
      h.assert(!(await api(page, () => window.rubiconViewer.bodyVisible('W-panel'))), 'the panel is still shown');
      h.assert((await page.textContent('#time')) === '0:00:00', 'the shown time');
    });

    await checks.check('the scrubber sets the time', async () => {
      const box = await page.locator('#scrubber').boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
      const t = await api(page, () => window.rubiconViewer.time());
      const end = await api(page, () => window.rubiconViewer.end());
      h.near(t / end, 0.5, 0.05, 'the time at the middle of the scrubber');
      h.assert((await page.textContent('#time')) === clockText(t), 'the shown time');
    });

    await checks.check('the grid toggles', async () => {
      h.assert(await api(page, () => window.rubiconViewer.gridShown()), 'no grid at first');
      await page.click('#grid');
      h.assert(!(await api(page, () => window.rubiconViewer.gridShown())), 'the grid is still shown');
      await page.click('#grid');
      h.assert(await api(page, () => window.rubiconViewer.gridShown()), 'the grid did not come back');
    });

    await checks.check('clicking a task in the list jumps to it', async () => {
      await page.click('#task-list li[data-task="1"]');
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placed.start_s);
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === 'T-panel', 'not selected');
      h.assert((await page.textContent('#task-detail .title')).startsWith('T-panel'), 'no detail');
    });

    await checks.check('clicking a Gantt bar jumps to its task', async () => {
      await page.locator('#gantt .bar[data-task="0"] rect').first().click();
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, standing.start_s);
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === 'T-standing', 'not selected');
      const x = Number(await page.getAttribute('#gantt .playhead', 'x1'));
      const svg = await page.evaluate(() => document.querySelector('#gantt svg').dataset);
      const expected = Number(svg.left) + (standing.start_s / Number(svg.end)) * (Number(svg.width) - Number(svg.left) - Number(svg.right));
      h.near(x, expected, 0.02, "the Gantt chart's playhead");
      await page.locator('#gantt .bar[data-task="1"] rect').first().click();
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placed.start_s);
    });

    await checks.check('orbit, zoom and pan move the camera', async () => {
      const box = await page.locator('#canvas-host canvas').boundingBox();
      const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
      const at = () => api(page, () => window.rubiconViewer.camera());
      const distance = (c) => Math.hypot(...c.position.map((v, i) => v - c.target[i]));
      const c0 = await at();
      await page.mouse.move(cx, cy);
      await page.mouse.down();
      await page.mouse.move(cx + 120, cy + 30, { steps: 6 });
      await page.mouse.up();
      const c1 = await at();
      h.assert(Math.hypot(...c1.position.map((v, i) => v - c0.position[i])) > 1, 'dragging did not orbit');
      h.near(distance(c1), distance(c0), 1e-3 * distance(c0), 'orbiting keeps the distance');
      await page.mouse.wheel(0, -400);
      await page.waitForFunction((d) => {
        const c = window.rubiconViewer.camera();
        return Math.hypot(...c.position.map((v, i) => v - c.target[i])) < 0.95 * d;
      }, distance(c1));
      const c2 = await at();
      await page.mouse.move(cx, cy);
      await page.mouse.down({ button: 'right' });
      await page.mouse.move(cx - 80, cy + 40, { steps: 6 });
      await page.mouse.up({ button: 'right' });
      const c3 = await at();
      h.assert(Math.hypot(...c3.target.map((v, i) => v - c2.target[i])) > 0.1, 'right-dragging did not pan');
      await page.click('#reset-view');
    });

    await checks.check('the picture matches the expected one', async () => {
      // A fixed size, apart from the page's layout and fonts; the panel halfway through its transport.
      await page.evaluate(() => {
        const host = document.getElementById('canvas-host');
        host.style.cssText = 'position:fixed;left:0;top:0;width:640px;height:400px;inset:auto;z-index:10';
        window.dispatchEvent(new Event('resize'));
      });
      const poses = h.posesOf(replay, 'W-panel').filter((p) => p.time > placed.start_s && p.time < placed.end_s);
      const frames = await api(page, () => window.rubiconViewer.frames());
      await api(page, (t) => window.rubiconViewer.seek(t), poses[Math.floor(poses.length / 2)].time);
      await page.click('#reset-view');
      await page.waitForFunction((n) => window.rubiconViewer.frames() > n, frames);
      await animationFrames(page, 2);
      const picture = await page.locator('#canvas-host canvas').screenshot();
      fs.writeFileSync(path.join(work, 'panel-640x400.png'), picture);
      if (process.env.RUBICON_UPDATE_GOLDEN === '1') {
        fs.mkdirSync(path.dirname(golden), { recursive: true });
        fs.writeFileSync(golden, picture);
        console.log(`  wrote ${golden}`);
        return;
      }
      h.assert(fs.existsSync(golden), `no expected picture ${golden}: run with RUBICON_UPDATE_GOLDEN=1`);
      const r = await comparePictures(page, picture, fs.readFileSync(golden));
      h.assert(!r.size, `the picture is ${r.size}`);
      h.assert(r.differing <= 0.01 && r.mean <= 3,
        `${(100 * r.differing).toFixed(2)}% of the pixels differ, by ${r.mean.toFixed(2)} on average (at most 1% and 3): ` +
        `see ${path.join(work, 'panel-640x400.png')}`);
    });

    await checks.check('the page reported no errors', async () => {
      h.assert(page.errors.length === 0, page.errors.join('\n'));
    });
    await page.close();

    await checks.check('with a trace, the behaviour panel shows the script line that moves the crane and what was refused just before', async () => {
      const p = await openViewer(browser, traced);
      const lines = fs.readFileSync(path.join(traced, 'trace.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
      // The standing wall refuses the panel's slew; the raise that follows is what moves the crane.
      const refusedAt = lines.findIndex((l) => l.event === 'step' && l.decision === 'refused' && l.hit === 'W-standing');
      h.assert(refusedAt > 0, 'no refusal by the standing wall in the trace');
      const raise = lines.slice(refusedAt).find((l) => l.event === 'step' && l.decision === 'committed');
      await api(p, (t) => window.rubiconViewer.seek(t), raise.time + raise.duration / 2);
      await p.waitForFunction(() => window.rubiconViewer.behaviour() && window.rubiconViewer.behaviour().line > 0);
      const b = await api(p, () => window.rubiconViewer.behaviour());
      h.assert(b.robot === 'crane' && b.task === 'T-panel' && b.phase === 'transport', `shown: ${JSON.stringify(b)}`);
      h.assert(b.line === 16 && b.command === 'move_dir (z, dir(z, max(z)))', `the move shown: ${JSON.stringify(b)}`);
      h.assert(b.marked.length === 1 && b.marked[0].includes('move_dir (z, dir(z, max(z)))'), `the script line marked: ${b.marked}`);
      h.assert(b.refused.includes("14:9 move_to (θ, goal(θ)): load 'W-panel' would hit 'W-standing'"), `refused: ${b.refused}`);
      h.assert(b.refusedLines.includes(14), `lines marked refused: ${b.refusedLines}`);
      h.assert(!(await p.locator('#behaviour').isHidden()), 'the behaviour panel is hidden');
      h.assert((await p.textContent('#behaviour-refused')).startsWith('refused just before:'), await p.textContent('#behaviour-refused'));
      h.assert(p.errors.length === 0, p.errors.join('\n'));
      await p.close();
      const plain = await openViewer(browser, panel);
      h.assert((await api(plain, () => window.rubiconViewer.behaviour())) === null, 'a run without a trace has a behaviour');
      h.assert(await plain.locator('#behaviour').isHidden(), 'the behaviour panel is shown without a trace');
      await plain.close();
    });

    await checks.check("a rejected task is marked, and clicking it shows its reason", async () => {
      const p = await openViewer(browser, rejected);
      const rejectedReport = JSON.parse(fs.readFileSync(path.join(rejected, 'report.json'), 'utf8'));
      const index = rejectedReport.tasks.findIndex((t) => !t.feasible);
      const task = rejectedReport.tasks[index];
      const marked = await p.locator('#task-list li.rejected').count();
      h.assert(marked === rejectedReport.totals.rejected, `${marked} tasks marked rejected, expected ${rejectedReport.totals.rejected}`);
      h.assert((await p.locator('#gantt .bar.rejected').count()) === rejectedReport.totals.rejected, 'not marked in the Gantt chart');
      await p.click(`#task-list li[data-task="${index}"]`);
      await p.waitForFunction((t) => window.rubiconViewer.time() === t, task.start_s);
      h.assert((await p.textContent('#reason')) === task.reason, `shown: ${await p.textContent('#reason')}`);
      h.assert(p.errors.length === 0, p.errors.join('\n'));
      await p.close();
    });

    await checks.check("three.js loads rubicon export's glTF, and its animation follows the replay", async () => {
      const esbuild = need('esbuild');
      const bundled = esbuild.buildSync({
        stdin: { contents: fs.readFileSync(path.join(__dirname, 'gltf_page.js'), 'utf8'), resolveDir: __dirname, loader: 'js' },
        bundle: true, format: 'iife', write: false, logLevel: 'warning', nodePaths: [path.resolve(options['node-modules'])],
      }).outputFiles[0].text;
      const p = await browser.newPage();
      p.setDefaultTimeout(timeout);
      await p.setContent('<!doctype html><title>glTF</title>');
      await p.addScriptTag({ content: bundled });
      const glb = fs.readFileSync(path.join(work, 'panel.glb')).toString('base64');
      await p.evaluate((b64) => window.loadGltf(b64), glb);
      const speed = 3600;  // rubicon export's default: simulated seconds a second of animation
      const poses = h.posesOf(replay, 'W-panel').filter((q) => q.time > placed.start_s && q.time < placed.end_s);
      for (const pose of [poses[Math.floor(poses.length / 4)], poses[Math.floor(poses.length / 2)], poses[poses.length - 1]]) {
        const r = await p.evaluate(({ name, t }) => window.gltfAt(name, t), { name: 'W-panel', t: pose.time / speed });
        h.assert(r.visible, `the panel is hidden at ${pose.time} s`);
        h.near(r.position, pose.p, 0.012, `the glTF's W-panel at ${pose.time} s`);
      }
      const early = await p.evaluate(({ name, t }) => window.gltfAt(name, t), { name: 'W-panel', t: 1 / speed });
      h.assert(!early.visible, 'the panel is shown before it is delivered');
      await p.close();
    });
  } finally {
    await browser.close();
  }
}

h.runChecks(main, checks, work);
