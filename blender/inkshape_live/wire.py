"""inkshape's viewer protocol (docs/protocol.md), decoded and encoded in pure Python.

This is a second, independent implementation of the frames, written from the document rather than
from the C++ codec, so that the document is the contract. It needs no bpy: the tests run it under
plain python3 too. Frames are dicts with a "type" key; meshes keep their arrays as array.array.
"""

import array
import struct
import sys

VERSION = 5
MAX_FRAME = 64 << 20  # the longest frame a viewer accepts (docs/protocol.md, Framing)

HELLO, INK, MESH, REMOVE, OVERLAY, STATUS, SCENE_END, PART = 1, 2, 3, 4, 5, 6, 7, 8
COMMAND, HANDLE_DRAG, CAMERA = 16, 17, 18

COMMAND_KINDS = {"mode": 1, "undo": 2, "redo": 3, "choose_alternative": 4, "export": 5, "complete": 6}


class ProtocolError(Exception):
    """A frame that does not decode exactly: the peer is dropped (docs/protocol.md)."""


class _Payload:
    """Reads one payload front to back; every read checks what is left."""

    def __init__(self, data, name):
        self.data = memoryview(data)
        self.at = 0
        self.name = name

    def fail(self, why):
        raise ProtocolError("%s frame: %s" % (self.name, why))

    def take(self, n):
        if n > len(self.data) - self.at:
            self.fail("truncated")
        out = self.data[self.at:self.at + n]
        self.at += n
        return out

    def unpack(self, fmt):
        return struct.unpack("<" + fmt, self.take(struct.calcsize("<" + fmt)))

    def u8(self):
        return self.unpack("B")[0]

    def u16(self):
        return self.unpack("H")[0]

    def u32(self):
        return self.unpack("I")[0]

    def string(self):
        n = self.u16()
        try:
            return bytes(self.take(n)).decode("utf-8")
        except UnicodeDecodeError:
            self.fail("a string is not UTF-8")

    def floats(self, count):
        return self._array("f", count, 4)

    def uints(self, count):
        return self._array("I", count, 4)

    def _array(self, code, count, size):
        if count > (len(self.data) - self.at) // size:
            self.fail("a count of %d exceeds the frame" % count)
        out = array.array(code)
        out.frombytes(self.take(count * size))
        if sys.byteorder == "big":
            out.byteswap()
        return out

    def done(self):
        left = len(self.data) - self.at
        if left:
            self.fail("%d trailing bytes" % left)


def _hello(p):
    return {"version": p.u16(), "name": p.string()}


def _ink(p):
    stroke, state, n = p.u32(), p.u8(), p.u32()
    if state > 2:
        p.fail("unknown stroke state %d" % state)
    return {"stroke": stroke, "state": state, "points": p.floats(3 * n)}


def _mesh(p):
    part, parent = p.u32(), p.u32()
    transform = p.floats(16)
    nv = p.u32()
    positions, normals = p.floats(3 * nv), p.floats(3 * nv)
    nt = p.u32()
    indices = p.uints(3 * nt)
    if nt and max(indices) >= nv:
        p.fail("index %d out of range (%d vertices)" % (max(indices), nv))
    return {"part": part, "parent": parent, "transform": transform, "positions": positions,
            "normals": normals, "indices": indices}


def _overlay(p):
    curves = []
    for _ in range(p.u32()):
        label, n = p.u8(), p.u32()
        curves.append({"label": label, "points": p.floats(2 * n)})
    return {"curves": curves}


def _scene_end(p):
    parts, ended = p.u32(), p.u8()
    if ended > 1:
        p.fail("input_ended must be 0 or 1")
    return {"parts": parts, "input_ended": ended == 1}


def _part(p):
    part, name = p.u32(), p.string()
    colour = p.unpack("3f")
    if not all(0.0 <= c <= 1.0 for c in colour):
        p.fail("a colour component is outside 0-1")
    return {"part": part, "name": name, "colour": colour}


_DECODERS = {
    HELLO: ("hello", _hello),
    INK: ("ink", _ink),
    MESH: ("mesh", _mesh),
    REMOVE: ("remove", lambda p: {"part": p.u32()}),
    OVERLAY: ("overlay", _overlay),
    STATUS: ("status", lambda p: {"mode": p.string(), "text": p.string()}),
    SCENE_END: ("scene_end", _scene_end),
    PART: ("part", _part),
}


def decode(frame_type, payload):
    """One daemon -> viewer payload as a dict; ProtocolError for anything that does not decode."""
    if frame_type not in _DECODERS:
        raise ProtocolError("unknown frame type %d" % frame_type)
    name, read = _DECODERS[frame_type]
    p = _Payload(payload, name)
    frame = read(p)
    p.done()
    frame["type"] = name
    return frame


class FrameReader:
    """Splits the byte stream into frames: feed what the socket gave, then take frames."""

    def __init__(self, max_frame=MAX_FRAME):
        self.buffer = bytearray()
        self.max_frame = max_frame

    def feed(self, data):
        self.buffer += data

    def frames(self):
        """Yields every complete frame buffered now, in order; a ProtocolError ends the stream
        (the frames before it have been yielded)."""
        at = 0
        buf = self.buffer
        try:
            while len(buf) - at >= 4:
                (length,) = struct.unpack_from("<I", buf, at)
                if length < 2:
                    raise ProtocolError("frame length %d is too short" % length)
                if length > self.max_frame:
                    raise ProtocolError("frame of %d bytes refused (limit %d)" % (length, self.max_frame))
                if len(buf) - at < 4 + length:
                    break
                (frame_type,) = struct.unpack_from("<H", buf, at + 4)
                frame = decode(frame_type, bytes(buf[at + 6:at + 4 + length]))
                at += 4 + length
                yield frame
        finally:
            del buf[:at]


def _frame(frame_type, payload):
    return struct.pack("<IH", len(payload) + 2, frame_type) + payload


def _string(s):
    b = s.encode("utf-8")[:0xFFFF]
    return struct.pack("<H", len(b)) + b


def encode_hello(name, version=VERSION):
    return _frame(HELLO, struct.pack("<H", version) + _string(name))


def encode_command(kind, argument=""):
    """A command frame; `kind` is a name of COMMAND_KINDS (undo, redo, mode, ...)."""
    return _frame(COMMAND, struct.pack("<B", COMMAND_KINDS[kind]) + _string(argument))


def encode_camera(rotation, perspective=False, eye_distance=20.0):
    """The viewer's orbit (version 4): `rotation` world -> view, nine floats row-major."""
    if len(rotation) != 9:
        raise ValueError("a camera rotation has nine entries")
    return _frame(CAMERA, struct.pack("<9fBf", *rotation, 1 if perspective else 0, eye_distance))


def encode_handle_drag(x0, y0, x, y, state):
    """A hidden contour's control point dragged (version 3); state 0 moving, 1 released, 2 cancelled."""
    return _frame(HANDLE_DRAG, struct.pack("<4fB", x0, y0, x, y, state))
