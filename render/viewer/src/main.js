// The viewer page: plays a run (data.js) in the 3D view with its controls, the task list, the
// Gantt chart and the running cost, all kept at one process time. docs/viewer.md describes the
// controls and `window.rubiconViewer`, the small API the browser tests drive it with.
import { SiteScene, stateColours } from './scene.js';
import { clock, costAt, dateOf, decode, grouped, statusAt } from './tracks.js';

const speeds = [1, 2, 5, 10, 20, 30, 60, 120, 300, 600, 1200, 1800, 3600, 7200];
const fastFactor = 10;  // fast play: ten times the chosen speed, without the robots
// Colouring by lift share: the bands of report.json's lift.flag, and the components no lift measured.
const liftColours = { none: '#59a14f', warning: '#f0a202', critical: '#d62728', unmeasured: '#a9adb2' };

function $(id) { return document.getElementById(id); }

function element(tag, attributes = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  for (const c of children) e.append(c);
  return e;
}

class Viewer {
  constructor(data) {
    this.data = data;
    this.end = Math.max(data.end, data.makespan, 1e-3);
    this.time = 0;
    this.playing = false;
    this.mode = 'play';  // or 'fast'
    this.frames = 0;
    this.selected = -1;
    this.robotsWanted = true;
    this.measuring = false;
    this.measurePoints = [];
    this.followedTask = -1;
    this.colourBy = 'state';  // or 'lift'

    this.scene = new SiteScene($('canvas-host'), data);
    this.buildBehaviour();
    this.buildControls();
    this.buildTaskList();
    this.buildFilters();
    this.buildLegend();
    this.buildPicking();
    this.buildCharts();
    window.addEventListener('resize', () => this.scene.resize());
    this.scene.resize();
    this.seek(0);
    this.last = performance.now();
    this.scene.renderer.setAnimationLoop((now) => this.frame(now));
  }

  // ---- time --------------------------------------------------------------------------------

  speed() { return Number($('speed').value) * (this.mode === 'fast' ? fastFactor : 1); }

  seek(time) {
    this.time = Math.min(Math.max(time, 0), this.end);
    this.scene.update(this.time);
    this.showTime();
  }

  frame(now) {
    const dt = Math.min(Math.max((now - this.last) / 1000, 0), 0.1);  // a stalled tab does not jump
    this.last = now;
    if (this.playing) {
      const next = this.time + dt * this.speed();
      if (next >= this.end) {
        this.seek(this.end);
        this.setPlaying(false);
      } else {
        this.seek(next);
      }
    }
    if (this.scene.dirty) {
      this.scene.render();
      ++this.frames;
    }
  }

  setPlaying(on, mode = this.mode) {
    this.playing = on;
    this.mode = mode;
    this.scene.setRobots(this.robotsWanted && this.mode !== 'fast');
    // The box says what is drawn: fast play hides the robots whatever it says.
    const robots = $('robots');
    robots.checked = this.scene.showRobots;
    robots.disabled = this.mode === 'fast';
    robots.parentElement.title = this.mode === 'fast' ? 'fast play hides the robots' : '';
    document.body.dataset.state = on ? mode : 'paused';
    $('status').textContent = on ? (mode === 'fast' ? `fast play ×${this.speed()}` : `playing ×${this.speed()}`) : 'paused';
    for (const id of ['play', 'fast']) $(id).classList.toggle('active', on && mode === id);
    $('pause').classList.toggle('active', !on);
  }

  play(mode) {
    if (this.time >= this.end) this.seek(0);
    this.setPlaying(true, mode);
  }

  stop() {
    this.setPlaying(false, 'play');
    this.deselect();
    this.seek(0);
  }

  // Jumps to where the next (or previous) component is placed.
  stepComponent(direction) {
    const placements = this.data.placements;
    const eps = 1e-6;
    let target;
    if (direction > 0) target = placements.find((p) => p.time > this.time + eps);
    else target = [...placements].reverse().find((p) => p.time < this.time - eps);
    if (target) {
      this.seek(target.time);
      const task = target.task;
      if (task >= 0 && task < this.data.tasks.length) this.select(task, false);
    } else if (direction < 0) {
      this.seek(0);
    } else {
      this.seek(this.end);
    }
  }

