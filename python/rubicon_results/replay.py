"""replay.rbr (docs/replay-format.md): the header's bodies, then every frame's poses, rope poses
and events, then the end record with the run's id.

`read_replay` reads it all; `iter_replay` gives the header and then one frame at a time, for a
replay too large to hold; `ReplayState` keeps where everything is as frames are applied."""

import json
import math
import struct
from dataclasses import dataclass
from typing import Dict, Iterator, List, Optional, Tuple

from .errors import FormatError

MAGIC = b"RUBICON-REPLAY\0\0"
VERSION = 2
MAX_HEADER_BYTES = 256 * 1024 * 1024
NO_BODY = 0xFFFFFFFF  # a task event of a task without a component
EVENT_KINDS = {1: "task_started", 2: "task_ended", 3: "task_rejected", 4: "component_appeared", 5: "component_attached",
               6: "component_released", 7: "component_placed"}
BODY_KINDS = ("robot_part", "rope", "component", "site")
_UNIT_TOLERANCE = 1e-4  # how far from unit length a quaternion may be (the reference reader's)

Vector = Tuple[float, float, float]
Quaternion = Tuple[float, float, float, float]  # x, y, z, w


@dataclass
class Piece:
    shape: str  # box, cylinder or hull
    translation: Vector  # the piece's offset in its body's frame
    quaternion: Quaternion
    half_extents: Optional[Vector] = None  # box
    radius: Optional[float] = None  # cylinder
    half_length: Optional[float] = None  # cylinder, along its local z
    points: Optional[List[Vector]] = None  # hull


@dataclass
class Body:
    id: int
    name: str
    kind: str  # robot_part, rope, component, site
    owner: str  # the robot for parts and ropes, the component for components
    component_kind: str
    pieces: List[Piece]
    rope_radius: float
    colour: Vector


@dataclass
class ReplayHeader:
    version: int
    plan: str
    bodies: List[Body]
    meta: Optional[dict]  # what the writer passed through (rubicon: the tasks), or None


@dataclass
class Pose:
    body: int
    position: Vector  # metres, site frame
    orientation: Quaternion  # x, y, z, w; unit length


@dataclass
class RopePose:
    body: int
    start: Vector  # one end, metres
    end: Vector  # the other


@dataclass
class Event:
    kind: str  # one of EVENT_KINDS' names
    task: int  # index into the plan's tasks (report.json's order)
    body: Optional[int]  # None for NO_BODY


@dataclass
class Frame:
    time: float  # seconds of process time
    poses: List[Pose]
    ropes: List[RopePose]
    events: List[Event]


@dataclass
class Replay:
    header: ReplayHeader
    frames: List[Frame]
    run_id: str  # 32 hex digits; all zeros from a program that names no run

    @property
    def bodies(self):
        return self.header.bodies

    def body(self, name):
        """The body of that name (KeyError if there is none)."""
        for b in self.header.bodies:
            if b.name == name:
                return b
        raise KeyError(name)


class ReplayState:
    """Where every body is and whether it is shown, after the frames applied so far (in order),
    as rubicon's ReplayState keeps it: a body keeps its latest pose (the identity before its
    first); robot parts, ropes and the site are always shown, a component from its
    `component_appeared` until a `component_released`."""

    def __init__(self, header):
        self.header = header
        self.time = 0.0
        self._poses: Dict[int, Pose] = {}
        self._ropes: Dict[int, RopePose] = {}
        self._shown = [b.kind != "component" for b in header.bodies]

    def apply(self, frame):
        self.time = frame.time
        for p in frame.poses:
            self._poses[p.body] = p
        for r in frame.ropes:
            self._ropes[r.body] = r
        for e in frame.events:
            if e.body is None:
                continue
            if e.kind in ("component_appeared", "component_placed"):
                self._shown[e.body] = True
            elif e.kind == "component_released":
                self._shown[e.body] = False

    def pose(self, body):
        return self._poses.get(body, Pose(body, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)))

    def rope(self, body):
        return self._ropes.get(body)

    def visible(self, body):
        return self._shown[body]


class _Bytes:
    """The file's bytes with the reader's place in them, for errors that name the byte."""

    def __init__(self, data, name):
        self.data = data
        self.name = name
        self.at = 0

    def fault(self, at, message):
        return FormatError(f"{self.name}: byte {at}: {message}")

    def take(self, fmt, what_starts_at, what):
        size = struct.calcsize(fmt)
        if self.at + size > len(self.data):
            raise self.fault(what_starts_at, f"truncated {what} (the file ends at byte {len(self.data)})")
        values = struct.unpack_from(fmt, self.data, self.at)
        self.at += size
        return values


def _vector(value, count, where):
    if not isinstance(value, list) or len(value) != count or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise where(f"expected a list of {count} numbers, found {value!r}")
    return tuple(float(v) for v in value)


