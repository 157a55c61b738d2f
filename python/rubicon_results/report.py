"""report.json (docs/cli.md, "Outputs of simulate"; its schema: docs/schemas/report.schema.json)."""

import json
from dataclasses import dataclass, field
from typing import Dict, List, Optional

from .errors import FormatError

REPORT_FORMAT = "rubicon report 1"


@dataclass
class KeepOutEncounter:
    zone: str
    waited_s: float
    refused_steps: int


@dataclass
class StoppedBy:
    what: str  # obstacle, robot, zone, limit, capacity, no_way, blocked, livelock, budget, internal
    at: str  # file:line:column in the script, or ""
    command: Optional[str] = None
    parameter: Optional[str] = None
    hit: Optional[str] = None


@dataclass
class Wait:
    for_whom: str  # report.json's "for": the robot or keep-out zone waited for
    start_s: float
    end_s: float
    why: str
    gave_up: bool


@dataclass
class Yield:
    to: str
    start_s: float
    end_s: float
    steps_back: int
    why_it_ended: str


@dataclass
class Search:
    for_what: str  # report.json's "for": "script failed" or "search command"
    solved: bool
    checks: int
    states: int
    steps: int
    summary: str


@dataclass
class Phase:
    phase: str  # to_pickup, transport, placing, returning
    start_s: float
    end_s: float
    committed_steps: int
    refused_steps: int
    waited_s: float
    moved_by: Optional[str]  # script, planner, "script and planner"; None for a phase with no step
    planned_steps: int
    waits: List[Wait] = field(default_factory=list)
    yields: List[Yield] = field(default_factory=list)
    searches: List[Search] = field(default_factory=list)


@dataclass
class Lift:
    """A crane lift against the robot's load chart (docs/cli.md, report.json's `lift`)."""
    mass_kg: float
    pick_up_radius_m: float
    pick_up_capacity_kg: float
    set_down_radius_m: float
    set_down_capacity_kg: float
    chart_share: Optional[float]  # the largest of the shares below; None where a point is beyond the chart
    # Each point's share (None: beyond the chart), the committed path's worst point (None in a check
    # and in reports that predate it), and the share's flag against the plan's lines.
    pick_up_share: Optional[float] = None
    path_worst_radius_m: Optional[float] = None
    path_worst_capacity_kg: Optional[float] = None
    path_worst_share: Optional[float] = None
    set_down_share: Optional[float] = None
    flag: Optional[str] = None  # none, warning, critical
    # What hung from the hook with the component (0 in reports that predate it), and the two
    # together: the load the shares are of (mass_kg in reports that predate it).
    rigging_mass_kg: float = 0.0
    load_kg: Optional[float] = None


@dataclass
class Task:
    id: str
    kind: str  # robot or crew
    component: Optional[str]
    agent: Optional[str]
    crew: Optional[str]
    start_s: Optional[float]  # None in a `check` report
    end_s: Optional[float]
    duration_s: Optional[float]
    steps: int
    distance_m: float
    waited_s: float
    keep_out: List[KeepOutEncounter]
    cost: float
    feasible: bool
    reason_code: Optional[str]
    reason: Optional[str]
    phases: List[Phase]
    stopped_by: List[StoppedBy] = field(default_factory=list)
    placement_error_mm: Optional[float] = None
    placement_error_deg: Optional[float] = None
    lift: Optional[Lift] = None  # None for crews, robots without a load chart, unreachable targets
    # Where the plan has a calendar (docs/cli.md, "Dates"): ISO 8601 with offset, and the seconds outside working time
    start: Optional[str] = None
    end: Optional[str] = None
    overtime_s: Optional[float] = None


@dataclass
class Totals:
    tasks: int
    feasible: int
    rejected: int
    makespan_s: float
    makespan_h: float
    cost: float
    cost_by_agent: Dict[str, float]
    steps: int
    distance_m: float
    waited_s: float
    # Where the plan has a calendar (docs/cli.md, "Dates"); None otherwise
    start: Optional[str] = None
    end: Optional[str] = None
    makespan_working_days: Optional[float] = None
    overtime_s: Optional[float] = None


@dataclass
class Calendar:
    """The plan's working calendar (docs/task-plans.md, "calendar"), as report.json gives it."""
    start: str  # second 0, ISO 8601 with offset
    time_zone: str
    hours: Dict[str, List[str]]  # mon .. sun: "HH:MM-HH:MM" spans, breaks taken out
    breaks: List[str]
    holidays: List[str]


@dataclass
class Rejection:
    task: str
    reason_code: str
    reason: str


@dataclass
class Collision:
    steps_checked: int
    steps_valid: int
    sweeps: int
    contact_tests: int


@dataclass
class Report:
    format: str
    run_id: Optional[str]
    plan: str
    mode: str  # simulate or check
    currency: str
    tasks: List[Task]
    totals: Totals
    rejections: List[Rejection]
    collision: Optional[Collision]  # None in a `check` report
    calendar: Optional[Calendar] = None  # None where the plan has none

    def task(self, task_id):
        """The task of that id (KeyError if there is none)."""
        for t in self.tasks:
            if t.id == task_id:
                return t
        raise KeyError(task_id)