  showTime() {
    $('time').textContent = this.data.calendar ? `${clock(this.time)} · ${dateOf(this.data, this.time)}` : clock(this.time);
    const scrubber = $('scrubber');
    if (!this.scrubbing) scrubber.value = String(this.time);
    scrubber.style.setProperty('--progress', `${(100 * this.time) / this.end}%`);
    for (const svg of this.charts) {
      const x = svg.left + (Math.min(this.time, svg.end) / svg.end) * (svg.width - svg.left - svg.right);
      svg.playhead.setAttribute('x1', x.toFixed(2));
      svg.playhead.setAttribute('x2', x.toFixed(2));
      svg.playhead.setAttribute('visibility', 'visible');
    }
    $('cost-now').textContent = `${grouped(costAt(this.data.tasks, this.time))} ${this.data.currency}`;
    this.showRunning();
    this.showBehaviour();
  }

  // ---- behaviour (a run simulated with --trace) ----------------------------------------------

  // Each robot's runs of committed steps (data.trace.moves: [robot, task, phase, start ms, end ms,
  // line, column, command, by, steps, refused]), by start time.
  buildBehaviour() {
    const trace = this.data.trace;
    this.behaviour = null;
    if (!trace || !trace.moves.length) return;
    const byRobot = trace.scripts.map(() => []);
    for (const [robot, task, phase, start, end, line, column, command, by, steps, refused] of trace.moves)
      byRobot[robot].push({ robot, task, phase, start: start / 1000, end: end / 1000, line, column, command, by, steps, refused });
    const robotOf = new Map(trace.scripts.map((s, i) => [s.robot, i]));
    this.behaviour = { scripts: trace.scripts, byRobot, robotOf, shown: null };
    $('behaviour').hidden = false;
  }

  // The robot whose behaviour is shown: the selected task's, else the first robot task running.
  behaviourRobot() {
    const b = this.behaviour;
    const robotOfTask = (t) => (t && t.kind === 'robot' ? b.robotOf.get(t.agent) : undefined);
    const chosen = robotOfTask(this.data.tasks[this.selected]);
    if (chosen !== undefined) return chosen;
    for (const t of this.data.tasks) if (t.start <= this.time && this.time < t.end && robotOfTask(t) !== undefined) return robotOfTask(t);
    return 0;
  }

