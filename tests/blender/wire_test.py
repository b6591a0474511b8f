"""The add-on's protocol codec (blender/inkshape_live/wire.py) against the C++ codec's frames.

    python3 wire_test.py ADDON_DIR FIXTURE_DIR

FIXTURE_DIR holds daemon_frames.bin and .json, written by `protocol_fixture write`: every frame
must decode to what the C++ side says it holds, fed whole and one byte at a time. Then this writes
viewer_frames.bin and .json for `protocol_fixture check`, the other direction. Damaged frames must
be refused with a reason, never taken for something else.
"""

import json
import math
import os
import struct
import sys
import unittest

sys.path.insert(0, sys.argv[1])  # the add-on's package imports without bpy (its Blender side does not)
FIXTURES = sys.argv[2]
del sys.argv[1:3]

from inkshape_live import wire  # noqa: E402


def plain(frame):
    """A decoded frame with arrays as lists, comparable with the fixture's JSON."""
    out = {}
    for k, v in frame.items():
        if k == "curves":
            v = [plain(c) for c in v]
        elif hasattr(v, "tolist"):
            v = v.tolist()
        elif isinstance(v, tuple):
            v = list(v)
        out[k] = v
    return out


def close(a, b):
    if isinstance(a, float) or isinstance(b, float):
        return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-7)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(close(a[k], b[k]) for k in a)
    return a == b


class DaemonFrames(unittest.TestCase):
    def setUp(self):
        with open(os.path.join(FIXTURES, "daemon_frames.bin"), "rb") as f:
            self.stream = f.read()
        with open(os.path.join(FIXTURES, "daemon_frames.json")) as f:
            self.expect = json.load(f)

    def test_every_frame_decodes_as_the_encoder_meant(self):
        reader = wire.FrameReader()
        reader.feed(self.stream)
        got = [plain(f) for f in reader.frames()]
        self.assertEqual(len(got), len(self.expect))
        for g, e in zip(got, self.expect):
            self.assertTrue(close(g, e), "%s != %s" % (str(g)[:300], str(e)[:300]))
        self.assertEqual(len(reader.buffer), 0)
        types = {f["type"] for f in got}
        self.assertEqual(types, {"hello", "ink", "part", "mesh", "overlay", "status", "scene_end", "remove"})
        mesh = next(f for f in got if f["type"] == "mesh")
        self.assertGreater(len(mesh["indices"]), 300)  # a real blob, not a toy

    def test_one_byte_at_a_time_gives_the_same_frames(self):
        reader = wire.FrameReader()
        got = []
        for i in range(len(self.stream)):
            reader.feed(self.stream[i:i + 1])
            got += [plain(f) for f in reader.frames()]
        self.assertEqual(len(got), len(self.expect))
        self.assertTrue(all(close(g, e) for g, e in zip(got, self.expect)))

    def test_every_truncation_is_refused_with_a_reason(self):
        at = 0
        while at < len(self.stream):
            (length,) = struct.unpack_from("<I", self.stream, at)
            (kind,) = struct.unpack_from("<H", self.stream, at + 4)
            payload = self.stream[at + 6:at + 4 + length]
            for cut in sorted({0, len(payload) // 2, len(payload) - 1}):  # every payload is exact
                with self.assertRaises(wire.ProtocolError):
                    wire.decode(kind, payload[:cut])
            with self.assertRaises(wire.ProtocolError) as trailing:
                wire.decode(kind, payload + b"\0")
            self.assertIn("trailing", str(trailing.exception))
            at += 4 + length

    def test_frames_before_a_damaged_one_are_kept(self):
        reader = wire.FrameReader()
        first = self.stream[:struct.unpack_from("<I", self.stream, 0)[0] + 4]
        reader.feed(first + struct.pack("<IHI", 6, 99, 0))
        got = []
        with self.assertRaises(wire.ProtocolError):
            for f in reader.frames():
                got.append(f)
        self.assertEqual([f["type"] for f in got], ["hello"])

    def test_damaged_frames_are_refused(self):
        cases = [
            (struct.pack("<IH", 1, 3), "too short"),
            (struct.pack("<IH", 65 << 20, 3), "refused"),
            (struct.pack("<IHI", 6, 99, 0), "unknown frame type 99"),
            (struct.pack("<IHIBI", 11, 2, 1, 3, 0), "unknown stroke state 3"),
            (struct.pack("<IHII16fII3I", 2 + 8 + 64 + 4 + 4 + 12, 3, 1, 0, *([0.0] * 16), 0, 1, 0, 1, 2),
             "out of range"),
            (struct.pack("<IHII16fI", 2 + 8 + 64 + 4, 3, 1, 0, *([0.0] * 16), 1 << 30), "exceeds the frame"),
            (struct.pack("<IHIB", 7, 7, 0, 2), "input_ended"),
            (struct.pack("<IHIH3f", 2 + 4 + 2 + 12, 8, 1, 0, 0.5, 2.0, 0.5), "colour"),
            (struct.pack("<IHHH2s", 8, 1, 5, 2, b"\xff\xfe"), "UTF-8"),
        ]
        for data, why in cases:
            reader = wire.FrameReader()
            reader.feed(data)
            with self.assertRaises(wire.ProtocolError) as e:
                list(reader.frames())
            self.assertIn(why, str(e.exception))


class ViewerFrames(unittest.TestCase):
    def test_write_the_frames_the_cpp_side_checks(self):
        rotation = (0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0)
        frames = [
            (wire.encode_hello("inkshape live (Blender) 0.1"),
             {"type": "hello", "version": wire.VERSION, "name": "inkshape live (Blender) 0.1"}),
            (wire.encode_hello("old viewer", version=3), {"type": "hello", "version": 3, "name": "old viewer"}),
        ]
        for name, kind in wire.COMMAND_KINDS.items():
            argument = {"mode": "next", "export": "/tmp/out", "choose_alternative": "2"}.get(name, "")
            frames.append((wire.encode_command(name, argument),
                           {"type": "command", "kind": kind, "argument": argument}))
        frames.append((wire.encode_camera(rotation, True, 12.5),
                       {"type": "camera", "rotation": list(rotation), "perspective": True, "eye_distance": 12.5}))
        frames.append((wire.encode_camera(rotation), {"type": "camera", "rotation": list(rotation),
                                                      "perspective": False, "eye_distance": 20.0}))
        frames.append((wire.encode_handle_drag(612.5, 300.25, 620.0, 296.0, 1),
                       {"type": "handle_drag", "x0": 612.5, "y0": 300.25, "x": 620.0, "y": 296.0, "state": 1}))
        with open(os.path.join(FIXTURES, "viewer_frames.bin"), "wb") as f:
            for data, _ in frames:
                f.write(data)
        with open(os.path.join(FIXTURES, "viewer_frames.json"), "w") as f:
            json.dump([e for _, e in frames], f)
        with self.assertRaises(ValueError):
            wire.encode_camera((1.0, 0.0))


if __name__ == "__main__":
    unittest.main(verbosity=2)