def _phase(p):
    return Phase(phase=p["phase"], start_s=p["start_s"], end_s=p["end_s"], committed_steps=p["committed_steps"],
                 refused_steps=p["refused_steps"], waited_s=p["waited_s"], moved_by=p["moved_by"], planned_steps=p["planned_steps"],
                 waits=[Wait(w["for"], w["start_s"], w["end_s"], w["why"], w["gave_up"]) for w in p["waits"]],
                 yields=[Yield(y["to"], y["start_s"], y["end_s"], y["steps_back"], y["why_it_ended"]) for y in p["yields"]],
                 searches=[Search(s["for"], s["solved"], s["checks"], s["states"], s["steps"], s["summary"]) for s in p.get("searches", [])])


def _task(t):
    return Task(id=t["id"], kind=t["kind"], component=t["component"], agent=t["agent"], crew=t["crew"], start_s=t["start_s"],
                end_s=t["end_s"], duration_s=t["duration_s"], steps=t["steps"], distance_m=t["distance_m"], waited_s=t["waited_s"],
                keep_out=[KeepOutEncounter(k["zone"], k["waited_s"], k["refused_steps"]) for k in t["keep_out"]], cost=t["cost"],
                feasible=t["feasible"], reason_code=t["reason_code"], reason=t["reason"], phases=[_phase(p) for p in t["phases"]],
                stopped_by=[StoppedBy(s["what"], s["at"], s.get("command"), s.get("parameter"), s.get("hit")) for s in t.get("stopped_by", [])],
                placement_error_mm=t.get("placement_error_mm"), placement_error_deg=t.get("placement_error_deg"),
                lift=_lift(t.get("lift")), start=t.get("start"), end=t.get("end"), overtime_s=t.get("overtime_s"))


def _calendar(c):
    if c is None:
        return None
    return Calendar(c["start"], c["time_zone"], {day: list(spans) for day, spans in c["hours"].items()}, list(c["breaks"]), list(c["holidays"]))


def _lift(l):
    if l is None:
        return None
    return Lift(l["mass_kg"], l["pick_up_radius_m"], l["pick_up_capacity_kg"], l["set_down_radius_m"], l["set_down_capacity_kg"],
                l["chart_share"], l.get("pick_up_share"), l.get("path_worst_radius_m"), l.get("path_worst_capacity_kg"),
                l.get("path_worst_share"), l.get("set_down_share"), l.get("flag"), l.get("rigging_mass_kg", 0.0),
                l.get("load_kg", l["mass_kg"] + l.get("rigging_mass_kg", 0.0)))


def report_from_json(document, name="report.json"):
    """A Report from report.json's parsed JSON; FormatError names `name` and what is wrong."""
    if not isinstance(document, dict):
        raise FormatError(f"{name}: not a rubicon report (a JSON object was expected)")
    found = document.get("format")
    if found != REPORT_FORMAT:
        raise FormatError(f"{name}: a report of format {found!r}; this package reads {REPORT_FORMAT!r}"
                          + (" (a newer rubicon wrote it: use its rubicon_results)" if isinstance(found, str) and found.startswith("rubicon report ") else ""))
    try:
        totals = document["totals"]
        collision = document.get("collision")
        return Report(
            format=found, run_id=document.get("run_id"), plan=document["plan"], mode=document["mode"], currency=document["currency"],
            tasks=[_task(t) for t in document["tasks"]],
            totals=Totals(tasks=totals["tasks"], feasible=totals["feasible"], rejected=totals["rejected"], makespan_s=totals["makespan_s"],
                          makespan_h=totals["makespan_h"], cost=totals["cost"], cost_by_agent=dict(totals["cost_by_agent"]), steps=totals["steps"],
                          distance_m=totals["distance_m"], waited_s=totals["waited_s"], start=totals.get("start"), end=totals.get("end"),
                          makespan_working_days=totals.get("makespan_working_days"), overtime_s=totals.get("overtime_s")),
            rejections=[Rejection(r["task"], r["reason_code"], r["reason"]) for r in document["rejections"]],
            collision=Collision(collision["steps_checked"], collision["steps_valid"], collision["sweeps"], collision["contact_tests"])
            if collision is not None else None,
            calendar=_calendar(document.get("calendar")))
    except KeyError as missing:
        raise FormatError(f"{name}: not a rubicon report: key {missing} is missing") from None
    except (TypeError, AttributeError) as error:
        raise FormatError(f"{name}: not a rubicon report: {error}") from None


def read_report(path):
    """Reads a report.json (of `rubicon simulate`, or `rubicon check --json`'s output saved)."""
    try:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
    except json.JSONDecodeError as error:
        raise FormatError(f"{path}:{error.lineno}:{error.colno}: not JSON: {error.msg}") from None
    return report_from_json(document, str(path))
