"""The replay reader on replays made here byte by byte: what it gives, and every fault it refuses."""

import os
import struct
import tempfile
import unittest

from rubicon_results import FormatError, ReplayState, read_replay
from tests.replay_bytes import frame, header_json, replay, tiny_frames


class ReplayReaderTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.addCleanup(self.folder.cleanup)

    def write(self, data):
        path = os.path.join(self.folder.name, "replay.rbr")
        with open(path, "wb") as f:
            f.write(data)
        return path

    def refused(self, data, *fragments):
        with self.assertRaises(FormatError) as caught:
            read_replay(self.write(data))
        for fragment in fragments:
            self.assertIn(fragment, str(caught.exception))
        return str(caught.exception)

    def test_the_header_frames_and_run_id_read_back(self):
        r = read_replay(self.write(replay(tiny_frames())))
        self.assertEqual(r.header.plan, "tiny")
        self.assertEqual([b.name for b in r.bodies], ["crane jib", "crane rope", "W-1"])
        self.assertEqual(r.body("W-1").component_kind, "wall_panel")
        self.assertEqual(r.body("W-1").pieces[0].half_extents, (2.5, 0.09, 1.35))
        self.assertEqual(r.body("crane rope").rope_radius, 0.06)
        self.assertEqual(r.header.meta, {"tasks": [{"component": "W-1", "id": "T1"}]})
        self.assertEqual(r.run_id, bytes(range(16)).hex())
        self.assertEqual([f.time for f in r.frames], [0.0, 1.0, 1.0])
        self.assertEqual([e.kind for e in r.frames[0].events], ["task_started", "component_appeared"])
        self.assertIsNone(r.frames[2].events[1].body)  # a task event without a component
        self.assertEqual(r.frames[1].ropes[0].end, (0.0, 20.0, 40.0))

    def test_the_state_keeps_the_latest_pose_and_shows_components_from_their_delivery(self):
        r = read_replay(self.write(replay(tiny_frames())))
        state = ReplayState(r.header)
        self.assertFalse(state.visible(2))
        self.assertTrue(state.visible(0))
        self.assertEqual(state.pose(2).position, (0.0, 0.0, 0.0))  # the identity before its first pose
        for f in r.frames:
            state.apply(f)
        self.assertTrue(state.visible(2))
        self.assertEqual(state.pose(2).position, (18.0, 8.0, 1.5))  # the later frame at the same time wins
        self.assertAlmostEqual(state.pose(0).orientation[2], 0.5 ** 0.5, places=6)
        self.assertEqual(state.time, 1.0)

    def test_a_released_component_is_hidden(self):
        frames = tiny_frames()[:2] + [frame(2.0, events=[(3, 0, 0xFFFFFFFF), (6, 0, 2)])]
        r = read_replay(self.write(replay(frames)))
        state = ReplayState(r.header)
        for f in r.frames:
            state.apply(f)
        self.assertFalse(state.visible(2))

    def test_another_format_version_is_refused_by_name(self):
        self.refused(replay(tiny_frames(), version=1), "byte 16", "replay format version 1", "reads version 2")
        self.refused(replay(tiny_frames(), version=3), "byte 16", "replay format version 3", "newer rubicon")

    def test_what_is_not_a_replay_is_refused(self):
        self.refused(b"PK\x03\x04 a zip", "byte 0", "not a rubicon replay")
        self.refused(replay(tiny_frames(), magic=b"RUBICON-REPLAX\0\0"), "byte 0")
        self.refused(replay(tiny_frames(), header=b"{not json"), "not JSON")
        self.refused(replay(tiny_frames(), header=header_json([{"name": "x"}])), "byte 24", "bad header")
        huge = replay([])[:20] + struct.pack("<I", 256 * 1024 * 1024 + 1)
        self.refused(huge, "byte 20")

    def test_a_replay_cut_short_or_with_more_after_its_end_is_refused(self):
        whole = replay(tiny_frames())
        self.refused(whole[:-17], "the end record is missing")
        self.refused(whole[:-5], "end record cut short")
        self.refused(whole[:-30], "truncated frame")
        self.refused(whole + b"\0", "data after the end record")

    def test_bad_records_are_refused_where_they_are(self):
        first = len(replay([])) - 17
        message = self.refused(replay([b"\x02"]), "unknown record type 2")
        self.assertIn(f"byte {first}:", message)
        self.refused(replay([frame(0.0, events=[(9, 0, 0)])]), "unknown event kind 9")
        self.refused(replay([frame(0.0, poses=[(7, (0, 0, 0), (0, 0, 0, 1))])]), "the header has 3 bodies")
        self.refused(replay([frame(0.0, poses=[(1, (0, 0, 0), (0, 0, 0, 1))])]), "a pose for a rope")
        self.refused(replay([frame(0.0, ropes=[(0, (0, 0, 0), (0, 0, 1))])]), "a rope pose for what is not a rope")
        self.refused(replay([frame(0.0, poses=[(0, (0, 0, 0), (0, 0, 0, 2))])]), "not a unit quaternion")
        self.refused(replay([frame(1.0), frame(0.5)]), "less than the previous frame's")
        self.refused(replay([frame(float("nan"))]), "not finite")


if __name__ == "__main__":
    unittest.main()
