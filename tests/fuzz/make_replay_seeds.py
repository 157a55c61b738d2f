#!/usr/bin/env python3
"""Writes the replay fuzzer's seeds (corpus/replay/) from a replay of the paper's panel:

    build/bin/rubicon simulate scenes/paper-panel/panel.plan.yaml -o /tmp/panel
    tests/fuzz/make_replay_seeds.py /tmp/panel/replay.rbr tests/fuzz/corpus/replay

The whole replay is 130 KB (556 frames), too big for a seed; each seed keeps its header (every
body) and a few of its frames, in order, and the end record (docs/replay-format.md)."""
import struct
import sys

data = open(sys.argv[1], "rb").read()
out = sys.argv[2]
header_end = 24 + struct.unpack_from("<I", data, 20)[0]
frames, at = [], header_end
while data[at] == 1:
    poses = struct.unpack_from("<I", data, at + 9)[0]
    ropes = struct.unpack_from("<I", data, at + 13 + 32 * poses)[0]
    events = struct.unpack_from("<I", data, at + 17 + 32 * poses + 28 * ropes)[0]
    size = 21 + 32 * poses + 28 * ropes + 9 * events
    frames.append((data[at:at + size], events))
    at += size
assert data[at] == 0 and len(data) == at + 17, "a replay ends with its end record (its type and the run id)"
end = data[at:]


def write(name, chosen):
    with open(f"{out}/{name}", "wb") as f:
        f.write(data[:header_end] + b"".join(chosen) + end)


write("panel-start.rbr", [f for f, _ in frames[:8]])
write("panel-events.rbr", [f for f, events in frames if events > 0])
write("panel-header-only.rbr", [])
