// The viewer's time axis in dates (docs/viewer.md, "Charts"), in a real browser: the paper's panel
// on its calendar (scenes/calendar) shows its end as a date, and under the scrubber the charts'
// ticks (each midnight of its four days), May named, and the time outside working hours shaded,
// each where the scrubber puts that time; the same panel without a calendar has no such axis.
//
//   node calendar_axis_test.js --rubicon build/bin/rubicon --root . --node-modules build/render/viewer-npm/node_modules
'use strict';
const path = require('path');
const h = require('./harness.js');

const options = h.parseArguments(process.argv.slice(2), ['rubicon', 'root', 'node-modules']);
const need = h.packages(options['node-modules']);
const root = path.resolve(options.root);
const work = h.temporaryFolder('viewer-calendar-axis');
const checks = new h.Checks();
const api = (page, expression, arg) => page.evaluate(expression, arg);

async function main() {
  const rubicon = path.resolve(options.rubicon);
  const dated = path.join(work, 'dated'), plain = path.join(work, 'plain');
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/calendar/panel-shift.plan.yaml'), '-o', dated, '--viewer', '-q']);
  h.rubicon(rubicon, ['simulate', path.join(root, 'scenes/paper-panel/panel.plan.yaml'), '-o', plain, '--viewer', '-q']);
  const browser = await h.launchChromium(need);
  try {
    const page = await h.openViewer(browser, dated);
    await checks.check('the end of a calendar run is shown as its date too', async () => {
      const end = await page.textContent('#end');
      h.assert(end === '92:25:00 · Tue 2027-05-04 13:15 CEST', `the end reads '${end}'`);
    });
    await checks.check('under the scrubber: a tick at each midnight, May named, the non-working time shaded', async () => {
      const ticks = await page.locator('#scrubber-axis .tick').allTextContents();
      h.assert(JSON.stringify(ticks) === JSON.stringify(['Sat 01', 'Sun 02', 'Mon 03', 'Tue 04']), `ticks ${JSON.stringify(ticks)}`);
      const periods = await page.locator('#scrubber-axis .period').allTextContents();
      h.assert(JSON.stringify(periods) === JSON.stringify(['May 2027']), `periods ${JSON.stringify(periods)}`);
      h.assert(await page.locator('#scrubber-axis .off-shift').count() >= 3, 'no shading of the nights, the weekend and the holiday');
    });
    await checks.check('each tick stands where the scrubber puts its time', async () => {
      const [axis, tick, end] = await api(page, () => {
        const a = document.getElementById('scrubber-axis').getBoundingClientRect();
        const t = document.querySelector('#scrubber-axis .tick').getBoundingClientRect();
        return [{ left: a.left, width: a.width }, { centre: t.left + t.width / 2 }, window.rubiconViewer.end()];
      });
      // Saturday 00:00 is 7 h 10 min after Friday 16:50.
      h.near((tick.centre - axis.left) / axis.width, (7 * 3600 + 600) / end, 0.01, 'the first tick\'s place along the axis');
    });
    const errors = page.errors;
    await checks.check('the page reported no error', async () => h.assert(!errors.length, errors.join('\n')));

    const plainPage = await h.openViewer(browser, plain);
    await checks.check('a run without a calendar has no date axis and its end in process time alone', async () => {
      h.assert(await plainPage.locator('#scrubber-axis').count() === 0, 'a date axis without a calendar');
      const end = await plainPage.textContent('#end');
      h.assert(!end.includes('·'), `the end reads '${end}'`);
    });
  } finally {
    await browser.close();
  }
}

h.runChecks(main, checks, work);
