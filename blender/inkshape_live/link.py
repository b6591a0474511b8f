"""The live link to inkshaped: a non-blocking Unix socket client that reconnects on its own.

`Link.poll()` never waits: it connects if it may, reads what the socket has, and returns the
frames that arrived. Blender calls it from a timer (see live.py); tests call it in a loop. No bpy.
"""

import os
import socket
import time

from . import wire

CLIENT_NAME = "inkshape live (Blender) 0.1"


def default_socket_path():
    """Where inkshaped listens by default: $XDG_RUNTIME_DIR/inkshape.sock, else /tmp/inkshape.sock."""
    runtime = os.environ.get("XDG_RUNTIME_DIR")
    return os.path.join(runtime if runtime else "/tmp", "inkshape.sock")


class Link:
    """One connection to a daemon. `status` says, in words, how the link is (for the panel)."""

    def __init__(self, path, retry_seconds=0.5, read_budget=8 << 20, name=CLIENT_NAME):
        self.path = path
        self.name = name  # what the daemon's log calls this viewer
        self.retry_seconds = retry_seconds
        self.read_budget = read_budget  # bytes read per poll, so one poll stays short
        self.sock = None
        self.reader = None
        self.daemon_version = 0
        self.daemon_name = ""
        self.status = "not connected"
        self.faults = []  # every fault, in words, oldest first (the report line shows the last)
        self.connects = 0
        self._next_try = 0.0
        self._outbox = bytearray()

    @property
    def connected(self):
        return self.sock is not None and self.daemon_version > 0

    @property
    def flushed(self):
        """Everything queued has gone to the daemon."""
        return not self._outbox

    def close(self, why=None):
        """Drops the connection; with `why`, it is a fault and the link retries."""
        if self.sock is not None:
            self.sock.close()
        self.sock = None
        self.reader = None
        self.daemon_version = 0
        self._outbox.clear()
        self._next_try = time.monotonic() + self.retry_seconds
        if why:
            self.faults.append(why)
            self.status = why + "; reconnecting"

    def send(self, data):
        """Queues a frame for the daemon; False when there is no daemon to send it to."""
        if not self.connected:
            return False
        self._outbox += data
        broken = self._flush()
        if broken:
            self.close(broken)
        return True

    def poll(self):
        """The frames that arrived since the last poll (maybe none). Never blocks."""
        if self.sock is None and not self._connect():
            return []
        broken = self._flush()
        frames = self._read()  # what the daemon sent before it went, too
        if broken and self.sock is not None:
            self.close(broken)
        return frames

    def _connect(self):
        if time.monotonic() < self._next_try:
            return False
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.setblocking(False)
        try:
            s.connect(self.path)
        except OSError as e:
            s.close()
            self._next_try = time.monotonic() + self.retry_seconds
            why = "no daemon at %s (%s)" % (self.path, e.strerror or e)
            if not self.faults or self.faults[-1] != why:
                self.faults.append(why)
            self.status = why + "; retrying"
            return False
        self.sock = s
        self.reader = wire.FrameReader()
        self.status = "connecting to " + self.path
        self._outbox += wire.encode_hello(self.name)
        return True

    def _flush(self):
        """Sends what it can; the fault in words when the daemon is gone, else None."""
        while self._outbox and self.sock is not None:
            try:
                n = self.sock.send(self._outbox)
            except BlockingIOError:
                return None
            except OSError as e:
                return "daemon gone (%s)" % (e.strerror or e)
            del self._outbox[:n]
        return None

    def _read(self):
        got, ended = 0, None
        while got < self.read_budget:
            try:
                data = self.sock.recv(1 << 20)
            except BlockingIOError:
                break
            except InterruptedError:
                continue
            except OSError as e:
                ended = "daemon gone (%s)" % (e.strerror or e)
                break
            if not data:
                ended = "daemon gone (it closed the connection)"
                break
            got += len(data)
            self.reader.feed(data)
        frames = []
        try:
            for f in self.reader.frames():
                self._check(f)
                frames.append(f)
        except wire.ProtocolError as e:
            ended = "protocol error from the daemon: %s" % e
        if ended:
            self.close(ended)
        return frames

    def _check(self, frame):
        if self.daemon_version == 0:
            if frame["type"] != "hello":
                raise wire.ProtocolError("the first frame is %s, not hello: not an inkshape daemon" % frame["type"])
            if frame["version"] < 1:
                raise wire.ProtocolError("the daemon says protocol version %d" % frame["version"])
            self.daemon_version = frame["version"]
            self.daemon_name = frame["name"]
            self.connects += 1
            self.status = "connected to %s (protocol %d)" % (frame["name"], frame["version"])
            if frame["version"] > wire.VERSION:
                self.status += "; newer than this add-on's %d" % wire.VERSION
        elif frame["type"] == "status":
            self.status = "%s: %s" % (frame["mode"], frame["text"])