  // The last run of steps the robot began at or before now.
  behaviourMove(robot) {
    const moves = this.behaviour.byRobot[robot];
    let lo = 0, hi = moves.length;  // the first move that starts after now
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (moves[mid].start <= this.time + 1e-9) lo = mid + 1;
      else hi = mid;
    }
    return lo > 0 ? moves[lo - 1] : null;
  }

  showBehaviour() {
    const b = this.behaviour;
    if (!b) return;
    const robot = this.behaviourRobot();
    const move = this.behaviourMove(robot);
    const key = `${robot}:${move ? `${move.task}:${move.start}` : '-'}`;
    if (b.shown === key) return;
    b.shown = key;
    b.current = move;
    const script = b.scripts[robot];
    const task = move ? this.data.tasks[move.task] : null;
    $('behaviour-what').textContent = `${script.robot} · ${script.behaviour}`;
    const moveBox = $('behaviour-move');
    moveBox.replaceChildren();
    if (!move) {
      moveBox.textContent = 'not moved yet';
    } else {
      const who = move.by === 'planner' ? ' (the planner\'s way)' : move.by === 'giving_way' ? ' (giving way)' : '';
      moveBox.append(`${task ? task.id : '?'} · ${move.phase} · `,
        move.line ? element('code', { textContent: `${move.line}:${move.column} ${move.command}` }) : element('code', { textContent: move.by === 'planner' ? "the planner's way" : 'a step back along its way' }),
        `${who} · ${move.steps} step${move.steps === 1 ? '' : 's'}${this.time > move.end ? ' (then still)' : ''}`);
    }
    $('behaviour-refused').textContent = move && move.refused ? `refused just before:\n${move.refused}` : '';
    // The script beside it: the line that moved the robot, and the lines refused just before.
    const refusedLines = new Set();
    if (move && move.refused) for (const m of move.refused.matchAll(/(?:^|\n)\d+ x (\d+):\d+ /g)) refusedLines.add(Number(m[1]));
    const pre = $('behaviour-script');
    if (pre.dataset.robot !== String(robot)) {
      pre.replaceChildren(...script.text.split('\n').map((text, i) => element('span', { 'data-line': String(i + 1), textContent: text || ' ' })));
      pre.dataset.robot = String(robot);
    }
    pre.querySelectorAll('span.now, span.refused').forEach((s) => s.classList.remove('now', 'refused'));
    for (const line of refusedLines) pre.children[line - 1]?.classList.add('refused');
    const now = move && move.line ? pre.children[move.line - 1] : null;
    if (now) {
      now.classList.add('now');
      const top = now.offsetTop - pre.clientHeight / 2;
      if (pre.clientHeight) pre.scrollTop = Math.max(0, top);
    }
  }

  showRunning() {
    const running = [];
    let first = -1;
    this.data.tasks.forEach((t, i) => {
      const on = t.feasible && t.start <= this.time && this.time < t.end;
      if (on) {
        running.push(t);
        if (first < 0 && !this.items[i].li.classList.contains('filtered')) first = i;
      }
      const item = this.items[i];
      if (item.running !== on) {
        item.running = on;
        item.li.classList.toggle('running', on);
      }
    });
    const overlay = $('running');
    const text = running.length
      ? running.slice(0, 4).map((t) => `${t.id}${t.component ? ` · ${t.component}` : ''} (${[t.agent, t.crew].filter(Boolean).join(', ')})`).join('\n') +
        (running.length > 4 ? `\n… and ${running.length - 4} more` : '')
      : this.time >= this.end ? 'done' : 'no task running';
    if (overlay.textContent !== text) overlay.textContent = text;
    // The list follows playback: the first task running now is kept in view.
    if (this.playing && first >= 0 && first !== this.followedTask) this.scrollToTask(first);
    this.followedTask = first;
  }

  scrollToTask(index) {
    const li = this.items[index].li, list = $('task-list');
    const top = li.offsetTop - list.offsetTop, bottom = top + li.offsetHeight;
    if (top < list.scrollTop) list.scrollTop = top;
    else if (bottom > list.scrollTop + list.clientHeight) list.scrollTop = bottom - list.clientHeight;
  }

  // ---- controls ----------------------------------------------------------------------------

  buildControls() {
    const select = $('speed');
    const wanted = this.end / 90;  // the whole run in about a minute and a half
    let chosen = speeds[speeds.length - 1];
    for (const s of speeds) if (s >= wanted) { chosen = s; break; }
    for (const s of speeds) select.append(element('option', { value: String(s), textContent: `×${s}`, selected: s === chosen }));
    select.addEventListener('change', () => this.setPlaying(this.playing));

    $('play').addEventListener('click', () => this.play('play'));
    $('fast').addEventListener('click', () => this.play('fast'));
    $('pause').addEventListener('click', () => this.setPlaying(false));
    $('stop').addEventListener('click', () => this.stop());
    $('next').addEventListener('click', () => this.stepComponent(1));
    $('prev').addEventListener('click', () => this.stepComponent(-1));
    $('grid').addEventListener('change', (e) => this.scene.setGrid(e.target.checked));
    $('robots').addEventListener('change', (e) => {
      this.robotsWanted = e.target.checked;
      this.scene.setRobots(this.robotsWanted && this.mode !== 'fast');
    });
    $('reset-view').addEventListener('click', () => this.setCamera('overview'));
    $('camera').addEventListener('change', (e) => this.setCamera(e.target.value));
    $('planned').addEventListener('change', (e) => this.scene.setPlanned(e.target.checked));
    $('colour-by').addEventListener('change', (e) => this.setColourBy(e.target.value));
    $('measure').addEventListener('click', () => this.setMeasuring(!this.measuring));
    this.scene.controls.addEventListener('start', () => { if (this.scene.cameraMode === 'free') $('camera').value = 'free'; });

    const scrubber = $('scrubber');
    scrubber.max = String(this.end);
    scrubber.step = 'any';
    scrubber.addEventListener('input', () => {
      this.scrubbing = true;
      this.seek(Number(scrubber.value));
      this.scrubbing = false;
    });
    $('end').textContent = this.data.calendar ? `${clock(this.end)} · ${dateOf(this.data, this.end)}` : clock(this.end);
    if (this.data.calendar && this.data.calendar.axis) this.buildCalendarAxis(scrubber, this.data.calendar.axis);

    window.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
      if (e.key === ' ') { e.preventDefault(); this.playing ? this.setPlaying(false) : this.play('play'); }
      else if (e.key === 'ArrowRight') this.stepComponent(1);
      else if (e.key === 'ArrowLeft') this.stepComponent(-1);
      else if (e.key === 'f') this.play('fast');
      else if (e.key === 'g') { $('grid').checked = !$('grid').checked; this.scene.setGrid($('grid').checked); }
    });
    this.setPlaying(false);
  }

  // Under the scrubber, for a run with a calendar: the charts' ticks (times of day, days or Mondays)
  // and the time outside working hours shaded, from data.calendar.axis (docs/viewer.md).
  buildCalendarAxis(scrubber, axis) {
    const at = (t) => (100 * Math.min(Math.max(t, 0), this.end)) / this.end;
    const timeline = element('div', { class: 'timeline' });
    scrubber.replaceWith(timeline);
    const marks = element('div', { id: 'scrubber-axis', class: 'scrubber-axis' });
    for (const [from, to] of axis.off_shift) {
      marks.append(element('span', { class: 'off-shift', style: `left: ${at(from)}%; width: ${at(to) - at(from)}%` }));
    }
    for (const [t, label] of axis.ticks) marks.append(element('span', { class: 'tick', style: `left: ${at(t)}%`, textContent: label }));
    for (const [t, label] of axis.periods) marks.append(element('span', { class: 'period', style: `left: ${at(t)}%`, textContent: label }));
    timeline.append(scrubber, marks);
  }

  buildTaskList() {
    const list = $('task-list');
    this.items = this.data.tasks.map((t, i) => {
      const li = element('li', { class: t.feasible ? 'task feasible' : 'task rejected', tabIndex: 0, 'data-task': String(i), title: t.feasible ? '' : t.reason },
        element('span', { class: 'id', textContent: t.id }),
        element('span', { class: 'what', textContent: [t.component, t.agent, t.crew].filter(Boolean).join(' · ') }),
        element('span', { class: 'when', textContent: clock(t.start) }));
      const pick = () => this.select(i, true);
      li.addEventListener('click', pick);
      li.addEventListener('keydown', (e) => { if (e.key === 'Enter') pick(); });
      list.append(li);
      return { li, running: false };
    });
    const rejected = this.data.tasks.filter((t) => !t.feasible).length;
    $('task-count').textContent = `${this.data.tasks.length} tasks${rejected ? `, ${rejected} rejected` : ''}`;
  }

  setCamera(mode) {
    $('camera').value = mode;
    this.scene.setCameraMode(mode);
  }

  setMeasuring(on) {
    this.measuring = on;
    this.measurePoints = [];
    this.scene.setMeasure([]);
    $('measure').classList.toggle('active', on);
    const readout = $('measure-readout');
    readout.hidden = !on;
    readout.textContent = on ? 'measure: click the first point' : '';
  }

  measureAt(x, y) {
    const hit = this.scene.pick(x, y, 'surfaces');
    if (!hit) return;
    if (this.measurePoints.length >= 2) this.measurePoints = [];
    this.measurePoints.push(hit.point);
    this.scene.setMeasure(this.measurePoints);
    const [a, b] = this.measurePoints;
    $('measure-readout').textContent = b
      ? `${Math.hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]).toFixed(2)} m (horizontal ${Math.hypot(b[0] - a[0], b[1] - a[1]).toFixed(2)} m, vertical ${(b[2] - a[2]).toFixed(2)} m)`
      : 'measure: click the second point';
  }

  // A click on the 3D view (not a drag): measures, or picks the component under it and shows the
  // task that places it (a robot part: the robot's task running now).
  buildPicking() {
    const canvas = this.scene.renderer.domElement;
    let down = null;
    canvas.addEventListener('pointerdown', (e) => { down = e.button === 0 ? [e.clientX, e.clientY] : null; });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      down = null;
      const box = canvas.getBoundingClientRect();
      const x = e.clientX - box.left, y = e.clientY - box.top;
      if (this.measuring) { this.measureAt(x, y); return; }
      const hit = this.scene.pick(x, y);
      const body = hit ? this.data.bodies[hit.body] : null;
      const task = !body ? -1
        : body.kind === 'component' ? this.taskOfComponent(body.index)
          : this.data.tasks.findIndex((t) => t.agent === body.owner && t.start <= this.time && this.time < t.end);
      if (task >= 0) this.select(task, false);
      else this.deselect();
    });
  }

  // How far from its robot's base (the robot's first part, where a tower crane slews) the task
  // set its component down, horizontally, in metres: a lift figure the replay gives (the load's
  // mass and the load chart are not in the run folder). Null for a task that placed nothing.
  reachOf(task) {
    const body = task.body >= 0 ? this.data.bodies[task.body] : null;
    if (!body || body.placedTime === undefined || !body.motion || task.kind !== 'robot') return null;
    const base = this.data.bodies.find((b) => b.owner === task.agent && b.kind === 'robot_part');
    if (!base || !base.motion) return null;
    const at = { p: new Float64Array(3), q: new Float64Array(4), e: new Float64Array(3) };
    const placed = { p: new Float64Array(3), q: new Float64Array(4), e: new Float64Array(3) };
    base.motion.sample(body.placedTime, at);
    body.motion.sample(body.placedTime, placed);
    return Math.hypot(placed.p[0] - at.p[0], placed.p[1] - at.p[1]);
  }

  // The task that placed a component last (a pallet is staged, then lifted), else the first on it.
  taskOfComponent(bodyIndex) {
    const placed = this.data.placements.filter((p) => p.body === bodyIndex);
    if (placed.length) return placed[placed.length - 1].task;
    return this.data.tasks.findIndex((t) => t.body === bodyIndex);
  }

  deselect() {
    if (this.selected >= 0) this.items[this.selected].li.classList.remove('selected');
    this.selected = -1;
    this.scene.setHighlight(-1);
    const detail = $('task-detail');
    detail.replaceChildren();
    detail.hidden = true;
    this.showBehaviour();
  }

  // ---- search, filters and the legend ------------------------------------------------------

  buildFilters() {
    const tasks = this.data.tasks, bodies = this.data.bodies;
    const ids = $('ids');
    for (const t of tasks) {
      ids.append(element('option', { value: t.id }));
      if (t.component) ids.append(element('option', { value: t.component }));
    }
    const search = $('search');
    search.addEventListener('keydown', (e) => { if (e.key === 'Enter') this.search(search.value); });
    search.addEventListener('change', () => this.search(search.value));
    for (let f = 0; f < this.scene.floors; ++f) $('floor').append(element('option', { value: String(f), textContent: `floor ${f + 1}` }));
    const kinds = [...new Set(bodies.filter((b) => b.kind === 'component' && b.componentKind !== 'ground').map((b) => b.componentKind))].sort();
    for (const k of kinds) $('kind').append(element('option', { value: k, textContent: k.replace(/_/g, ' ') }));
    for (const a of this.data.agents) $('agent').append(element('option', { value: a.id, textContent: a.id }));
    for (const id of ['floor', 'isolate', 'kind', 'agent']) $(id).addEventListener('change', () => this.applyFilters());
  }

  // Finds a task by its id or its component's (exact, any case; else the first containing the
  // text), selects it and goes to its start.
  search(text) {
    const q = text.trim().toLowerCase();
    const input = $('search'), result = $('search-result');
    if (!q) { input.classList.remove('notfound'); result.hidden = true; return; }
    const tasks = this.data.tasks;
    const exact = (s) => s && s.toLowerCase() === q;
    const contains = (s) => s && s.toLowerCase().includes(q);
    let i = tasks.findIndex((t) => exact(t.id) || exact(t.component));
    if (i < 0) i = tasks.findIndex((t) => contains(t.id) || contains(t.component));
    input.classList.toggle('notfound', i < 0);
    result.hidden = i >= 0;
    result.textContent = i < 0 ? `no task or component '${text.trim()}'` : '';
    if (i >= 0) this.select(i, true);
  }

  // What the filters keep: a component by its floor (up to the chosen one, or only it with
  // isolate), its kind and the agents of the tasks that move it; a task by its component's floor
  // and kind, and by its own agent and crew.
  filters() {
    const floor = $('floor').value === '' ? null : Number($('floor').value);
    return { floor, isolate: $('isolate').checked, kind: $('kind').value || null, agent: $('agent').value || null };
  }

  keepsBody(body, f = this.filters()) {
    if (f.floor !== null && (f.isolate ? body.floor !== f.floor : body.floor > f.floor || body.floor < 0)) return false;
    if (f.kind !== null && body.componentKind !== f.kind) return false;
    if (f.agent !== null && !this.data.tasks.some((t) => t.body === body.index && (t.agent === f.agent || t.crew === f.agent))) return false;
    return true;
  }

  keepsTask(t, f = this.filters()) {
    if (f.agent !== null && t.agent !== f.agent && t.crew !== f.agent) return false;
    if (t.body >= 0) return this.keepsBody(this.data.bodies[t.body], { ...f, agent: null });
    return f.floor === null && f.kind === null;
  }

  applyFilters() {
    const f = this.filters();
    this.scene.setFilter((body) => this.keepsBody(body, f));
    let shown = 0;
    this.data.tasks.forEach((t, i) => {
      const keep = this.keepsTask(t, f);
      if (keep) ++shown;
      this.items[i].li.classList.toggle('filtered', !keep);
    });
    const rejected = this.data.tasks.filter((t) => !t.feasible).length;
    $('task-count').textContent = `${shown === this.data.tasks.length ? '' : `${shown} of `}${this.data.tasks.length} tasks${rejected ? `, ${rejected} rejected` : ''}`;
    this.followedTask = -1;
    this.showRunning();
  }

  // Components coloured by the largest share of the load chart a lift of theirs used, in the
  // bands of the plan's flags (report.json's lift.flag; docs/viewer.md, "Colours"), or by state.
  setColourBy(mode) {
    $('colour-by').value = mode;
    this.colourBy = mode;
    let colours = null;
    if (mode === 'lift') {
      const rank = { none: 1, warning: 2, critical: 3 };
      const worst = new Map();
      for (const t of this.data.tasks)
        if (t.body >= 0 && t.lift && (rank[t.lift.flag] || 0) > (worst.get(t.body) || 0)) worst.set(t.body, rank[t.lift.flag] || 0);
      colours = new Map();
      for (const b of this.data.bodies)
        if (b.kind === 'component' && b.componentKind !== 'ground') colours.set(b.index, liftColours[['unmeasured', 'none', 'warning', 'critical'][worst.get(b.index) || 0]]);
    }
    this.scene.setColourOverride(colours);
    this.buildLegend();
  }

  buildLegend() {
    const legend = $('legend');
    legend.replaceChildren();
    const entry = (colour, label, ghost = false) =>
      legend.append(element('div', { class: 'entry' }, element('span', { class: ghost ? 'swatch ghost' : 'swatch', style: `background:${colour}` }), label));
    legend.append(element('h3', { textContent: 'components' }));
    entry(stateColours.planned, 'planned', true);
    if (this.colourBy === 'lift') {
      const { warning, critical } = this.data.lifts || { warning: 0.75, critical: 0.9 };
      const pct = (v) => `${+(100 * v).toFixed(2)}%`;
      entry(stateColours.selected, 'selected');
      legend.append(element('h3', { textContent: 'largest share of the load chart' }));
      entry(liftColours.none, `up to ${pct(warning)}`);
      entry(liftColours.warning, `warning: above ${pct(warning)}`);
      entry(liftColours.critical, `critical: above ${pct(critical)}`);
      entry(liftColours.unmeasured, 'no load chart');
      return;
    }
    entry(stateColours.progress, 'in progress');
    entry(stateColours.selected, 'selected');
    const seen = new Map();
    for (const b of this.data.bodies)
      if (b.kind === 'component' && b.componentKind !== 'ground' && !seen.has(b.componentKind)) seen.set(b.componentKind, b.colour);
    const hex = (c) => `#${c.map((v) => Math.round(Math.min(Math.max(v, 0), 1) * 255).toString(16).padStart(2, '0')).join('')}`;
    for (const [kind, colour] of [...seen].sort((a, b) => a[0].localeCompare(b[0]))) entry(hex(colour), `placed: ${kind.replace(/_/g, ' ')}`);
  }

  // Selects a task: shows what it is (and why it was rejected), highlights its component and,
  // with `jump`, goes to its start. The list scrolls to it.
  select(index, jump) {
    const t = this.data.tasks[index];
    if (!t) return;
    if (this.selected >= 0) this.items[this.selected].li.classList.remove('selected');
    this.selected = index;
    this.items[index].li.classList.add('selected');
    this.scrollToTask(index);
    if (jump) this.seek(t.start);
    this.scene.setHighlight(t.body);
    const detail = $('task-detail');
    detail.replaceChildren();
    detail.className = t.feasible ? 'detail feasible' : 'detail rejected';
    const row = (k, v) => detail.append(element('div', { class: 'row' }, element('span', { class: 'k', textContent: k }), element('span', { class: 'v', textContent: v })));
    detail.append(element('div', { class: 'title', textContent: `${t.id}${t.component ? ` · ${t.component}` : ''}` }));
    row('agent', [t.agent, t.crew].filter(Boolean).join(', ') || '—');
    const body = t.body >= 0 ? this.data.bodies[t.body] : null;
    if (body) row('component', `${body.componentKind.replace(/_/g, ' ')}${body.floor >= 0 ? ` · floor ${body.floor + 1}` : ''}`);
    // The lift against the robot's load chart (report.json's "lift"), rejected or not: an
    // over-capacity task shows how far over it is.
    const liftRows = () => {
      if (!t.lift) return;
      const tonnes = (kg) => `${(kg / 1000).toFixed(2)} t`;
      row('load', `${tonnes(t.lift.load_kg)}${t.lift.rigging_mass_kg > 0 ? ` (${tonnes(t.lift.rigging_mass_kg)} of it rigging)` : ''}`);
      const share = (s) => (s === null || s === undefined ? 'beyond the chart' : `${(100 * s).toFixed(0)}%`);
      row('pick-up', `${t.lift.pick_up_radius_m.toFixed(2)} m radius, chart ${tonnes(t.lift.pick_up_capacity_kg)}`);
      if (t.lift.path_worst_radius_m !== null && t.lift.path_worst_radius_m !== undefined)
        row('worst on the way', `${t.lift.path_worst_radius_m.toFixed(2)} m radius, chart ${tonnes(t.lift.path_worst_capacity_kg)}, ${share(t.lift.path_worst_share)}`);
      row('set-down', `${t.lift.set_down_radius_m.toFixed(2)} m radius, chart ${tonnes(t.lift.set_down_capacity_kg)}`);
      row('chart used', `${share(t.lift.chart_share)}${t.lift.flag && t.lift.flag !== 'none' ? ` (${t.lift.flag})` : ''}`);
    };
    if (t.feasible) {
      row('time', `${clock(t.start)} – ${clock(t.end)} (${clock(t.end - t.start)})`);
      if (body && body.placedTime !== undefined) row('placed', clock(body.placedTime));
      const reach = this.reachOf(t);
      if (reach !== null) row('reach', `${reach.toFixed(2)} m from ${t.agent}'s base`);
      liftRows();
      for (const [name, start, end] of t.phases) if (end > start) row(name.replace(/_/g, ' '), `${clock(start)} – ${clock(end)}`);
      row('cost', `${grouped(t.cost)} ${this.data.currency}`);
      if (t.steps) row('steps', String(t.steps));
      if (t.movedBy) row('moved by', t.movedBy);
      if (t.waited > 0) row('waited', `${t.waited.toFixed(0)} s`);
    } else {
      row('rejected', `at ${clock(t.start)}: ${t.reasonCode}`);
      liftRows();
      detail.append(element('div', { class: 'reason', id: 'reason', textContent: t.reason }));
    }
    detail.hidden = false;
    this.showBehaviour();
  }

  buildCharts() {
    this.charts = [];
    for (const svg of document.querySelectorAll('#gantt svg, #cost svg')) {
      const chart = {
        svg,
        left: Number(svg.dataset.left), right: Number(svg.dataset.right), width: Number(svg.dataset.width), end: Number(svg.dataset.end) || 1,
        playhead: svg.querySelector('.playhead'),
      };
      this.charts.push(chart);
      // A click on a bar goes to its task; anywhere else, to the time under the pointer.
      svg.addEventListener('click', (e) => {
        const bar = e.target.closest('.bar');
        if (bar) { this.select(Number(bar.dataset.task), true); return; }
        const point = svg.createSVGPoint();
        point.x = e.clientX;
        point.y = e.clientY;
        const local = point.matrixTransform(svg.getScreenCTM().inverse());
        const f = (local.x - chart.left) / (chart.width - chart.left - chart.right);
        if (f >= 0 && f <= 1) this.seek(f * chart.end);
      });
    }
  }
}

