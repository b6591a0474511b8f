#!/usr/bin/env python3
"""Plays a demo's viewer side: turns the view and presses the buttons between the pen's strokes.

    demo_director.py SOCKET SCRIPT.json

A pen trace cannot orbit the view or press a viewer's buttons; a person at the tablet does both
between strokes. The script lists steps, each {"after": "stroke N" | "status", "send": [...]}:
wait until the daemon has taken the pen's N-th stroke (its ink ended and the status line that
follows), or for the next status line; then send `{"camera": [9 floats]}` (world to view,
row-major) or `{"command": KIND, "argument": ...}`. It speaks docs/protocol.md through the Blender
add-on's codec (blender/inkshape_live/wire.py and link.py, which need no Blender).
"""

import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender"))
from inkshape_live import link, wire  # noqa: E402


def frames_for(send):
    out = []
    for item in send:
        if "camera" in item:
            out.append(wire.encode_camera(item["camera"]))
        else:
            out.append(wire.encode_command(item["command"], item.get("argument", "")))
    return out


class Director:
    def __init__(self, path):
        self.link = link.Link(path, retry_seconds=0.1, name="inkshape demo director")
        self.ended_strokes = 0
        self.statuses = 0
        self.status_at_end = {}  # stroke number -> status lines seen when its ink ended

    def pump(self):
        for f in self.link.poll():
            if f["type"] == "ink" and f["state"] == 1:
                self.ended_strokes += 1
                self.status_at_end[self.ended_strokes] = self.statuses
            elif f["type"] == "status":
                self.statuses += 1
                print("director: daemon says %s: %s" % (f["mode"], f["text"]), flush=True)

    def wait(self, condition, what, timeout):
        until = time.monotonic() + timeout
        while time.monotonic() < until:
            self.pump()
            if condition():
                return
            time.sleep(0.005)
        sys.exit("director: gave up waiting for %s (%s)" % (what, self.link.status))

    def play(self, steps, timeout):
        self.wait(lambda: self.link.connected, "the daemon", timeout)
        sent_at = self.statuses
        for step in steps:
            after = step["after"]
            if after.startswith("stroke "):
                n = int(after.split()[1])
                self.wait(lambda: self.ended_strokes >= n, after, timeout)
                sent_at = self.status_at_end[n]
            self.wait(lambda: self.statuses > sent_at, "the status after " + after, timeout)
            sent_at = self.statuses
            for data in frames_for(step["send"]):
                self.link.send(data)
            print("director: after %s sent %s" % (after, json.dumps(step["send"])[:120]), flush=True)
        self.wait(lambda: self.link.flushed, "the last frames to go", timeout)
        self.link.close()


def main():
    if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) == 2 else 2
    with open(sys.argv[2]) as f:
        script = json.load(f)
    Director(sys.argv[1]).play(script["steps"], script.get("timeout", 60))
    return 0


if __name__ == "__main__":
    sys.exit(main())
