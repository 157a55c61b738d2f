"""A run on a working calendar (scenes/calendar): the dates report.json and timeline.csv add read
back, and a run without a calendar has none (docs/cli.md, "Dates").

Needs RUBICON_PROGRAM and RUBICON_SOURCE_ROOT, as ctest gives them (tests/CMakeLists.txt)."""

import os
import shutil
import subprocess
import tempfile
import unittest

from rubicon_results import read_report, read_timeline

_WORK = None


def simulate(plan):
    program, root = os.environ.get("RUBICON_PROGRAM"), os.environ.get("RUBICON_SOURCE_ROOT")
    if not program or not root:
        raise RuntimeError("set RUBICON_PROGRAM (the rubicon program) and RUBICON_SOURCE_ROOT (the repository): ctest does")
    out = os.path.join(_WORK, plan.replace("/", "-"))
    done = subprocess.run([program, "-q", "simulate", os.path.join(root, plan), "-o", out, "--no-replay"], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"simulate {plan} exited {done.returncode}: {done.stderr}")
    return out


def setUpModule():
    global _WORK
    _WORK = tempfile.mkdtemp(prefix="rubicon-python-calendar-")


def tearDownModule():
    if _WORK:
        shutil.rmtree(_WORK, ignore_errors=True)


class CalendarTest(unittest.TestCase):
    def test_the_dates_read_back(self):
        run = simulate("scenes/calendar/panel-shift.plan.yaml")
        report = read_report(os.path.join(run, "report.json"))
        self.assertEqual(report.calendar.time_zone, "Europe/Paris")
        self.assertEqual(report.calendar.start, "2027-04-30T16:50:00+02:00")
        self.assertEqual(report.calendar.holidays, ["2027-05-03"])
        self.assertEqual(report.task("G-panel").start, "2027-05-04T08:00:00+02:00")
        self.assertGreater(report.task("T-panel").overtime_s, 0)
        self.assertEqual(report.totals.overtime_s, report.task("T-panel").overtime_s)
        self.assertEqual(report.totals.end, "2027-05-04T13:15:00+02:00")
        self.assertGreater(report.totals.makespan_working_days, 0)
        rows = read_timeline(os.path.join(run, "timeline.csv"))
        self.assertTrue(all(r.start is not None and r.end is not None for r in rows))
        self.assertEqual([r.start for r in rows if r.task == "G-panel"],
                         ["2027-05-04T08:00:00+02:00", "2027-05-04T10:15:00+02:00", "2027-05-04T13:00:00+02:00"])

    def test_a_run_without_a_calendar_has_no_dates(self):
        run = simulate("scenes/paper-panel/panel.plan.yaml")
        report = read_report(os.path.join(run, "report.json"))
        self.assertIsNone(report.calendar)
        self.assertIsNone(report.totals.makespan_working_days)
        self.assertIsNone(report.tasks[0].start)
        self.assertTrue(all(r.start is None for r in read_timeline(os.path.join(run, "timeline.csv"))))


if __name__ == "__main__":
    unittest.main()
