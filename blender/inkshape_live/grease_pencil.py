"""A Grease Pencil frame's strokes, seen from a view, as an inkshape document, and the model back
where the strokes were (bpy).

The strokes are projected orthographically along the view (a perspective view is taken as
orthographic along its direction: the strokes lie in a plane facing the view, drawn there). The
canvas (1024 x 768 px, docs/coordinates.md) holds their bounding box at 60 % of its size, so
inkshape's world is the view space scaled by k = 6 s / W about the strokes' centre. The model comes
back through the inverse: view space, then Blender's world.
"""

from mathutils import Matrix, Vector

CANVAS = (1024, 768)
FILL = 0.6  # of the canvas the strokes' bounding box fills


class DrawingError(Exception):
    """Strokes that make no drawing: none, or all of one point."""


def active_frame(layer, current):
    """The layer's frame shown at frame `current`: its active one, or (before Blender has evaluated
    the layer, as in scripts) the last keyframe at or before `current`."""
    if layer.active_frame is not None:
        return layer.active_frame
    shown = [f for f in layer.frames if f.frame_number <= current]
    return max(shown, key=lambda f: f.frame_number) if shown else None


def frame_strokes(gp_object, current_frame):
    """The active layer's active frame's strokes, each [(world xyz Vector, pressure)]."""
    layer = gp_object.data.layers.active
    frame = active_frame(layer, current_frame) if layer is not None else None
    if frame is None:
        raise DrawingError("the Grease Pencil object %s has no active layer and frame" % gp_object.name)
    m = gp_object.matrix_world
    out = []
    for stroke in frame.strokes:
        pts = [(m @ Vector(p.co), p.pressure) for p in stroke.points]
        if len(pts) >= 2:
            out.append(pts)
    if not out:
        raise DrawingError("the active Grease Pencil frame has no strokes of two points or more")
    return out


class Projection:
    """View space <-> canvas pixels for strokes seen through `view` (world -> view, 4x4)."""

    def __init__(self, strokes, view):
        self.view = view
        pts = [view @ p for s in strokes for p, _ in s]
        lo = Vector((min(p.x for p in pts), min(p.y for p in pts), min(p.z for p in pts)))
        hi = Vector((max(p.x for p in pts), max(p.y for p in pts), max(p.z for p in pts)))
        size = max(hi.x - lo.x, (hi.y - lo.y) * CANVAS[0] / CANVAS[1])
        if size <= 1e-9:
            raise DrawingError("the strokes are a single point seen from this view")
        self.centre = (lo + hi) / 2
        self.scale = FILL * CANVAS[0] / size  # pixels per Blender unit

    def to_canvas(self, world_point):
        v = self.view @ world_point
        w, h = CANVAS
        return [w / 2 + self.scale * (v.x - self.centre.x), h / 2 - self.scale * (v.y - self.centre.y)]

    def model_matrix(self):
        """inkshape's world -> Blender's world, for the model the document gives."""
        k = 6.0 * self.scale / CANVAS[0]
        return self.view.inverted() @ Matrix.Translation(self.centre) @ Matrix.Diagonal((1 / k, 1 / k, 1 / k, 1))


def document(strokes, projection, mode):
    """A sketch/1 document (blobs, contour) or session/1 (curves: each stroke a curve made a tube)."""
    drawn = []
    for s in strokes:
        drawn.append({"points": [projection.to_canvas(p) for p, _ in s],
                      "pressure": [min(max(pr, 0.0), 1.0) for _, pr in s]})
    doc = {"inkshape": "sketch/1", "canvas": {"width": CANVAS[0], "height": CANVAS[1]}}
    if mode in ("blobs", "contour"):
        doc.update({"mode": mode, "strokes": drawn})
        return doc
    if mode != "curves":
        raise ValueError("mode is blobs, contour or curves, not %s" % mode)
    ops = [{"op": "mode", "mode": "curves"}]
    for s in drawn:
        ops += [{"op": "curve", "points": s["points"], "pressure": s["pressure"]}, {"op": "cylinder"}]
    doc.update({"inkshape": "session/1", "mode": "curves", "strokes": [], "operations": ops})
    return doc
