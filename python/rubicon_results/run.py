"""A run folder as one object: its report, its timeline and, where it has one, its replay."""

import os
from dataclasses import dataclass
from typing import List, Optional

from .errors import FormatError
from .replay import Replay, read_replay
from .report import Report, read_report
from .timeline import TimelineRow, read_timeline


@dataclass
class Run:
    folder: str
    report: Report
    timeline: List[TimelineRow]
    replay: Optional[Replay]  # None for a run simulated with --no-replay


def read_run(folder, replay=True):
    """Reads a run folder. `replay=False` leaves the replay unread (it can be large). The replay,
    where read, must name the run that report.json names."""
    report = read_report(os.path.join(folder, "report.json"))
    timeline = read_timeline(os.path.join(folder, "timeline.csv"))
    replay_path = os.path.join(folder, "replay.rbr")
    read = read_replay(replay_path) if replay and os.path.exists(replay_path) else None
    if read is not None and report.run_id is not None and read.run_id != report.run_id:
        raise FormatError(f"{replay_path}: its end record names run {read.run_id}, report.json run {report.run_id}")
    return Run(folder=str(folder), report=report, timeline=timeline, replay=read)
