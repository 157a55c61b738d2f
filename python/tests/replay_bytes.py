"""Replays written byte by byte as docs/replay-format.md lays them out, for the reader's tests."""

import json
import struct

from rubicon_results.replay import MAGIC


def header_json(bodies=None):
    bodies = bodies if bodies is not None else [
        {"colour": [0.9, 0.8, 0.1], "componentKind": "", "kind": "robot_part", "name": "crane jib", "owner": "crane",
         "pieces": [{"halfExtents": [20.0, 0.6, 0.9], "quaternion": [0.0, 0.0, 0.0, 1.0], "shape": "box", "translation": [10.0, 0.0, 30.0]}],
         "ropeRadius": 0.0},
        {"colour": [0.3, 0.3, 0.3], "componentKind": "", "kind": "rope", "name": "crane rope", "owner": "crane", "pieces": [], "ropeRadius": 0.06},
        {"colour": [0.5, 0.5, 0.5], "componentKind": "wall_panel", "kind": "component", "name": "W-1", "owner": "W-1",
         "pieces": [{"halfExtents": [2.5, 0.09, 1.35], "quaternion": [0.0, 0.0, 0.0, 1.0], "shape": "box", "translation": [0.0, 0.0, 0.0]}],
         "ropeRadius": 0.0},
    ]
    return json.dumps({"bodies": bodies, "meta": {"tasks": [{"component": "W-1", "id": "T1"}]}, "plan": "tiny"}, sort_keys=True,
                      separators=(",", ":")).encode()


def frame(time, poses=(), ropes=(), events=()):
    out = struct.pack("<BdI", 1, time, len(poses))
    for body, position, orientation in poses:
        out += struct.pack("<I7f", body, *position, *orientation)
    out += struct.pack("<I", len(ropes))
    for body, start, end in ropes:
        out += struct.pack("<I6f", body, *start, *end)
    out += struct.pack("<I", len(events))
    for kind, task, body in events:
        out += struct.pack("<BII", kind, task, body)
    return out


def replay(frames, run_id=bytes(range(16)), version=2, header=None, magic=MAGIC):
    text = header if header is not None else header_json()
    return magic + struct.pack("<II", version, len(text)) + text + b"".join(frames) + b"\0" + run_id


def tiny_frames():
    """The component appears, the jib slews a quarter turn while the rope hangs, it is placed."""
    s = 0.5 ** 0.5
    return [
        frame(0.0, poses=[(0, (0, 0, 0), (0, 0, 0, 1))], events=[(1, 0, 2), (4, 0, 2)]),
        frame(1.0, poses=[(0, (0, 0, 0), (0, 0, s, s)), (2, (1, 2, 3), (0, 0, 0, 1))], ropes=[(1, (0, 20, 52), (0, 20, 40))]),
        frame(1.0, poses=[(2, (18, 8, 1.5), (0, 0, 0, 1))], events=[(7, 0, 2), (2, 0, 0xFFFFFFFF)]),
    ]
