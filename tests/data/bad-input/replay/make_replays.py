#!/usr/bin/env python3
"""Writes the bad replay files of this folder (docs/replay-format.md), each one fault away from a
good three-body replay. Run it from this folder after changing it; the files are committed."""
import json
import struct

BODIES = [
    {"colour": [0.8, 0.2, 0.1], "componentKind": "", "kind": "robot_part", "name": "crane hook", "owner": "crane",
     "pieces": [{"halfExtents": [0.3, 0.2, 0.6], "quaternion": [0.0, 0.0, 0.0, 1.0], "shape": "box", "translation": [0.0, 0.0, 0.6]}],
     "ropeRadius": 0.0},
    {"colour": [0.2, 0.2, 0.2], "componentKind": "", "kind": "rope", "name": "crane rope", "owner": "crane", "pieces": [],
     "ropeRadius": 0.06},
    {"colour": [0.7, 0.7, 0.6], "componentKind": "wall_panel", "kind": "component", "name": "W-panel", "owner": "W-panel",
     "pieces": [{"halfExtents": [2.5, 0.09, 1.35], "quaternion": [0.0, 0.0, 0.0, 1.0], "shape": "box", "translation": [0.0, 0.0, 0.0]}],
     "ropeRadius": 0.0},
]


def header(bodies=BODIES, plan="bad-input-base", text=None, version=2, length=None):
    body = text if text is not None else json.dumps({"bodies": bodies, "plan": plan}, separators=(",", ":"), sort_keys=True).encode()
    return b"RUBICON-REPLAY\0\0" + struct.pack("<II", version, len(body) if length is None else length) + body


def pose(body, x=0.0, y=0.0, z=0.0, q=(0.0, 0.0, 0.0, 1.0)):
    return struct.pack("<I7f", body, x, y, z, *q)


def rope(body, a=(0.0, 0.0, 10.0), b=(0.0, 0.0, 5.0)):
    return struct.pack("<I6f", body, *a, *b)


def event(kind, task, body):
    return struct.pack("<BII", kind, task, body)


def frame(time, poses=(), ropes=(), events=()):
    return (b"\x01" + struct.pack("<d", time) + struct.pack("<I", len(poses)) + b"".join(poses) + struct.pack("<I", len(ropes)) +
            b"".join(ropes) + struct.pack("<I", len(events)) + b"".join(events))


# The end record: its type, and the run the replay belongs to (all zeros: the tests give the run
# folder a replay stands in as that run's).
END = b"\x00" + bytes(16)
GOOD_FRAMES = frame(0.0, [pose(0, 0, 0, 12), pose(2, -15, 10, 2.55)], [rope(1)]) + frame(1.0, [pose(0, 0, 0, 11.75)], [], [event(1, 0, 2)])


def write(name, data):
    with open(name, "wb") as f:
        f.write(data)


# The good replay: not a case, but what every case below changes one thing of.
write("good.rbr", header() + GOOD_FRAMES + END)
write("syntax-magic.rbr", b"RUBICON-REPLAX\0\0" + header()[16:] + GOOD_FRAMES + END)
write("syntax-header.rbr", header(text=b'{"bodies": [], "plan": "x",}'))
write("unknown-version.rbr", header(version=1) + GOOD_FRAMES + END)
write("unknown-record.rbr", header() + GOOD_FRAMES + b"\x07" + END)
bad_kind = json.loads(json.dumps(BODIES))
bad_kind[0]["kind"] = "crane_part"
write("unknown-body-kind.rbr", header(bodies=bad_kind) + GOOD_FRAMES + END)
missing_field = json.loads(json.dumps(BODIES))
del missing_field[2]["pieces"]
write("unknown-field.rbr", header(bodies=missing_field) + GOOD_FRAMES + END)
write("unknown-event.rbr", header() + frame(0.0, [], [], [event(99, 0, 2)]) + END)
write("range-body.rbr", header() + frame(0.0, [pose(0), pose(3)]) + END)
write("range-rope.rbr", header() + frame(0.0, [pose(1)]) + END)
write("range-time.rbr", header() + frame(5.0) + frame(4.0) + END)
write("range-quaternion.rbr", header() + frame(0.0, [pose(0, q=(0.0, 0.0, 0.0, 2.0))]) + END)
write("nan.rbr", header() + frame(0.0, [pose(0, float("nan"), 0, 0)]) + END)
write("nan-time.rbr", header() + frame(float("nan")) + END)
write("infinity.rbr", header() + frame(float("inf")) + END)
write("infinity-rope.rbr", header() + frame(0.0, [], [rope(1, a=(0.0, 0.0, float("inf")))]) + END)
write("truncated.rbr", (header() + GOOD_FRAMES)[:-5])
write("missing-end.rbr", header() + GOOD_FRAMES)
write("trailing.rbr", header() + GOOD_FRAMES + END + b"more")
write("empty.rbr", b"")
write("binary.rbr", bytes((i * 73 + 11) % 256 for i in range(512)))
write("huge-header.rbr", header(length=0xFFFFFFF0) + GOOD_FRAMES + END)
write("huge-count.rbr", header() + b"\x01" + struct.pack("<d", 0.0) + struct.pack("<I", 0xFFFFFFFF) + pose(0) * 3)
write("huge-header-truncated.rbr", header(length=200 * 1024 * 1024)[:24] + b'{"bodies":[')
