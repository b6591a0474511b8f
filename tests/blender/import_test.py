"""Import: a session/1 file replayed through `inkshape run`, without Blender's glTF importer.

    blender -b --factory-startup --python import_test.py -- ADDON_DIR BUILD_DIR WORK_DIR SESSION

The imported objects must be the parts `inkshape run` writes to an OBJ (run here on its own): the
same names, vertex and face counts, and world positions (y up -> z up) within 1e-5. A file that is
not a session is refused with the reason, and imports nothing.
"""

import os
import subprocess
import sys

import bpy
from mathutils import Vector

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

addon_dir, build, work, session = harness.arguments()
harness.install_addon(addon_dir, work)
truth_path = os.path.join(work, "truth.obj")
subprocess.run([os.environ["INKSHAPE_CLI"], "run", session, "-o", truth_path], check=True, capture_output=True)
truth, name = {}, None
with open(truth_path) as f:
    for line in f:
        if line.startswith("g "):
            name = line[2:].strip()
            truth[name] = ([], 0)
        elif line.startswith("v "):
            truth[name][0].append(Vector([float(x) for x in line.split()[1:4]]))
        elif line.startswith("f "):
            truth[name] = (truth[name][0], truth[name][1] + 1)

before = set(bpy.data.objects)
bpy.ops.inkshape.import_session(filepath=session)
objects = {o.name: o for o in bpy.data.objects if o not in before}
harness.check(sorted(objects) == sorted(truth), "the imported objects are the session's parts: %s" % sorted(objects))
bpy.context.view_layer.update()
worst = 0.0
for name, (positions, faces) in truth.items():
    obj = objects[name]
    harness.check(len(obj.data.vertices) == len(positions) and len(obj.data.polygons) == faces,
                  "%s: %d vertices, %d faces" % (name, len(positions), faces))
    for v, p in zip(obj.data.vertices, positions):
        worst = max(worst, (obj.matrix_world @ v.co - Vector((p.x, -p.z, p.y))).length)
harness.check(worst < 1e-5, "world positions within 1e-5 (worst %.2g)" % worst)

bad = os.path.join(work, "not_a_session.json")
with open(bad, "w") as f:
    f.write('{"inkshape": "session/1", "canvas": {"width": 1024, "height": 768}, "strokes": [{"points": [[1, 2]]}]}')
count = len(bpy.data.objects)
try:
    bpy.ops.inkshape.import_session(filepath=bad)
    harness.check(False, "a broken session is refused")
except RuntimeError as e:
    harness.check("strokes[0]" in str(e), "a broken session is refused naming what is wrong: %s" % str(e).strip())
harness.check(len(bpy.data.objects) == count, "and imports nothing")
os._exit(0)
