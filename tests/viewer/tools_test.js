// The viewer as a 4D tool, in a real browser (docs/viewer.md, "The tests"): a small generated
// building (2 stories of 2 units, 76 tasks) and the paper's panel, headless Chromium with
// software WebGL. Each fault a user found has its check (the ground at every zoom distance, the
// robots box in fast play, stop and the task's details, next and previous scrolling the list,
// clicking a component), and each tool its own: state colours, legend, search, filters, isolating
// a floor, camera presets, picking, the distance measure, the list following playback. Pictures
// of 320x240 are compared with tests/viewer/expected/ (a share of pixels may differ, by a
// threshold, for software rendering's noise).
//
//   node tools_test.js --rubicon build/bin/rubicon --root . --node-modules build/render/viewer-npm/node_modules
//
// RUBICON_UPDATE_GOLDEN=1 writes the expected pictures instead of comparing them.
'use strict';
const fs = require('fs');
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['rubicon', 'root', 'node-modules']);
const need = h.packages(options['node-modules']);
const root = path.resolve(options.root);
const work = h.temporaryFolder('viewer-tools');
const expectedFolder = path.join(root, 'tests/viewer/expected');
const update = process.env.RUBICON_UPDATE_GOLDEN === '1';
const checks = new h.Checks();
const api = (page, expression, arg) => page.evaluate(expression, arg);

// The picture of the 3D view at 320x240 after `setup`, compared with expected/NAME.png: at most
// 2% of the pixels more than 48 levels apart in a channel, 4 levels on average.
async function comparePicture(page, name, setup) {
  const frames = await api(page, () => window.rubiconViewer.frames());
  await page.evaluate(() => {
    const host = document.getElementById('canvas-host');
    host.dataset.style = host.style.cssText;
    host.style.cssText = 'position:fixed;left:0;top:0;width:320px;height:240px;inset:auto;z-index:10';
    window.dispatchEvent(new Event('resize'));
  });
  try {
    await setup();
    await page.waitForFunction((n) => window.rubiconViewer.frames() > n, frames);
    await h.animationFrames(page, 2);
    const picture = await page.locator('#canvas-host canvas').screenshot();
    fs.writeFileSync(path.join(work, `${name}.png`), picture);
    const expected = path.join(expectedFolder, `${name}.png`);
    if (update) {
      fs.mkdirSync(expectedFolder, { recursive: true });
      fs.writeFileSync(expected, picture);
      console.log(`  wrote ${expected}`);
      return picture;
    }
    h.assert(fs.existsSync(expected), `no expected picture ${expected}: run with RUBICON_UPDATE_GOLDEN=1`);
    const r = await h.comparePictures(page, picture, fs.readFileSync(expected));
    h.assert(!r.size, `the picture is ${r.size}`);
    h.assert(r.differing <= 0.02 && r.mean <= 4,
      `${name}: ${(100 * r.differing).toFixed(2)}% of the pixels differ, by ${r.mean.toFixed(2)} on average (at most 2% and 4): see ${path.join(work, `${name}.png`)}`);
    return picture;
  } finally {
    await page.evaluate(() => {
      const host = document.getElementById('canvas-host');
      host.style.cssText = host.dataset.style;
      window.dispatchEvent(new Event('resize'));
    });
  }
}

const distance = (c) => Math.hypot(...c.position.map((v, i) => v - c.target[i]));
// The colours of the 3D view at points (pixels from its top left, clamped into it).
async function coloursAt(page, points) {
  const png = await page.locator('#canvas-host canvas').screenshot();
  return h.pixelsAt(page, png, points);
}
const far = (a, b, by) => a.some((v, i) => Math.abs(v - b[i]) > by);

// The task list made short, so that it scrolls; whether a task's row is inside it.
const shortList = (page) => page.evaluate(() => { document.getElementById('task-list').style.cssText = 'flex:none;height:80px'; });
const rowInView = (page, index) => page.evaluate((i) => {
  const list = document.getElementById('task-list').getBoundingClientRect();
  const row = document.querySelector(`#task-list li[data-task="${i}"]`).getBoundingClientRect();
  return row.top >= list.top - 1 && row.bottom <= list.bottom + 1;
}, index);

