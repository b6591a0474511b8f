"""Faults: no daemon, a daemon that dies mid-stream, garbage, a peer that is no daemon, a stall.

    blender -b --factory-startup --python faults_test.py -- ADDON_DIR BUILD_DIR WORK_DIR TRACE

Each fault is reported in words (the status line and the faults the report line shows), Blender goes
on (every tick returns), the objects drawn so far stay, and the link reconnects on its own.
"""

import math
import os
import socket
import struct
import sys
import threading

import bpy
from mathutils import Euler

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

addon_dir, build, work, trace = harness.arguments()
harness.fresh_dir(os.path.join(work, "run"))
addon = harness.install_addon(addon_dir, work)
wire = addon.wire
sock = os.path.join(work, "run", "inkshape.sock")


def live_objects():
    return {o.name: o for o in bpy.data.objects if "inkshape_part" in o}


def daemon(speed):
    return harness.start_daemon(build, ["--replay", trace, "--speed", speed, "--socket", sock, "--log-level",
                                        "warning"], os.path.join(work, "run", "daemon.log"))


# No daemon: the connect says so, and the link keeps trying until one comes.
bpy.context.window_manager.inkshape.socket_path = sock
bpy.ops.inkshape.connect()
live = addon.live.SESSIONS.live
harness.check(live.link.faults and live.link.faults[-1].startswith("no daemon at " + sock),
              "with no daemon the fault names the socket: %s" % live.link.faults[-1])
harness.check("retrying" in live.status, "and the status line says it retries")
harness.drive(live, lambda: False, timeout=0.6)
first = daemon("0")
harness.check(harness.drive(live, lambda: "input ended" in live.status, 60), "a daemon that comes later is found")
harness.check(len(live_objects()) == 7, "and its scene arrives")

# A daemon that dies mid-stream: the objects stay, the fault is said, a new daemon is joined.
first.terminate()
first.wait(10)
harness.check(harness.drive(live, lambda: not live.link.connected, 10), "a daemon that goes is noticed")
harness.check("daemon gone" in live.link.faults[-1], "the fault says so: %s" % live.link.faults[-1])
harness.check(len(live_objects()) == 7, "the objects drawn so far stay")
second = daemon("1")
harness.check(harness.drive(live, lambda: live.link.connected and len(live_objects()) >= 1, 30),
              "a restarted daemon is joined")
harness.check(harness.drive(live, lambda: len(live_objects()) < 7, 30), "its (new) scene replaces the old one")
kept = [o.name for o in bpy.data.objects if o.name.endswith("(kept)")]
harness.check(len(kept) >= 1, "parts the new daemon does not have stay in Blender as ordinary objects: %s" % kept)
harness.check(harness.drive(live, lambda: len(live_objects()) >= 1, 30), "it is drawing")
second.kill()  # mid-stream, without a goodbye
second.wait(10)
harness.check(harness.drive(live, lambda: not live.link.connected, 10), "a killed daemon is noticed")


def fake_daemon(script):
    """A server on the socket that plays `script` (a list of byte strings, None: close and accept the
    next connection, "stall": wait until told) to whoever connects; returns (thread, stop event)."""
    if os.path.exists(sock):
        os.unlink(sock)
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(sock)
    server.listen(4)
    stop = threading.Event()

    def run():
        conn = server.accept()[0]
        for step in script:
            if step is None:
                conn.close()
                conn = server.accept()[0]
            elif step == "stall":
                stop.wait(30)
            else:
                conn.sendall(step)
        stop.wait(30)
        conn.close()
        server.close()

    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t, stop


def frame(kind, payload):
    return struct.pack("<IH", len(payload) + 2, kind) + payload


