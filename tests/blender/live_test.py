"""Live: inkshaped replays the animal trace; Blender's objects must equal the daemon's export.

    blender -b --factory-startup --python live_test.py -- ADDON_DIR BUILD_DIR WORK_DIR TRACE

When the scene ends, the objects equal the exported scene.obj: the same part names, vertex and face
counts per part, world positions within 1e-5 (scene.obj is y up; Blender's z up), and the same
parent per part as the exported scene.glb's node tree. An undo in the daemon removes the last part
in Blender; the .blend saved and reopened has the same objects, and a redo brings the part back
into the reopened file. Prints the pen-up -> object updated latencies (median, target <= 50 ms).
"""

import json
import os
import statistics
import struct
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

addon_dir, build, work, trace = harness.arguments()
harness.fresh_dir(os.path.join(work, "export"))
addon = harness.install_addon(addon_dir, work)
sock = os.path.join(work, "inkshape.sock")
daemon = harness.start_daemon(build, ["--replay", trace, "--speed", "1", "--socket", sock, "--export",
                                      os.path.join(work, "export"), "--log-level", "info"],
                              os.path.join(work, "daemon.log"))
harness.wait_socket(sock)
bpy.context.window_manager.inkshape.socket_path = sock
bpy.ops.inkshape.connect()
live = addon.live.SESSIONS.live
harness.check(live is not None, "the connect operator starts a live session")
harness.check(bpy.app.timers.is_registered(addon.live.SESSIONS.timer), "a timer polls the link")


def read_obj(path):
    """{group: (positions, triangle count)} of an OBJ, read here, independently of the add-on."""
    parts, name = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith("g "):
                name = line[2:].strip()
                parts[name] = ([], 0)
            elif line.startswith("v "):
                parts[name][0].append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                parts[name] = (parts[name][0], parts[name][1] + 1)
    return parts


def glb_parents(path):
    """{node name: parent node name or None} from a glb's JSON chunk."""
    with open(path, "rb") as f:
        data = f.read()
    length, kind = struct.unpack_from("<II", data, 12)
    gltf = json.loads(data[20:20 + length])
    names = [n.get("name") for n in gltf["nodes"]]
    parents = {n: None for n in names}
    for node in gltf["nodes"]:
        for child in node.get("children", []):
            parents[names[child]] = node.get("name")
    return parents


def live_objects():
    return {o.name: o for o in bpy.data.objects if "inkshape_part" in o}


def scene_final():
    names = live_objects()
    return "input ended" in live.status and names and not any(n.startswith("part") and "_" not in n for n in names)


harness.check(harness.drive(live, scene_final, timeout=90), "the replay's scene arrives, every part named")
export = os.path.join(work, "export")


def exported_names():
    """The parts of the export as it is now (the daemon's writer coalesces: it may lag a change)."""
    try:
        return sorted(read_obj(os.path.join(export, "scene.obj")))
    except (OSError, KeyError, TypeError):
        return []


harness.check(harness.drive(live, lambda: exported_names() == sorted(live_objects()), 20),
              "the daemon exported the scene Blender shows")
truth = read_obj(os.path.join(export, "scene.obj"))
bpy.context.view_layer.update()  # world matrices as Blender evaluates them (the UI does it on redraw)
objects = live_objects()
harness.check(sorted(objects) == sorted(truth), "the objects are the export's parts: %s" % sorted(objects))
worst = 0.0
for name, (positions, faces) in truth.items():
    obj = objects[name]
    harness.check(len(obj.data.vertices) == len(positions) and len(obj.data.polygons) == faces,
                  "%s has the export's %d vertices and %d faces" % (name, len(positions), faces))
    m = obj.matrix_world
    for v, (x, y, z) in zip(obj.data.vertices, positions):
        worst = max(worst, ((m @ v.co) - Vector((x, -z, y))).length)
harness.check(worst < 1e-5, "world positions within 1e-5 of the export (worst %.2g)" % worst)
parents = glb_parents(os.path.join(export, "scene.glb"))
for name, obj in objects.items():
    harness.check((obj.parent.name if obj.parent else None) == parents[name],
                  "%s's parent is %s, as the daemon's hierarchy says" % (name, parents[name]))
    mat = obj.data.materials[0] if obj.data.materials else None
    harness.check(mat is not None and mat.name == name and 0.4 < min(mat.diffuse_color[:3]),
                  "%s has its clay colour as its material" % name)
harness.check(len(objects) == 7, "the animal has 7 parts")

# The daemon's undo (a viewer command) removes the last part in Blender.
last = max(objects.values(), key=lambda o: o["inkshape_part"]).name
counts = {n: len(o.data.vertices) for n, o in objects.items() if n != last}
bpy.ops.inkshape.command(kind="undo")
harness.check(harness.drive(live, lambda: last not in live_objects(), 20), "undo in the daemon removes %s" % last)
after = live_objects()
harness.check({n: len(o.data.vertices) for n, o in after.items()} == counts, "the other parts stay as they were")

# Saved and reopened: the same objects; the link goes on with them.
blend = os.path.join(work, "live.blend")
bpy.ops.wm.save_as_mainfile(filepath=blend)
bpy.ops.wm.open_mainfile(filepath=blend)
reopened = live_objects()
harness.check({n: len(o.data.vertices) for n, o in reopened.items()} == counts, "the reopened .blend has the objects")
bpy.ops.inkshape.command(kind="redo")
harness.check(harness.drive(live, lambda: last in live_objects(), 20), "a redo brings %s back into the reopened file" % last)
harness.check(len(live_objects()) == 7 and sum(o.name.startswith("part") for o in bpy.data.objects) == 7,
              "no object is doubled")

latencies = sorted(1000 * t for t in live.latencies)
harness.check(len(latencies) >= 5, "%d strokes timed" % len(latencies))
median = statistics.median(latencies)
with open(os.path.join(work, "latency.txt"), "w") as f:
    f.write("pen-up -> Blender object updated, ms: median %.1f, max %.1f, n %d\n" % (median, latencies[-1], len(latencies)))
print("pen-up -> Blender object updated: median %.1f ms, max %.1f ms over %d strokes (target <= 50 ms)"
      % (median, latencies[-1], len(latencies)))
daemon.terminate()
daemon.wait(10)
harness.check(daemon.returncode == 0, "the daemon stops cleanly")
os._exit(0)
