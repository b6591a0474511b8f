"""The live session: a link to inkshaped, polled by a Blender timer, applied to the scene (bpy).

`LiveSession.tick()` is all the timer does: read what arrived (never waiting), apply it, and send
the view's orbit when it changed. Faults land in the status line and in Blender's report line; the
link reconnects by itself.
"""

import time

import bpy

from . import link as link_module
from . import live_scene, view_camera, wire


class LiveSession:
    """One connection's state: the link, the objects it keeps, and its pen-up latencies."""

    def __init__(self, socket_path, send_view=False):
        self.link = link_module.Link(socket_path)
        self.scene = live_scene.LiveScene()
        self.send_view = send_view
        self.pen_up_at = None
        self.latencies = []  # seconds from a stroke's end (its last ink frame) to its object updated
        self.reported_faults = 0
        self.last_camera = None

    @property
    def status(self):
        return self.link.status

    def tick(self):
        """One timer step; returns the seconds until the next."""
        frames = self.link.poll()
        for f in frames:
            if f["type"] == "ink" and f["state"] == 1:
                self.pen_up_at = time.monotonic()
        if frames and self.scene.apply(frames) and self.pen_up_at is not None:
            if any(f["type"] == "mesh" for f in frames):
                self.latencies.append(time.monotonic() - self.pen_up_at)
                self.pen_up_at = None
        if self.send_view and self.link.connected and self.link.daemon_version >= 4:
            self._send_camera()
        self._report_faults()
        return 0.01 if self.link.connected else 0.25

    def command(self, kind, argument=""):
        """Sends a command (undo, redo, mode, complete, ...); False without a daemon."""
        return self.link.send(wire.encode_command(kind, argument))

    def close(self):
        self.link.close()
        self.link.status = "disconnected"

    def _send_camera(self):
        camera = view_camera.current()
        if camera is None or camera == self.last_camera:
            return
        self.last_camera = camera
        rotation, perspective, distance = camera
        self.link.send(wire.encode_camera(rotation, perspective, distance))

    def _report_faults(self):
        faults = self.link.faults
        if len(faults) > self.reported_faults:
            for why in faults[self.reported_faults:]:
                print("inkshape live: " + why)
                if bpy.app.background:
                    continue
                try:
                    bpy.ops.inkshape.report_fault(message=why)
                except RuntimeError:
                    pass  # no window to report in (while a file loads): the panel still shows it
            self.reported_faults = len(faults)


class Sessions:
    """The add-on's one live session (or none), and the timer that drives it."""

    def __init__(self):
        self.live = None
        self.timer = self._tick  # one bound method: timers are registered and found by identity

    def connect(self, socket_path, send_view=False):
        self.disconnect()
        self.live = LiveSession(socket_path, send_view)
        self.live.tick()
        if not bpy.app.timers.is_registered(self.timer):
            bpy.app.timers.register(self.timer, first_interval=0.01, persistent=True)
        return self.live

    def disconnect(self):
        if self.live is not None:
            self.live.close()
        self.live = None
        if bpy.app.timers.is_registered(self.timer):
            bpy.app.timers.unregister(self.timer)

    def _tick(self):
        if self.live is None:
            return None
        try:
            return self.live.tick()
        except Exception as e:  # a bug must not take Blender's timers down: say it, and go on
            self.live.link.close("inkshape live failed: %s" % e)
            return 0.5


SESSIONS = Sessions()
