"""timeline.csv (docs/cli.md, "Outputs of simulate"): one row per phase, crew step, crew task,
wait and yield, by start time."""

import csv
from dataclasses import dataclass
from typing import Optional

from .errors import FormatError

TIMELINE_COLUMNS = ["task", "agent", "activity", "start_s", "end_s", "duration_s", "detail"]
# Where the plan has a calendar, two more: the row's dates (docs/cli.md, "Dates").
CALENDAR_COLUMNS = TIMELINE_COLUMNS + ["start", "end"]

# rubicon puts an apostrophe before a cell that starts with one of these, so that a spreadsheet
# does not take it for a formula (CSV injection); reading takes it away again.
_FORMULA_STARTS = "=+-@\t\r"


@dataclass
class TimelineRow:
    task: str
    agent: str
    activity: str  # to_pickup, transport, placing, returning, connect, align, disconnect, work, waiting, giving_way
    start_s: float
    end_s: float
    duration_s: float
    detail: str
    start: Optional[str] = None  # ISO 8601 with offset, where the plan has a calendar
    end: Optional[str] = None


def _text(cell):
    if len(cell) >= 2 and cell[0] == "'" and cell[1] in _FORMULA_STARTS:
        return cell[1:]
    return cell


def read_timeline(path):
    """Reads a timeline.csv into its rows, in the file's order."""
    with open(path, encoding="utf-8", newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header not in (TIMELINE_COLUMNS, CALENDAR_COLUMNS):
            raise FormatError(f"{path}:1: not a rubicon timeline: the columns are {header}, expected {','.join(TIMELINE_COLUMNS)}"
                              f" (and start,end with a calendar)")
        columns = len(header)
        rows = []
        for cells in reader:
            if len(cells) != columns:
                raise FormatError(f"{path}:{reader.line_num}: {len(cells)} cells, expected {columns}")
            try:
                start, end, duration = (float(c) for c in cells[3:6])
            except ValueError:
                raise FormatError(f"{path}:{reader.line_num}: start_s, end_s and duration_s must be numbers") from None
            dates = cells[7:9] if columns == len(CALENDAR_COLUMNS) else [None, None]
            rows.append(TimelineRow(_text(cells[0]), _text(cells[1]), _text(cells[2]), start, end, duration, _text(cells[6]), *dates))
        return rows
