"""Grease Pencil: strokes made by script become closed meshes whose silhouette is the strokes'.

    blender -b --factory-startup --python grease_pencil_test.py -- ADDON_DIR BUILD_DIR WORK_DIR SKETCHES

In Blender's front view: a hand-drawn loop (wobble, a gap where it should close; seeded) for blobs,
the bean's contour (a cusp and a tee) for contour mode, a wavy stroke for curves. Each model must be
closed (every edge between two faces), lie where the strokes are, and cover their inside as seen from
the view: IoU >= 0.95 against the strokes filled even-odd. A drawing that cannot be modelled is an
error carrying inkshape's own reason, and makes no object.
"""

import json
import math
import os
import random
import sys

import bpy
from mathutils import Euler

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

addon_dir, build, work, sketches = harness.arguments()
harness.install_addon(addon_dir, work)


def look_from_front():
    """The 3D view turned to Blender's front view (numpad 1), orthographic: the strokes' view."""
    for window in bpy.context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                region = area.spaces.active.region_3d
                region.view_perspective = "ORTHO"
                region.view_rotation = Euler((math.pi / 2, 0, 0)).to_quaternion()
                return True
    return False


harness.check(look_from_front(), "the 3D view looks from the front")


def grease_pencil(strokes, name):
    """A Grease Pencil object with one frame holding `strokes` (lists of world xyz), active."""
    gp = bpy.data.grease_pencils.new(name)
    layer = gp.layers.new("ink", set_active=True)
    frame = layer.frames.new(1)
    for pts in strokes:
        s = frame.strokes.new()
        s.points.add(len(pts))
        for p, q in zip(s.points, pts):
            p.co = q
            p.pressure = 1.0
    obj = bpy.data.objects.new(name, gp)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    return obj


def hand_loop(seed, centre, rx, rz):
    """An ellipse as a hand draws it in the xz plane: a slow wobble, jitter, and a gap at the end."""
    rnd = random.Random(seed)
    phase = rnd.uniform(0, 6.28)
    n = 90
    pts = []
    for k in range(n - 3):  # the last few points missing: the loop does not close
        t = 2 * math.pi * k / n
        w = 1 + 0.02 * math.sin(3 * t + phase) + rnd.gauss(0, 0.002)
        pts.append((centre[0] + rx * w * math.cos(t), 0.0, centre[2] + rz * w * math.sin(t)))
    return pts


def bean_strokes():
    with open(os.path.join(sketches, "bean.json")) as f:
        doc = json.load(f)
    return [[((x - 512) / 100, 0.0, (384 - y) / 100) for x, y in s["points"]] for s in doc["strokes"]]


def model(mode):
    before = set(bpy.data.objects)
    bpy.ops.inkshape.from_grease_pencil(mode=mode)
    return [o for o in bpy.data.objects if o not in before]


def closed(obj):
    edges = {}
    for poly in obj.data.polygons:
        for key in poly.edge_keys:
            edges[key] = edges.get(key, 0) + 1
    return bool(edges) and all(n == 2 for n in edges.values())


def inside(poly, x, y):
    """Even-odd: is (x, y) inside the closed polyline?"""
    c = False
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            c = not c
    return c


def silhouette_iou(objects, strokes, cells=160):
    """IoU, in the front view's xz plane, of the objects' projected triangles and the strokes."""
    polys = [[(p[0], p[2]) for p in s] for s in strokes]
    xs = [p[0] for s in polys for p in s]
    zs = [p[1] for s in polys for p in s]
    lo, size = (min(xs) - 0.5, min(zs) - 0.5), max(max(xs) - min(xs), max(zs) - min(zs)) + 1.0
    h = size / cells
    covered = set()
    for obj in objects:
        world = [obj.matrix_world @ v.co for v in obj.data.vertices]
        for poly in obj.data.polygons:
            tri = [((world[i].x - lo[0]) / h, (world[i].z - lo[1]) / h) for i in poly.vertices]
            covered |= raster(tri)
    drawn = set()
    for i in range(cells):
        for j in range(cells):
            x, y = lo[0] + (i + 0.5) * h, lo[1] + (j + 0.5) * h
            if sum(inside(p, x, y) for p in polys) % 2:
                drawn.add((i, j))
    return len(covered & drawn) / max(1, len(covered | drawn))


def raster(tri):
    """The grid cells whose centres a triangle (in cell units) covers."""
    (ax, ay), (bx, by), (cx, cy) = tri
    d = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    if abs(d) < 1e-12:
        return set()
    out = set()
    for i in range(int(min(ax, bx, cx)), int(max(ax, bx, cx)) + 1):
        for j in range(int(min(ay, by, cy)), int(max(ay, by, cy)) + 1):
            px, py = i + 0.5, j + 0.5
            u = ((bx - px) * (cy - py) - (cx - px) * (by - py)) / d
            v = ((cx - px) * (ay - py) - (ax - px) * (cy - py)) / d
            if u >= 0 and v >= 0 and u + v <= 1:
                out.add((i, j))
    return out


def check_model(mode, strokes, iou_bound):
    gp = grease_pencil(strokes, "sketch_" + mode)
    objects = model(mode)
    harness.check(len(objects) >= 1, "%s: the strokes became %d objects" % (mode, len(objects)))
    bpy.context.view_layer.update()
    for obj in objects:
        harness.check(closed(obj), "%s: %s is closed" % (mode, obj.name))
    if iou_bound:
        iou = silhouette_iou(objects, strokes)
        harness.check(iou >= iou_bound, "%s: the silhouette matches the strokes, IoU %.3f" % (mode, iou))
    gp.hide_set(True)
    return objects


for seed in (1, 2):
    check_model("blobs", [hand_loop(seed, (1.0, 0.0, 2.0), 1.5, 1.0)], 0.95)
check_model("contour", bean_strokes(), 0.95)
tube = check_model("curves", [[(-2 + 0.05 * k, 0.0, 1 + 0.3 * math.sin(0.1 * k)) for k in range(80)]], None)
span = [tube[0].matrix_world @ v.co for v in tube[0].data.vertices]
harness.check(min(p.x for p in span) < -1.8 and max(p.x for p in span) > 1.7, "curves: the tube spans the stroke")

# A contour drawing that cannot be completed: inkshape's reason in the error, and no object.
grease_pencil([[(0.1 * k, 0.0, 0.0) for k in range(30)]], "open_segment")
before = len(bpy.data.objects)
try:
    bpy.ops.inkshape.from_grease_pencil(mode="contour")
    harness.check(False, "an open segment is refused")
except RuntimeError as e:
    print("reason: %s" % e)
    harness.check("open segment: stroke 0" in str(e), "an open segment is refused with inkshape's reason: %s"
                  % str(e).strip())
harness.check(len(bpy.data.objects) == before, "a refused drawing adds no object")
os._exit(0)