function start() {
  let viewer;
  try {
    const data = decode(window.RUBICON_VIEWER_DATA);
    viewer = new Viewer(data);
  } catch (error) {
    const box = $('failure');
    box.hidden = false;
    box.textContent = `The viewer cannot start: ${error.message}. It needs WebGL 2 and the data.js beside index.html.`;
    window.rubiconViewer = { ready: false, error: String(error.message) };
    throw error;
  }
  // The page's state, for the browser tests (tests/viewer) and for the curious.
  const bodyOf = (name) => {
    const i = viewer.data.bodyByName.get(name);
    if (i === undefined) throw new Error(`no body '${name}'`);
    return viewer.data.bodies[i];
  };
  window.rubiconViewer = {
    ready: true,
    time: () => viewer.time,
    end: () => viewer.end,
    isPlaying: () => viewer.playing,
    mode: () => viewer.mode,
    speed: () => viewer.speed(),
    frames: () => viewer.frames,
    drawCalls: () => viewer.scene.drawCalls,
    seek: (t) => viewer.seek(t),
    bodyPosition: (name) => Array.from(bodyOf(name).p),
    bodyVisible: (name) => {
      const b = bodyOf(name);
      const groupShown = b.slots.every((s) => s.group.instanced.visible);
      return Boolean(b.drawnVisible) && groupShown;
    },
    robotsShown: () => viewer.scene.showRobots,
    // The 4D tools: a component's state and floor, the camera preset, the measure, the filters.
    status: (name) => (bodyOf(name).drawnState === 'selected' ? 'selected' : statusAt(bodyOf(name), viewer.time)),
    floorOf: (name) => bodyOf(name).floor,
    reach: (taskId) => viewer.reachOf(viewer.data.tasks.find((t) => t.id === taskId)),
    floors: () => viewer.scene.floors,
    cameraMode: () => viewer.scene.cameraMode,
    background: () => `#${viewer.scene.scene.background.getHexString()}`,
    setCamera: (mode) => viewer.setCamera(mode),
    // Where a point of the site (or a body's origin, by name) is on the page, in CSS pixels.
    screenPoint: (point) => {
      const p = typeof point === 'string' ? Array.from(bodyOf(point).p) : point;
      const [x, y] = viewer.scene.screenPoint(p);
      const box = viewer.scene.renderer.domElement.getBoundingClientRect();
      return [box.left + x, box.top + y];
    },
    pick: (x, y) => {
      const box = viewer.scene.renderer.domElement.getBoundingClientRect();
      const hit = viewer.scene.pick(x - box.left, y - box.top, 'surfaces');
      return hit && { body: hit.body >= 0 ? viewer.data.bodies[hit.body].name : null, point: hit.point };
    },
    measure: () => ({ on: viewer.measuring, points: viewer.measurePoints.map((p) => [...p]), text: document.getElementById('measure-readout').textContent }),
    shownTasks: () => viewer.data.tasks.filter((t, i) => !viewer.items[i].li.classList.contains('filtered')).map((t) => t.id),
    componentShown: (name) => Boolean(bodyOf(name).drawnVisible) || Boolean(bodyOf(name).drawnGhost),
    camera: () => ({ position: viewer.scene.camera.position.toArray(), target: viewer.scene.controls.target.toArray() }),
    gridShown: () => viewer.scene.grid.visible,
    colourBy: () => viewer.colourBy,
    setColourBy: (mode) => viewer.setColourBy(mode),
    drawnColour: (name) => viewer.scene.drawnColour(bodyOf(name)),
    legend: () => [...document.querySelectorAll('#legend .entry')].map((e) => e.textContent),
    selectedTask: () => (viewer.selected >= 0 ? viewer.data.tasks[viewer.selected].id : null),
    // What the behaviour panel shows now (null without a trace): the move on screen and the lines marked.
    behaviour: () => {
      const b = viewer.behaviour;
      if (!b) return null;
      const m = b.current;
      const pre = document.getElementById('behaviour-script');
      return {
        robot: b.scripts[viewer.behaviourRobot()].robot,
        task: m ? viewer.data.tasks[m.task].id : null,
        phase: m ? m.phase : null,
        line: m ? m.line : 0,
        command: m ? m.command : null,
        refused: m ? m.refused : '',
        marked: [...pre.querySelectorAll('span.now')].map((s) => s.textContent),
        refusedLines: [...pre.querySelectorAll('span.refused')].map((s) => Number(s.dataset.line)),
      };
    },
    placements: () => viewer.data.placements.map((p) => ({ ...p, body: viewer.data.bodies[p.body].name })),
    tasks: () => viewer.data.tasks.map((t) => ({ id: t.id, start: t.start, end: t.end, feasible: t.feasible })),
    // Milliseconds that placing every body at `time` and drawing the picture take (the drawing
    // waited for with a one-pixel read-back): where a frame's time goes.
    profile: (time) => {
      const gl = viewer.scene.renderer.getContext();
      const pixel = new Uint8Array(4);
      const t0 = performance.now();
      viewer.scene.update(time);
      const t1 = performance.now();
      viewer.scene.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      const t2 = performance.now();
      const { triangles, calls } = viewer.scene.renderer.info.render;
      return { update: t1 - t0, render: t2 - t1, triangles, calls };
    },
  };
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
