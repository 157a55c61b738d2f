"""The package against a run rubicon makes here: the paper's panel simulated, and its viewer data
(`rubicon view`) for the poses rubicon itself reads from the replay.

Needs RUBICON_PROGRAM (the rubicon program) and RUBICON_SOURCE_ROOT (the repository), as ctest
gives them (tests/CMakeLists.txt)."""

import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

from rubicon_results import FormatError, ReplayState, read_replay, read_report, read_run, read_timeline

RUN = None  # the run folder, made once for every test here
VIEW = None  # its viewer folder
_WORK = None


def setUpModule():
    global RUN, VIEW, _WORK
    program, root = os.environ.get("RUBICON_PROGRAM"), os.environ.get("RUBICON_SOURCE_ROOT")
    if not program or not root:
        raise RuntimeError("set RUBICON_PROGRAM (the rubicon program) and RUBICON_SOURCE_ROOT (the repository): ctest does")
    _WORK = tempfile.mkdtemp(prefix="rubicon-python-tests-")
    RUN, VIEW = os.path.join(_WORK, "panel"), os.path.join(_WORK, "view")
    plan = os.path.join(root, "scenes", "paper-panel", "panel.plan.yaml")
    for command in ([program, "-q", "simulate", plan, "-o", RUN], [program, "-q", "view", RUN, "-o", VIEW]):
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr}")


def tearDownModule():
    if _WORK:
        shutil.rmtree(_WORK, ignore_errors=True)


def viewer_data():
    with open(os.path.join(VIEW, "data.js"), encoding="utf-8") as f:
        text = f.read()
    assignment = "window.RUBICON_VIEWER_DATA = "
    start = text.index(assignment) + len(assignment)
    data = json.loads(text[start:].rstrip().rstrip(";"))
    assert data["format"] == "rubicon viewer 1", data["format"]
    return data


def undelta(values, columns):
    """The viewer's delta-coded columns (docs/viewer.md, "The data file") as rows of numbers."""
    last, rows = [0] * columns, []
    for i in range(0, len(values), columns):
        last = [a + b for a, b in zip(last, values[i:i + columns])]
        rows.append(last)
    return rows


