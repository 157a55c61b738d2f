// The viewer's colouring by lift share (docs/viewer.md, "Colours"), in a real browser: three
// blocks lifted by a crane whose chart makes their largest shares 80%, 26.7% and 13.3% (the
// trolley runs out to 30 m on the way, where the chart gives 7.5 t), with the plan's lines at 25%
// and 70%: one critical, one warning, one none. The colouring mode paints each component in its
// band, the legend names the bands with the plan's lines, the selection still shows, and the
// state colours come back.
//
//   node lift_colour_test.js --rubicon build/bin/rubicon --root . --node-modules build/render/viewer-npm/node_modules
'use strict';
const fs = require('fs');
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['rubicon', 'root', 'node-modules']);
const need = h.packages(options['node-modules']);
const root = path.resolve(options.root);
const work = h.temporaryFolder('viewer-lift-colour');
const checks = new h.Checks();
const api = (page, expression, arg) => page.evaluate(expression, arg);
// main.js's liftColours.
const colours = { none: '#59a14f', warning: '#f0a202', critical: '#d62728' };

// The shipped tower crane with 10 t out to 20 m, falling to 5 t at 40 m.
function writeInputs() {
  const crane = fs.readFileSync(path.join(root, 'robots/tower-crane.robot.yaml'), 'utf8');
  const from = crane.indexOf('\nload:\n'), to = crane.indexOf('\n# Inverse kinematics');
  h.assert(from > 0 && to > from, 'the tower crane file has no load section where this test looks for it');
  fs.writeFileSync(path.join(work, 'chart.robot.yaml'),
    `${crane.slice(0, from)}\nload:\n  frame: tool\n  max: 10 t\n  chart:\n    - [2.5 m, 10 t]\n    - [20 m, 10 t]\n    - [40 m, 5 t]\n${crane.slice(to)}`);
  fs.writeFileSync(path.join(work, 'swing-out.motion'), [
    'units length m;',
    'chain { move_to (z, max(z, 2 + goal(z))) };',
    'chain { move_to (x, 30) };',
    'chain { move_to (θ, goal(θ)) };',
    'chain { move_to (x, goal(x)) };',
    'which { transport: chain { move_to (z, 0.3 + goal(z)) }; default: chain { move_to (z, goal(z)) }; };', ''].join('\n'));
  const block = (id, mass, from_, to_) =>
    `  ${id}: {kind: block, box: [1, 1, 1], mass: ${mass}, delivery: "translate(${from_}, 0.5)", placement: "translate(${to_}, 0.5)", hold: "translate(0, 0, 0.5)"}\n`;
  const plan = 'plan: lift-colours\nlifts: {warning: 25 %, critical: 70 %}\nsite:\n  ground: {size: [100, 100]}\ncomponents:\n' +
    block('B-heavy', '6 t', '20, 0', '0, 20') + block('B-middle', '2 t', '-20, 0', '0, -20') + block('B-light', '1 t', '-14, -14', '14, -14') +
    'agents:\n  crane: {robot: chart.robot.yaml, behaviour: swing-out.motion, initial: {theta: 0, x: 20, z: 10}}\n' +
    'tasks:\n  - {id: T-heavy, component: B-heavy, robot: crane}\n  - {id: T-middle, component: B-middle, robot: crane}\n' +
    '  - {id: T-light, component: B-light, robot: crane}\n';
  const file = path.join(work, 'lift-colours.plan.yaml');
  fs.writeFileSync(file, plan);
  return file;
}

async function main() {
  const rubicon = path.resolve(options.rubicon);
  const run = path.join(work, 'run');
  h.rubicon(rubicon, ['simulate', writeInputs(), '-o', run, '--viewer', '-q']);
  const report = JSON.parse(fs.readFileSync(path.join(run, 'report.json'), 'utf8'));
  const flags = Object.fromEntries(report.tasks.map((t) => [t.component, t.lift.flag]));
  const browser = await h.launchChromium(need);
  try {
    const page = await h.openViewer(browser, run);
    await page.waitForFunction(() => window.rubiconViewer.frames() > 0);
    await api(page, (t) => window.rubiconViewer.seek(t), report.totals.makespan_s);
    const drawn = () => api(page, () => ['B-heavy', 'B-middle', 'B-light'].map((b) => window.rubiconViewer.drawnColour(b)));
    const byState = await drawn();

    await checks.check('the report flags the three lifts critical, warning and none', async () => {
      h.assert(flags['B-heavy'] === 'critical' && flags['B-middle'] === 'warning' && flags['B-light'] === 'none', `flags ${JSON.stringify(flags)}`);
    });

    await checks.check('colouring by lift share paints each component in its band, with a legend of the plan\'s lines', async () => {
      await page.selectOption('#colour-by', 'lift');
      h.assert(await api(page, () => window.rubiconViewer.colourBy()) === 'lift', 'the mode did not change');
      const got = await drawn();
      const want = [colours.critical, colours.warning, colours.none];
      h.assert(JSON.stringify(got) === JSON.stringify(want), `colours ${got}, expected ${want}`);
      const legend = await api(page, () => window.rubiconViewer.legend());
      for (const entry of ['up to 25%', 'warning: above 25%', 'critical: above 70%', 'no load chart'])
        h.assert(legend.includes(entry), `the legend has no '${entry}': ${legend}`);
    });

    await checks.check('the selected component still shows as selected, and its panel gives the worst point on the way', async () => {
      await api(page, () => window.rubiconViewer.setCamera('overview'));
      await page.click('#task-list li[data-task="0"]');
      const [heavy] = await drawn();
      h.assert(heavy !== colours.critical, 'the selected component kept its lift colour');
      const detail = await page.locator('#task-detail').textContent();
      h.assert(detail.includes('worst on the way30.00 m radius, chart 7.50 t, 80%'), `the panel reads: ${detail}`);
      h.assert(detail.includes('80% (critical)'), `the panel reads: ${detail}`);
      await page.click('#task-list li[data-task="2"]');
      const [again] = await drawn();
      h.assert(again === colours.critical, `deselected, the heavy block is ${again}`);
    });

    await checks.check('back to colouring by state, the components have their own colours again', async () => {
      await page.selectOption('#colour-by', 'state');
      await page.click('#task-list li[data-task="1"]');  // away from the light block, selected above
      const got = await drawn();
      h.assert(got[0] === byState[0] && got[2] === byState[2], `colours ${got}, by state ${byState}`);
      const legend = await api(page, () => window.rubiconViewer.legend());
      h.assert(legend.includes('in progress') && !legend.includes('no load chart'), `the legend is ${legend}`);
    });
    const errors = page.errors;
    await checks.check('the page reported no error', async () => h.assert(!errors.length, errors.join('\n')));
  } finally {
    await browser.close();
  }
}

h.runChecks(main, checks, work);