def _header(text, reader):
    def bad(message):
        return reader.fault(24, f"bad header: {message}")

    try:
        document = json.loads(text.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise reader.fault(24 + getattr(error, "pos", 0), f"the header is not JSON: {error}") from None
    try:
        bodies = []
        for index, b in enumerate(document["bodies"]):
            if b["kind"] not in BODY_KINDS:
                raise bad(f"body {index}: unknown kind {b['kind']!r}")
            pieces = []
            for p in b["pieces"]:
                piece = Piece(shape=p["shape"], translation=_vector(p["translation"], 3, bad), quaternion=_vector(p["quaternion"], 4, bad))
                if piece.shape == "box":
                    piece.half_extents = _vector(p["halfExtents"], 3, bad)
                elif piece.shape == "cylinder":
                    piece.radius, piece.half_length = float(p["radius"]), float(p["halfLength"])
                elif piece.shape == "hull":
                    piece.points = [_vector(q, 3, bad) for q in p["points"]]
                else:
                    raise bad(f"body {index}: unknown shape {piece.shape!r}")
                pieces.append(piece)
            bodies.append(Body(id=index, name=b["name"], kind=b["kind"], owner=b["owner"], component_kind=b["componentKind"], pieces=pieces,
                               rope_radius=float(b["ropeRadius"]), colour=_vector(b["colour"], 3, bad)))
        return ReplayHeader(version=VERSION, plan=document["plan"], bodies=bodies, meta=document.get("meta"))
    except KeyError as missing:
        raise bad(f"key {missing} is missing") from None
    except (TypeError, AttributeError, ValueError) as error:
        raise bad(str(error)) from None


def _unit(q, reader, at):
    length = math.sqrt(sum(c * c for c in q))
    if not math.isfinite(length) or abs(length - 1.0) > _UNIT_TOLERANCE:
        raise reader.fault(at, f"an orientation that is not a unit quaternion ({q})")
    return tuple(c / length for c in q)


def _frame(reader, start, previous_time, bodies):
    (time,) = reader.take("<d", start, "frame")
    if not math.isfinite(time) or time < previous_time:
        raise reader.fault(start + 1, f"time {time} is not finite or is less than the previous frame's ({previous_time})")
    count_of = len(bodies)

    def body_id(body, at, rope):
        if body >= count_of:
            raise reader.fault(at, f"body {body}: the header has {count_of} bodies")
        if (bodies[body].kind == "rope") != rope:
            raise reader.fault(at, f"body {body} ('{bodies[body].name}'): {'a rope pose for what is not a rope' if rope else 'a pose for a rope'}")
        return body

    (count,) = reader.take("<I", start, "frame")
    poses = []
    for _ in range(count):
        at = reader.at
        body, x, y, z, qx, qy, qz, qw = reader.take("<I7f", start, "frame")
        if not all(math.isfinite(v) for v in (x, y, z)):
            raise reader.fault(at, "a position that is not finite")
        poses.append(Pose(body_id(body, at, False), (x, y, z), _unit((qx, qy, qz, qw), reader, at)))
    (count,) = reader.take("<I", start, "frame")
    ropes = []
    for _ in range(count):
        at = reader.at
        body, *ends = reader.take("<I6f", start, "frame")
        ropes.append(RopePose(body_id(body, at, True), tuple(ends[:3]), tuple(ends[3:])))
    (count,) = reader.take("<I", start, "frame")
    events = []
    for _ in range(count):
        at = reader.at
        kind, task, body = reader.take("<BII", start, "frame")
        if kind not in EVENT_KINDS:
            raise reader.fault(at, f"unknown event kind {kind}")
        if body != NO_BODY and body >= count_of:
            raise reader.fault(at, f"body {body}: the header has {count_of} bodies")
        events.append(Event(EVENT_KINDS[kind], task, None if body == NO_BODY else body))
    return Frame(time, poses, ropes, events)


def iter_replay(path):
    """(header, frames, run id): the header read and checked; `frames` an iterator of Frame, each
    checked as it is read; `run_id()` the end record's run id once the frames are all read."""
    with open(path, "rb") as f:
        data = f.read()
    reader = _Bytes(memoryview(data), str(path))
    if len(data) < 16 or bytes(data[:16]) != MAGIC:
        raise reader.fault(0, "not a rubicon replay (its first bytes are not RUBICON-REPLAY)")
    reader.at = 16
    (version,) = reader.take("<I", 0, "header")
    if version != VERSION:
        raise reader.fault(16, f"replay format version {version}; this package reads version {VERSION}"
                           + (" (version 1 had no run id: simulate again)" if version == 1 else " (a newer rubicon wrote it)"))
    (length,) = reader.take("<I", 0, "header")
    if length > MAX_HEADER_BYTES:
        raise reader.fault(20, f"a header of {length} bytes (at most {MAX_HEADER_BYTES})")
    if 24 + length > len(data):
        raise reader.fault(24, f"truncated header (the file ends at byte {len(data)})")
    header = _header(bytes(data[24:24 + length]), reader)
    reader.at = 24 + length
    end = {}

    def frames() -> Iterator[Frame]:
        previous = -math.inf
        while True:
            start = reader.at
            if start >= len(data):
                raise reader.fault(start, "the end record is missing (the file ends between records)")
            kind = data[start]
            reader.at += 1
            if kind == 0:
                if start + 17 > len(data):
                    raise reader.fault(start, "an end record cut short")
                if start + 17 < len(data):
                    raise reader.fault(start + 17, "data after the end record")
                end["run_id"] = bytes(data[start + 1:start + 17]).hex()
                return
            if kind != 1:
                raise reader.fault(start, f"unknown record type {kind}")
            frame = _frame(reader, start, previous, header.bodies)
            previous = frame.time
            yield frame

    def run_id():
        if "run_id" not in end:
            raise RuntimeError("the run id is known once every frame is read")
        return end["run_id"]

    return header, frames(), run_id


def read_replay(path):
    """Reads a whole replay.rbr."""
    header, frames, run_id = iter_replay(path)
    all_frames = list(frames)
    return Replay(header=header, frames=all_frames, run_id=run_id())
