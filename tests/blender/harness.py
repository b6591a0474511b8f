"""What the add-on's Blender tests share: installing the add-on as a user does, a daemon to talk to,
and waiting on the live link the way Blender's timer drives it.

Each test runs as  blender -b --factory-startup --python TEST.py -- ADDON_DIR BUILD_DIR WORK_DIR ...
with BLENDER_USER_SCRIPTS pointing into WORK_DIR, so the install touches nothing of the machine's.
"""

import os
import shutil
import subprocess
import sys
import time
import zipfile

import bpy


def arguments():
    """The arguments after Blender's `--`."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def install_addon(addon_dir, work):
    """Zips the add-on's folder and installs and enables the zip through Blender's preferences."""
    os.makedirs(work, exist_ok=True)
    archive = os.path.join(work, "inkshape_live.zip")
    with zipfile.ZipFile(archive, "w") as z:
        for name in sorted(os.listdir(os.path.join(addon_dir, "inkshape_live"))):
            if name.endswith(".py"):
                z.write(os.path.join(addon_dir, "inkshape_live", name), "inkshape_live/" + name)
    bpy.ops.preferences.addon_install(filepath=archive, overwrite=True)
    bpy.ops.preferences.addon_enable(module="inkshape_live")
    import inkshape_live  # noqa: F401  (installed above)
    where = os.path.dirname(sys.modules["inkshape_live"].__file__)
    check(where.startswith(os.environ.get("BLENDER_USER_SCRIPTS", "")), "the add-on loads from its install: " + where)
    return sys.modules["inkshape_live"]


CHILDREN = []  # daemons a test started: stopped when it fails


def check(condition, what):
    """A test's assertion: says what held, or stops the daemons and Blender with exit code 1."""
    if not condition:
        print("FAILED: " + what, flush=True)
        for child in CHILDREN:
            child.kill()
        os._exit(1)
    print("ok: " + what, flush=True)


def start_daemon(build, args, log_path):
    """inkshaped with `args` (its socket, after --socket, removed first); its log in log_path."""
    sock = args[args.index("--socket") + 1]
    if os.path.exists(sock):
        os.unlink(sock)
    log = open(log_path, "w")
    child = subprocess.Popen([os.path.join(build, "host", "inkshaped")] + args, stdout=log, stderr=log)
    CHILDREN.append(child)
    return child


def wait_socket(path, timeout=20.0):
    until = time.monotonic() + timeout
    while time.monotonic() < until and not os.path.exists(path):
        time.sleep(0.02)
    check(os.path.exists(path), "the daemon listens on " + path)


def drive(session, until, timeout=60.0, step=0.005):
    """Calls the session's tick (what Blender's timer calls) until `until()` holds or the timeout."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        session.tick()
        if until():
            return True
        time.sleep(step)
    return False


def fresh_dir(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path