hello = frame(1, struct.pack("<HH", 5, 4) + b"fake")
triangle = frame(3, struct.pack("<II16fI9f9fI3I", 42, 0, *[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 3,
                                *[0, 0, 0, 1, 0, 0, 0, 1, 0], *[0, 0, 1] * 3, 1, 0, 1, 2))
scene_end = frame(7, struct.pack("<IB", 1, 0))
garbage = frame(99, b"\x01\x02\x03")
status = frame(6, struct.pack("<H6sH2s", 6, b"blobs!", 2, b"hi"))
script = [hello, garbage, None, status, None, hello, triangle[:20], "stall", triangle[20:] + scene_end]
fake, stop = fake_daemon(script)
harness.check(harness.drive(live, lambda: any("unknown frame type 99" in f for f in live.link.faults), 10),
              "a frame of garbage is a protocol error that names it: %s" % live.link.faults[-3:])
harness.check(harness.drive(live, lambda: any("not an inkshape daemon" in f for f in live.link.faults), 10),
              "a peer whose first frame is not hello is no daemon, and is said so")
harness.check(harness.drive(live, lambda: live.link.connected, 10), "the link reconnects after each")
harness.drive(live, lambda: False, timeout=0.5)  # half a frame has come, then nothing: ticks return
harness.check("part42" not in live_objects(), "half a mesh frame is not a mesh")
stop.set()
harness.check(harness.drive(live, lambda: "part42" in live_objects(), 10), "the rest of the frame completes it")
harness.check(len(live_objects()["part42"].data.polygons) == 1, "as the triangle it is")
fake.join(5)

# With "Send view", the 3D view's orbit reaches the daemon as a camera frame in inkshape's axes:
# Blender's front view is inkshape's drawing view, its right view a quarter turn about y.
received = bytearray()


def recording_daemon():
    if os.path.exists(sock):
        os.unlink(sock)
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(sock)
    server.listen(1)
    conn = server.accept()[0]
    conn.sendall(hello)
    conn.settimeout(10)
    try:
        while len(received) < 4096:
            data = conn.recv(4096)
            if not data:
                break
            received.extend(data)
    except socket.timeout:
        pass
    conn.close()
    server.close()


def cameras():
    out, at = [], 0
    while at + 6 <= len(received):
        length, kind = struct.unpack_from("<IH", received, at)
        if kind == 18 and at + 4 + length <= len(received):
            out.append(struct.unpack_from("<9fBf", received, at + 6))
        at += 4 + length
    return out


def turn_view(euler):
    for window in bpy.context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                area.spaces.active.region_3d.view_rotation = Euler(euler).to_quaternion()


recorder = threading.Thread(target=recording_daemon, daemon=True)
recorder.start()
bpy.context.window_manager.inkshape.send_view = True
turn_view((math.pi / 2, 0, 0))  # front (numpad 1)
bpy.ops.inkshape.connect()
live = addon.live.SESSIONS.live
harness.check(harness.drive(live, lambda: len(cameras()) >= 1, 10), "the view's orbit is sent")
front = cameras()[-1]
harness.check(max(abs(a - b) for a, b in zip(front[:9], (1, 0, 0, 0, 1, 0, 0, 0, 1))) < 1e-3,
              "Blender's front view is inkshape's drawing view: %s" % (front[:9],))
turn_view((math.pi / 2, 0, math.pi / 2))  # right (numpad 3)
harness.check(harness.drive(live, lambda: len(cameras()) >= 2, 10), "an orbit sends the new view")
right = cameras()[-1]
harness.check(max(abs(a - b) for a, b in zip(right[:9], (0, 0, -1, 0, 1, 0, 1, 0, 0))) < 1e-3,
              "its right view is a quarter turn about y: %s" % (right[:9],))
harness.drive(live, lambda: False, timeout=0.2)
harness.check(len(cameras()) == 2, "an unchanged view is not sent again")
bpy.ops.inkshape.disconnect()
harness.check(addon.live.SESSIONS.live is None and not bpy.app.timers.is_registered(addon.live.SESSIONS.timer),
              "disconnect stops the timer")
try:
    bpy.ops.inkshape.command(kind="undo")
    harness.check(False, "undo without a daemon is refused")
except RuntimeError as e:
    harness.check("not connected" in str(e), "undo without a daemon says it is not connected")
os._exit(0)
