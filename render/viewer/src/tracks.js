// The run's data (data.js, docs/viewer.md) decoded into typed arrays, and each body's pose and
// visibility at a time. Nothing here touches three.js or the page.

// Undoes the delta-coding of `columns` interleaved columns: each number after the first of its
// column is the difference from the one before.
function undelta(values, columns, scale) {
  const out = new Float64Array(values.length);
  const last = new Array(columns).fill(0);
  for (let i = 0; i < values.length; ++i) {
    const c = i % columns;
    last[c] += values[i];
    out[i] = last[c] * scale;
  }
  return out;
}

// A body's keyframes: times (s), positions (m), quaternions (x, y, z, w) or a rope's other end.
export class Track {
  constructor(json, rope) {
    this.rope = rope;
    this.t = undelta(json.t, 1, 1e-3);
    this.p = undelta(json.p, 3, 1e-3);
    if (rope) this.e = undelta(json.e, 3, 1e-3);
    else {
      this.q = undelta(json.q, 4, 1e-4);
      for (let k = 0; k < this.t.length; ++k) {  // quantised: back to unit length
        const i = 4 * k;
        const n = Math.hypot(this.q[i], this.q[i + 1], this.q[i + 2], this.q[i + 3]) || 1;
        for (let c = 0; c < 4; ++c) this.q[i + c] /= n;
      }
    }
    this.count = this.t.length;
    this.first = this.t[0];
    this.last = this.t[this.count - 1];
  }

  // The index k of the segment [t[k], t[k + 1]) holding `time`: -1 before the first key, and
  // count - 1 at or after the last.
  segment(time) {
    const t = this.t;
    if (time < t[0]) return -1;
    if (time >= t[this.count - 1]) return this.count - 1;
    let lo = 0, hi = this.count - 1;  // t[lo] <= time < t[hi]
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid; else hi = mid;
    }
    return lo;
  }

  // Writes the pose at `time` into out: {p: [x, y, z], q: [x, y, z, w]} or, for ropes, {p, e}.
  sample(time, out) {
    const k = this.segment(time);
    const a = Math.max(k, 0);
    const b = k >= 0 && k < this.count - 1 ? k + 1 : a;
    const span = this.t[b] - this.t[a];
    const f = span > 0 ? Math.min(Math.max((time - this.t[a]) / span, 0), 1) : 0;
    for (let c = 0; c < 3; ++c) out.p[c] = this.p[3 * a + c] + f * (this.p[3 * b + c] - this.p[3 * a + c]);
    if (this.rope) {
      for (let c = 0; c < 3; ++c) out.e[c] = this.e[3 * a + c] + f * (this.e[3 * b + c] - this.e[3 * a + c]);
    } else {
      slerp(this.q, 4 * a, 4 * b, f, out.q);
    }
    return k;
  }
}

// Spherical interpolation between the quaternions at offsets i and j of q, by f, into out.
export function slerp(q, i, j, f, out) {
  let x = q[j], y = q[j + 1], z = q[j + 2], w = q[j + 3];
  let cos = q[i] * x + q[i + 1] * y + q[i + 2] * z + q[i + 3] * w;
  if (cos < 0) { cos = -cos; x = -x; y = -y; z = -z; w = -w; }
  let s0 = 1 - f, s1 = f;
  if (cos < 0.9995) {
    const angle = Math.acos(Math.min(cos, 1));
    const sin = Math.sin(angle);
    s0 = Math.sin((1 - f) * angle) / sin;
    s1 = Math.sin(f * angle) / sin;
  }
  out[0] = s0 * q[i] + s1 * x;
  out[1] = s0 * q[i + 1] + s1 * y;
  out[2] = s0 * q[i + 2] + s1 * z;
  out[3] = s0 * q[i + 3] + s1 * w;
  const n = Math.hypot(out[0], out[1], out[2], out[3]) || 1;
  for (let c = 0; c < 4; ++c) out[c] /= n;
}

// Whether a body is shown at `time`: `shown` at the start, flipped at each toggle time.
export function visibleAt(body, time) {
  const toggles = body.toggles;
  if (!toggles) return body.shown;
  let lo = 0, hi = toggles.length;  // the number of toggles at or before time
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (toggles[mid] <= time) lo = mid + 1; else hi = mid;
  }
  return lo % 2 === 1 ? !body.shown : body.shown;
}

// A component's state at `time` (docs/viewer.md, "Colours"): 'planned' before it is delivered
// (where it will be placed), 'progress' from its delivery to its placement, 'placed' after, and
// 'none' where it is gone (its task rejected) or was never placed. `placedTime` is its
// component_placed event's (undefined if it has none).
export function statusAt(body, time) {
  const visible = visibleAt(body, time);
  const placed = body.placedTime;
  if (placed === undefined) return visible ? 'placed' : 'none';
  if (time >= placed) return visible ? 'placed' : 'none';
  return visible ? 'progress' : 'planned';
}

// The data with its tracks decoded (in place: bodies gain `motion`, toggles in seconds).
export function decode(data) {
  if (!data || data.format !== 'rubicon viewer 1') throw new Error('data.js is not a rubicon viewer 1 file');
  for (const body of data.bodies) {
    body.rope = body.kind === 'rope';
    body.robot = body.kind === 'robot_part' || body.rope;
    body.motion = body.track ? new Track(body.track, body.rope) : null;
    if (body.toggles) body.toggles = body.toggles.map((ms) => ms / 1000);
    delete body.track;
  }
  data.placements = data.placements.map(([ms, task, body]) => ({ time: ms / 1000, task, body }));
  data.bodyByName = new Map();
  data.bodies.forEach((b, i) => { if (!data.bodyByName.has(b.name)) data.bodyByName.set(b.name, i); });
  return data;
}

// The running cost at a time: each task's cost spread over its duration.
export function costAt(tasks, time) {
  let cost = 0;
  for (const t of tasks) {
    if (time < t.start) continue;
    if (time >= t.end || t.end <= t.start) cost += t.cost;
    else cost += (t.cost * (time - t.start)) / (t.end - t.start);
  }
  return cost;
}

// "1:02:03" for 3723 s.
export function clock(seconds) {
  const s = Math.round(Math.max(0, seconds));
  const h = Math.floor(s / 3600), m = Math.floor(s / 60) % 60, r = s % 60;
  return `${h}:${String(m).padStart(2, '0')}:${String(r).padStart(2, '0')}`;
}

// The local date and time of a run's second, "Fri 2027-04-30 16:50 CEST", where the plan has a
// calendar (data.calendar: second 0 in UTC, and the zone); '' otherwise.
export function dateOf(data, seconds) {
  if (!data.calendar) return '';
  const format = new Intl.DateTimeFormat('en-GB', {
    timeZone: data.calendar.time_zone, weekday: 'short', year: 'numeric', month: '2-digit', day: '2-digit',
    hour: '2-digit', minute: '2-digit', hourCycle: 'h23', timeZoneName: 'short',
  });
  const parts = Object.fromEntries(format.formatToParts(new Date((data.calendar.start_utc_s + seconds) * 1000)).map((p) => [p.type, p.value]));
  return `${parts.weekday} ${parts.year}-${parts.month}-${parts.day} ${parts.hour}:${parts.minute} ${parts.timeZoneName}`;
}

// 12345.6 -> "12,346"
export function grouped(amount) {
  return Math.round(amount).toLocaleString('en-US');
}