async function main() {
  const rubicon = path.resolve(options.rubicon);
  const planFile = path.join(work, 'small.plan.yaml');
  h.rubicon(rubicon, ['generate-building', '-o', planFile, '--stories', '2', '--units', '2']);
  const building = path.join(work, 'building');
  h.rubicon(rubicon, ['simulate', planFile, '-o', building, '--viewer', '-q']);
  const panel = path.join(work, 'panel');
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/paper-panel/panel.plan.yaml'), '-o', panel, '--viewer', '-q']);
  const report = JSON.parse(fs.readFileSync(path.join(building, 'report.json'), 'utf8'));
  const tasks = report.tasks;
  const taskOf = (id) => tasks.findIndex((t) => t.id === id);
  // A wall of the upper floor, carried in the middle of the run: the "load" of the checks below.
  const middle = tasks.filter((t) => t.kind === 'robot' && t.component && t.component.startsWith('W-F2'))[2];
  const transport = middle.phases.find((p) => p.phase === 'transport');
  const carrying = (transport.start_s + transport.end_s) / 2;

  const browser = await h.launchChromium(need);
  try {
    const page = await h.openViewer(browser, building);
    await page.waitForFunction(() => window.rubiconViewer.frames() > 0);

    await checks.check('the ground and the grid stay drawn at every zoom distance', async () => {
      const box = await page.locator('#canvas-host canvas').boundingBox();
      const hex = await api(page, () => window.rubiconViewer.background());
      const sky = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      for (const [wheel, times] of [[-600, 12], [1500, 16]]) {
        for (let i = 0; i < times; ++i) {
          await page.mouse.wheel(0, wheel);
          await h.animationFrames(page, 2);
        }
        const c = await api(page, () => window.rubiconViewer.camera());
        // Where the camera's line of sight meets the ground (the middle of the view, below the
        // horizon): not the sky's colour.
        const f = c.position[2] / (c.position[2] - c.target[2]);
        const ground = c.position.map((v, i) => (i === 2 ? 0 : v + f * (c.target[i] - v)));
        const [x, y] = await api(page, (p) => window.rubiconViewer.screenPoint(p), ground);
        h.assert(x > box.x && x < box.x + box.width && y > box.y && y < box.y + box.height, `the ground's point ${ground} is off the view`);
        const [at] = await coloursAt(page, [[x - box.x, y - box.y]]);
        h.assert(far(at, sky, 24), `at ${distance(c).toFixed(1)} m the ground's place is sky-coloured (${at}, the sky ${sky})`);
        h.assert(await api(page, () => window.rubiconViewer.gridShown()), 'the grid is off');
      }
      await page.click('#reset-view');
    });

    await checks.check('zoomed out as far as it goes, the picture matches (ground, grid, building)', async () => {
      await comparePicture(page, 'building-far', async () => {
        await api(page, (t) => window.rubiconViewer.seek(t), report.totals.makespan_s);
        await page.click('#reset-view');
        const box = await page.locator('#canvas-host canvas').boundingBox();
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        for (let i = 0; i < 16; ++i) {
          await page.mouse.wheel(0, 1500);
          await h.animationFrames(page, 1);
        }
      });
      await page.click('#reset-view');
    });

    await checks.check('fast play unticks and locks the robots box; stop gives it back', async () => {
      await page.click('#fast');
      await page.waitForFunction(() => window.rubiconViewer.mode() === 'fast');
      h.assert(!(await api(page, () => window.rubiconViewer.robotsShown())), 'the robots are shown in fast play');
      h.assert(!(await page.isChecked('#robots')), 'the robots box is ticked while the robots are hidden');
      h.assert(await page.isDisabled('#robots'), 'the robots box can be ticked in fast play');
      await page.click('#stop');
      h.assert(await api(page, () => window.rubiconViewer.robotsShown()), 'the robots are hidden after stop');
      h.assert((await page.isChecked('#robots')) && !(await page.isDisabled('#robots')), 'the robots box is not back');
    });

    await checks.check("stop closes the selected task's details and its highlight", async () => {
      const index = taskOf(middle.id);
      await page.click(`#task-list li[data-task="${index}"]`);
      h.assert(!(await page.locator('#task-detail').isHidden()), 'no details shown');
      h.assert((await api(page, (n) => window.rubiconViewer.status(n), middle.component)) === 'selected', 'not highlighted');
      await page.click('#stop');
      h.assert(await page.locator('#task-detail').isHidden(), 'the details stay open after stop');
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === null, 'a task stays selected');
      h.assert((await api(page, (n) => window.rubiconViewer.status(n), middle.component)) === 'planned', 'the component stays highlighted');
    });

    await checks.check('next and previous component scroll the task list to the task', async () => {
      await shortList(page);
      const placements = await api(page, () => window.rubiconViewer.placements());
      h.assert(placements.length > 30, `${placements.length} placements`);
      for (let i = 0; i < 30; ++i) await page.click('#next');
      await page.waitForFunction((t) => window.rubiconViewer.time() === t, placements[29].time);
      const at = taskOf(await api(page, () => window.rubiconViewer.selectedTask()));
      h.assert(at === placements[29].task, `selected ${at}, placed by ${placements[29].task}`);
      h.assert(await rowInView(page, at), 'the selected task is scrolled out of the list');
      for (let i = 0; i < 25; ++i) await page.click('#prev');
      const back = taskOf(await api(page, () => window.rubiconViewer.selectedTask()));
      h.assert(back === placements[4].task, `selected ${back} after going back, expected ${placements[4].task}`);
      h.assert(await rowInView(page, back), 'the selected task is scrolled out of the list after previous');
    });

    await checks.check('the task list follows playback', async () => {
      await page.click('#stop');
      const late = tasks.findIndex((t, i) => i > 50 && t.kind === 'robot' && t.feasible);
      await api(page, (t) => window.rubiconViewer.seek(t), tasks[late].start_s + 1);
      h.assert(!(await rowInView(page, late)), 'the running task is in view before playing');
      await page.click('#play');
      await page.waitForFunction((i) => {
        const list = document.getElementById('task-list').getBoundingClientRect();
        const row = document.querySelector(`#task-list li[data-task="${i}"]`).getBoundingClientRect();
        return row.top >= list.top - 1 && row.bottom <= list.bottom + 1;
      }, late);
      await page.click('#pause');
      await page.evaluate(() => { document.getElementById('task-list').style.cssText = ''; });
    });

    await checks.check('components are coloured planned, in progress and placed, as the replay has them', async () => {
      await page.click('#stop');
      await api(page, (t) => window.rubiconViewer.seek(t), carrying);
      const first = tasks.find((t) => t.component);
      const later = tasks[tasks.length - 3];
      h.assert((await api(page, (n) => window.rubiconViewer.status(n), middle.component)) === 'progress', 'the load is not in progress');
      h.assert((await api(page, (n) => window.rubiconViewer.status(n), first.component)) === 'placed', `${first.component} is not placed`);
      h.assert((await api(page, (n) => window.rubiconViewer.status(n), later.component)) === 'planned', `${later.component} is not planned`);
      h.assert(await api(page, (n) => window.rubiconViewer.componentShown(n), later.component), 'the planned component has no ghost');
      await page.uncheck('#planned');
      h.assert(!(await api(page, (n) => window.rubiconViewer.componentShown(n), later.component)), 'the ghost stays with planned unticked');
      await page.check('#planned');
      // The load's colour where the replay puts it: the in-progress orange, lit.
      await page.click('#reset-view');
      await h.animationFrames(page, 3);
      const [x, y] = await api(page, (n) => window.rubiconViewer.screenPoint(n), middle.component);
      const box = await page.locator('#canvas-host canvas').boundingBox();
      const [[r, g, b]] = await coloursAt(page, [[x - box.x, y - box.y]]);
      h.assert(r > 150 && r > g + 50 && g > b + 20, `the load is drawn ${[r, g, b]} where the replay puts it, not orange`);
      await comparePicture(page, 'building-in-progress', async () => {
        await page.click('#reset-view');
      });
    });

    await checks.check('the legend names each state and each kind of component', async () => {
      const text = await page.textContent('#legend');
      for (const word of ['planned', 'in progress', 'selected', 'placed: wall panel', 'placed: floor slab', 'placed: balcony slab', 'placed: pallet'])
        h.assert(text.includes(word), `the legend lacks '${word}': ${text}`);
    });

    await checks.check('search by id finds a task or a component, and says when nothing matches', async () => {
      const target = tasks[taskOf(middle.id) + 3];
      await page.fill('#search', target.component.toLowerCase());
      await page.press('#search', 'Enter');
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === target.id, 'the component is not found');
      h.assert((await api(page, () => window.rubiconViewer.time())) === target.start_s, 'not at its start');
      await page.fill('#search', middle.id);
      await page.press('#search', 'Enter');
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === middle.id, 'the task is not found');
      await page.fill('#search', 'no-such-thing');
      await page.press('#search', 'Enter');
      h.assert((await page.textContent('#search-result')).includes("no task or component 'no-such-thing'"), 'no word of nothing found');
      h.assert(await page.evaluate(() => document.getElementById('search').classList.contains('notfound')), 'the field is not marked');
      await page.fill('#search', '');
      await page.press('#search', 'Enter');
    });

    await checks.check('filters by floor (up to it, or isolated), kind and agent', async () => {
      const all = await api(page, () => window.rubiconViewer.shownTasks());
      h.assert(all.length === tasks.length, 'not every task is listed');
      h.assert((await api(page, () => window.rubiconViewer.floors())) === 3, 'the building has three levels: floor 1, floor 2 on its slabs, the roof');
      h.assert((await api(page, () => window.rubiconViewer.floorOf('W-F1-U01-back-a'))) === 0, 'a ground-floor wall is not on floor 1');
      h.assert((await api(page, () => window.rubiconViewer.floorOf('W-F2-U01-back-a'))) === 1, 'an upper wall is not on floor 2');
      await api(page, (t) => window.rubiconViewer.seek(t), report.totals.makespan_s);
      await page.selectOption('#floor', '0');
      h.assert(await api(page, () => window.rubiconViewer.componentShown('W-F1-U01-back-a')), 'floor 1 is hidden');
      h.assert(!(await api(page, () => window.rubiconViewer.componentShown('W-F2-U01-back-a'))), 'floor 2 is shown up to floor 1');
      await page.selectOption('#floor', '1');
      await page.check('#isolate');
      h.assert(!(await api(page, () => window.rubiconViewer.componentShown('W-F1-U01-back-a'))), 'floor 1 is shown with floor 2 isolated');
      h.assert(await api(page, () => window.rubiconViewer.componentShown('W-F2-U01-back-a')), 'floor 2 is hidden when isolated');
      const listed = await api(page, () => window.rubiconViewer.shownTasks());
      h.assert(listed.length > 0 && listed.every((id) => !id.includes('-F1-') || id.startsWith('T-S-') || id.startsWith('T-B-')), `listed: ${listed}`);
      await comparePicture(page, 'building-floor-2-isolated', async () => { await page.click('#reset-view'); });
      await page.uncheck('#isolate');
      await page.selectOption('#floor', '');
      await page.selectOption('#kind', 'pallet');
      const pallets = await api(page, () => window.rubiconViewer.shownTasks());
      h.assert(pallets.length > 0 && pallets.every((id) => tasks[taskOf(id)].component.startsWith('P-')), `kind pallet lists ${pallets}`);
      h.assert(!(await api(page, () => window.rubiconViewer.componentShown('W-F1-U01-back-a'))), 'a wall is shown with kind pallet');
      await page.selectOption('#kind', '');
      await page.selectOption('#agent', 'tow-1');
      const towed = await api(page, () => window.rubiconViewer.shownTasks());
      h.assert(towed.length > 0 && towed.every((id) => tasks[taskOf(id)].agent === 'tow-1' || tasks[taskOf(id)].crew === 'tow-1'), `agent tow-1 lists ${towed}`);
      await page.selectOption('#agent', '');
      h.assert((await api(page, () => window.rubiconViewer.shownTasks())).length === tasks.length, 'the filters did not clear');
    });

    await checks.check('camera presets: crane operator, follow the load, overview', async () => {
      await api(page, (t) => window.rubiconViewer.seek(t), carrying);
      const load0 = await api(page, (n) => window.rubiconViewer.bodyPosition(n), middle.component);
      await page.selectOption('#camera', 'operator');
      const op = await api(page, () => window.rubiconViewer.camera());
      const cab = await api(page, () => window.rubiconViewer.bodyPosition('crane-1 cab'));
      h.near(op.position, cab, 0.01, "the operator's eye, in the crane's cab");
      h.assert(cab[2] > 15, `the cab at ${cab}`);
      h.near(op.target, load0, 0.01, "the operator's view of the load");
      await page.selectOption('#camera', 'follow');
      const f0 = await api(page, () => window.rubiconViewer.camera());
      h.near(f0.target, load0, 0.01, 'the followed load');
      await api(page, (t) => window.rubiconViewer.seek(t), carrying + 20);
      const load1 = await api(page, (n) => window.rubiconViewer.bodyPosition(n), middle.component);
      const f1 = await api(page, () => window.rubiconViewer.camera());
      h.assert(Math.hypot(...load1.map((v, i) => v - load0[i])) > 0.3, 'the load did not move in 20 s');
      h.near(f1.target, load1, 0.01, 'the camera did not follow the load');
      h.near(distance(f1), distance(f0), 0.01, 'following changed the distance');
      await comparePicture(page, 'building-follow', async () => {});
      await page.selectOption('#camera', 'overview');
      h.assert((await api(page, () => window.rubiconViewer.cameraMode())) === 'overview', 'not back to the overview');
    });

    await checks.check('clicking a component in 3D shows its task, times and floor', async () => {
      await api(page, (t) => window.rubiconViewer.seek(t), report.totals.makespan_s);
      await page.click('#reset-view');
      await h.animationFrames(page, 2);
      // A placed component whose middle is not behind another, as the page's own ray finds it.
      let chosen = null;
      for (const t of tasks) {
        if (!t.component || !t.feasible) continue;
        const [x, y] = await api(page, (n) => window.rubiconViewer.screenPoint(n), t.component);
        const hit = await api(page, ([px, py]) => window.rubiconViewer.pick(px, py), [x, y]);
        if (hit && hit.body === t.component) { chosen = { t, x, y }; break; }
      }
      h.assert(chosen, 'no component can be seen');
      await page.mouse.click(chosen.x, chosen.y);
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === chosen.t.id, `clicked ${chosen.t.component}, selected ${await api(page, () => window.rubiconViewer.selectedTask())}`);
      const detail = await page.textContent('#task-detail');
      for (const word of [chosen.t.id, 'floor ', 'placed', 'time', 'transport'])
        h.assert(detail.includes(word), `the details lack '${word}': ${detail}`);
      h.assert((await api(page, () => window.rubiconViewer.time())) === report.totals.makespan_s, 'picking moved the time');
      // A click on the empty sky clears the selection.
      await page.mouse.click((await page.locator('#canvas-host canvas').boundingBox()).x + 5, (await page.locator('#canvas-host canvas').boundingBox()).y + 60);
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === null, 'the sky selected something');
    });

    await checks.check('the measure gives the distance between two clicked points', async () => {
      await page.click('#measure');
      const c = await api(page, () => window.rubiconViewer.camera());
      const a = await api(page, (p) => window.rubiconViewer.screenPoint(p), [c.target[0] - 10, c.target[1] - 10, 0]);
      const b = await api(page, (p) => window.rubiconViewer.screenPoint(p), [c.target[0] + 10, c.target[1] - 10, 0]);
      const ha = await api(page, ([x, y]) => window.rubiconViewer.pick(x, y), a);
      const hb = await api(page, ([x, y]) => window.rubiconViewer.pick(x, y), b);
      await page.mouse.click(a[0], a[1]);
      h.assert((await api(page, () => window.rubiconViewer.measure())).points.length === 1, 'the first click made no point');
      await page.mouse.click(b[0], b[1]);
      const m = await api(page, () => window.rubiconViewer.measure());
      h.assert(m.points.length === 2, `${m.points.length} points`);
      h.near(m.points[0], ha.point, 0.05, 'the first point');  // the mouse goes to whole pixels
      h.near(m.points[1], hb.point, 0.05, 'the second point');
      const expected = Math.hypot(...m.points[1].map((v, i) => v - m.points[0][i]));
      h.near(expected, 20, 0.3, 'the two ground points (20 m apart)');
      h.assert(m.text.startsWith(`${expected.toFixed(2)} m`), `the readout: ${m.text}`);
      h.assert((await api(page, () => window.rubiconViewer.selectedTask())) === null, 'measuring selected a task');
      await page.click('#measure');
      h.assert(!(await api(page, () => window.rubiconViewer.measure())).on, 'the measure is still on');
    });

    await checks.check('the page reported no errors', async () => {
      h.assert(page.errors.length === 0, page.errors.join('\n'));
    });
    await page.close();

    await checks.check("on the paper's panel, clicking the standing wall shows its task", async () => {
      const p = await h.openViewer(browser, panel);
      const panelReport = JSON.parse(fs.readFileSync(path.join(panel, 'report.json'), 'utf8'));
      await api(p, (t) => window.rubiconViewer.seek(t), panelReport.totals.makespan_s);
      await h.animationFrames(p, 2);
      const [x, y] = await api(p, () => window.rubiconViewer.screenPoint('W-standing'));
      await p.mouse.click(x, y);
      h.assert((await api(p, () => window.rubiconViewer.selectedTask())) === 'T-standing', 'not selected');
      // The reach shown (event 7: component_placed): from the crane's first part (its foundation, on the slew axis) to the
      // wall where the replay set it down, horizontally.
      const replay = h.readReplay(path.join(panel, 'replay.rbr'));
      const placedAt = replay.frames.find((f) => f.events.some((e) => e.kind === 7 && replay.header.bodies[e.body].name === 'W-standing'));
      h.assert(placedAt, 'no placement of W-standing in the replay');
      const last = (name) => h.posesOf(replay, name).filter((q) => q.time <= placedAt.time).pop();
      const base = replay.header.bodies.find((b) => b.owner === 'crane' && b.kind === 'robot_part');
      const wall = last('W-standing').p, foot = last(base.name).p;
      const reach = Math.hypot(wall[0] - foot[0], wall[1] - foot[1]);
      h.near(await api(p, () => window.rubiconViewer.reach('T-standing')), reach, 0.01, 'the reach');
      h.assert((await p.textContent('#task-detail')).includes(`${reach.toFixed(2)} m from crane's base`), await p.textContent('#task-detail'));
      // Its lift figures, as report.json gives them (tests/scenes/lift_test.cpp checks them by hand
      // against the chart): a 6 x 0.18 x 2.7 m wall of 2400 kg/m3 is 7.00 t; both ends within
      // the chart's 16 t, 20 m flat part, so 44% of it is used.
      const lift = panelReport.tasks.find((t) => t.id === 'T-standing').lift;
      const detail = await p.textContent('#task-detail');
      for (const text of ['load7.00 t', `pick-up${lift.pick_up_radius_m.toFixed(2)} m radius, chart 16.00 t`,
        `set-down${lift.set_down_radius_m.toFixed(2)} m radius, chart 16.00 t`, 'chart used44%'])
        h.assert(detail.includes(text), `no "${text}" in: ${detail}`);
      h.assert(p.errors.length === 0, p.errors.join('\n'));
      await p.close();
    });
  } finally {
    await browser.close();
  }
}

h.runChecks(main, checks, work);