class RunTest(unittest.TestCase):
    def copy(self, name, change):
        """A copy of one of the run's files, changed by `change` (text to text)."""
        with open(os.path.join(RUN, name), encoding="utf-8") as f:
            text = change(f.read())
        path = os.path.join(tempfile.mkdtemp(dir=_WORK), name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def test_the_report_reads_as_the_json_says(self):
        report = read_report(os.path.join(RUN, "report.json"))
        with open(os.path.join(RUN, "report.json"), encoding="utf-8") as f:
            document = json.load(f)
        self.assertEqual(report.plan, "paper-panel")
        self.assertEqual(report.mode, "simulate")
        self.assertEqual(report.run_id, document["run_id"])
        self.assertEqual([t.id for t in report.tasks], [t["id"] for t in document["tasks"]])
        panel = report.task("T-panel")
        self.assertEqual(panel.component, "W-panel")
        self.assertEqual(panel.agent, "crane")
        self.assertTrue(panel.feasible)
        self.assertEqual([p.phase for p in panel.phases], [p["phase"] for p in document["tasks"][1]["phases"]])
        self.assertEqual(report.totals.makespan_s, document["totals"]["makespan_s"])
        self.assertEqual(report.totals.cost_by_agent, document["totals"]["cost_by_agent"])
        self.assertEqual(report.collision.steps_valid, document["collision"]["steps_valid"])
        self.assertEqual(report.rejections, [])
        lift = document["tasks"][1]["lift"]
        self.assertIsNotNone(panel.lift)
        self.assertEqual(panel.lift.mass_kg, lift["mass_kg"])
        self.assertEqual(panel.lift.rigging_mass_kg, lift["rigging_mass_kg"])
        self.assertEqual(panel.lift.load_kg, lift["load_kg"])
        self.assertEqual(panel.lift.set_down_radius_m, lift["set_down_radius_m"])
        self.assertEqual(panel.lift.chart_share, lift["chart_share"])
        self.assertEqual(panel.lift.path_worst_share, lift["path_worst_share"])
        self.assertEqual(panel.lift.flag, "none")

    def test_a_report_of_another_format_is_refused_saying_which(self):
        path = self.copy("report.json", lambda t: t.replace('"rubicon report 1"', '"rubicon report 2"'))
        with self.assertRaises(FormatError) as caught:
            read_report(path)
        self.assertIn("'rubicon report 2'", str(caught.exception))
        self.assertIn("reads 'rubicon report 1'", str(caught.exception))
        with self.assertRaises(FormatError):
            read_report(self.copy("report.json", lambda t: t[: len(t) // 2]))  # cut short: not JSON

    def test_the_timeline_has_each_phase_of_the_report(self):
        report = read_report(os.path.join(RUN, "report.json"))
        rows = read_timeline(os.path.join(RUN, "timeline.csv"))
        self.assertTrue(rows)
        for task in report.tasks:
            for phase in task.phases:
                matching = [r for r in rows if r.task == task.id and r.activity == phase.phase]
                self.assertEqual(len(matching), 1, (task.id, phase.phase))
                self.assertAlmostEqual(matching[0].start_s, phase.start_s, delta=1e-3)
                self.assertAlmostEqual(matching[0].end_s, phase.end_s, delta=1e-3)
        for row in rows:
            self.assertAlmostEqual(row.duration_s, row.end_s - row.start_s, delta=2e-3)
        self.assertEqual(sorted(r.start_s for r in rows), [r.start_s for r in rows])  # by start time
        with self.assertRaises(FormatError) as caught:
            read_timeline(self.copy("timeline.csv", lambda t: t.replace("duration_s", "length_s", 1)))
        self.assertIn(":1:", str(caught.exception))

    def test_the_replay_names_the_run_and_holds_every_body_of_the_viewer(self):
        run = read_run(RUN)
        self.assertEqual(run.replay.run_id, run.report.run_id)
        data = viewer_data()
        self.assertEqual([b.name for b in run.replay.bodies], [b["name"] for b in data["bodies"]])
        self.assertEqual([b.kind for b in run.replay.bodies], [b["kind"] for b in data["bodies"]])
        times = [f.time for f in run.replay.frames]
        self.assertEqual(times, sorted(times))
        self.assertLessEqual(times[-1], run.report.totals.makespan_s + 1e-3)

    def test_the_replay_gives_the_poses_rubicon_gives_the_viewer(self):
        # Each viewer keyframe is a pose rubicon read from the replay at that time (to the
        # millimetre; docs/viewer.md): the Python reader's state there must agree.
        replay = read_replay(os.path.join(RUN, "replay.rbr"))
        data = viewer_data()
        keys = []  # (ms, body, rope, [x, y, z] mm, [x, y, z] mm of the rope's other end)
        for index, body in enumerate(data["bodies"]):
            track = body.get("track")
            if not track:
                continue
            rope = "e" in track
            times = undelta(track["t"], 1)
            positions = undelta(track["p"], 3)
            others = undelta(track["e"], 3) if rope else [None] * len(times)
            keys += [(t[0], index, rope, p, e) for t, p, e in zip(times, positions, others)]
        keys.sort(key=lambda k: k[0])
        self.assertGreater(len(keys), 50)
        state, frames, checked = ReplayState(replay.header), iter(replay.frames), 0
        pending = next(frames, None)
        for ms, body, rope, position, other in keys:
            while pending is not None and round(pending.time * 1000) <= ms:
                state.apply(pending)
                pending = next(frames, None)
            if rope:
                ends = state.rope(body)
                self.assertIsNotNone(ends)
                got = [ends.start, ends.end]
                want = [position, other]
            else:
                got, want = [state.pose(body).position], [position]
            for g, w in zip(got, want):
                self.assertLessEqual(math.dist([1000 * c for c in g], w), 1.0, (replay.bodies[body].name, ms))
            checked += 1
        self.assertEqual(checked, len(keys))

    def test_the_panel_ends_where_the_plan_places_it(self):
        replay = read_replay(os.path.join(RUN, "replay.rbr"))
        state = ReplayState(replay.header)
        for frame in replay.frames:
            state.apply(frame)
        panel = replay.body("W-panel").id
        self.assertTrue(state.visible(panel))
        self.assertLess(math.dist(state.pose(panel).position, (18, 8, 1.55)), 1e-3)

    def test_a_replay_of_another_run_is_refused(self):
        with open(os.path.join(RUN, "replay.rbr"), "rb") as f:
            data = bytearray(f.read())
        data[-1] ^= 0xFF
        folder = tempfile.mkdtemp(dir=_WORK)
        for name in ("report.json", "timeline.csv"):
            shutil.copy(os.path.join(RUN, name), folder)
        with open(os.path.join(folder, "replay.rbr"), "wb") as f:
            f.write(data)
        with self.assertRaises(FormatError) as caught:
            read_run(folder)
        self.assertIn("names run", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
