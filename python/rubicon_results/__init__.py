"""Reading what `rubicon simulate` writes (docs/python.md): report.json, timeline.csv and
replay.rbr, into plain dataclasses, with the standard library only.

    from rubicon_results import read_run
    run = read_run("out/panel")
    for task in run.report.tasks:
        print(task.id, task.start_s, task.end_s)
"""

from .errors import FormatError
from .report import (Calendar, Collision, KeepOutEncounter, Lift, Phase, Rejection, Report, Search, StoppedBy, Task, Totals, Wait, Yield,
                     read_report, report_from_json)
from .replay import (Body, Event, Frame, Piece, Pose, Replay, ReplayHeader, ReplayState, RopePose, iter_replay, read_replay)
from .run import Run, read_run
from .timeline import TimelineRow, read_timeline

__all__ = [
    "FormatError", "Calendar", "Collision", "KeepOutEncounter", "Lift", "Phase", "Rejection", "Report", "Search", "StoppedBy", "Task", "Totals", "Wait",
    "Yield", "read_report", "report_from_json", "Body", "Event", "Frame", "Piece", "Pose", "Replay", "ReplayHeader", "ReplayState",
    "RopePose", "iter_replay", "read_replay", "Run", "read_run", "TimelineRow", "read_timeline",
]
