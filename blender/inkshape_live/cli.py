"""Runs the `inkshape` command on a document, without blocking Blender. No bpy.

`Job` starts the command in the background; `poll()` says whether it has finished, and `result()`
gives the parts of its OBJ or raises CliError with the command's own reason (its stderr's last
line: "no valid configuration: ...", "strokes[0]: ..."). `run()` waits, for scripts and tests.
"""

import json
import os
import shutil
import subprocess
import tempfile
import time

from . import obj_parts


class CliError(Exception):
    """The command could not be run, or it refused the document (its reason is the message)."""


def find_cli(configured=""):
    """The inkshape command: the configured path, $INKSHAPE_CLI, or `inkshape` on PATH."""
    for candidate in (configured, os.environ.get("INKSHAPE_CLI", ""), shutil.which("inkshape") or ""):
        if candidate:
            return candidate
    raise CliError("the inkshape command is not found: set its path in the add-on's preferences, "
                   "or $INKSHAPE_CLI")


class Job:
    """`inkshape inflate` (a sketch/1 document) or `inkshape run` (session/1) on `document`."""

    def __init__(self, cli, document, timeout=120.0):
        self.folder = tempfile.mkdtemp(prefix="inkshape-blender-")
        self.input = os.path.join(self.folder, "drawing.json")
        self.output = os.path.join(self.folder, "model.obj")
        with open(self.input, "w") as f:
            json.dump(document, f)
        command = "run" if document.get("inkshape") == "session/1" else "inflate"
        self.deadline = time.monotonic() + timeout
        self.timeout = timeout
        self.timed_out = False
        try:
            self.process = subprocess.Popen([cli, command, self.input, "-o", self.output],
                                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        except OSError as e:
            self.cleanup()
            raise CliError("cannot run %s: %s" % (cli, e.strerror or e)) from None

    def poll(self):
        """True once the command has finished (or was stopped for taking too long)."""
        if self.process.poll() is not None:
            return True
        if time.monotonic() > self.deadline:
            self.process.kill()
            self.process.wait()
            self.timed_out = True
            return True
        return False

    def result(self):
        """The model's parts, [(name, positions, normals, indices)], in inkshape's world units."""
        try:
            _, err = self.process.communicate()
            reason = err.decode("utf-8", "replace").strip().splitlines()
            if self.timed_out:
                raise CliError("inkshape took longer than %g s and was stopped" % self.timeout)
            if self.process.returncode != 0:
                why = reason[-1] if reason else "inkshape stopped (%d)" % self.process.returncode
                raise CliError(why.replace(self.input + ": ", ""))
            try:
                with open(self.output) as f:
                    return obj_parts.read_parts(f.read())
            except (OSError, obj_parts.ObjError) as e:
                raise CliError("inkshape's model could not be read: %s" % e) from None
        finally:
            self.cleanup()

    def cleanup(self):
        shutil.rmtree(self.folder, ignore_errors=True)


def run(cli, document, timeout=120.0):
    """Runs the command to its end; the parts, or CliError."""
    job = Job(cli, document, timeout)
    while not job.poll():
        time.sleep(0.01)
    return job.result()
