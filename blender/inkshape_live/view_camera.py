"""Blender's 3D view as inkshape's camera frame (docs/protocol.md, `camera`), and back (bpy).

A camera frame's rotation maps inkshape's world to the view. Blender's view matrix maps Blender's
world (z up) to the same view axes (x right, y up, z toward the eye), so inkshape's rotation is
Blender's times the y-up to z-up conversion.
"""

import bpy
from mathutils import Matrix

from . import meshes

# Blender's front view (numpad 1): the eye on -y looking along +y, z up; inkshape's drawing view.
FRONT_VIEW = Matrix(((1, 0, 0, 0), (0, 0, 1, 0), (0, -1, 0, 0), (0, 0, 0, 1)))


def view_region():
    """The first 3D view's region data, or None (no window: background mode)."""
    wm = getattr(bpy.context, "window_manager", None)
    for window in (wm.windows if wm else []):
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                return area.spaces.active.region_3d
    return None


def rotation_of(region):
    """World -> view rotation (4x4) of a 3D view, from its view rotation (up to date even before
    Blender has drawn the view, unlike its view matrix)."""
    return region.view_rotation.inverted().to_matrix().to_4x4()


def view_matrix(context=None):
    """World -> view of the view the user looks through (its rotation: the strokes are taken
    orthographically): the context's, the first 3D view's, or the front view without one."""
    region = getattr(context, "region_data", None) if context else None
    region = region or view_region()
    return rotation_of(region) if region else FRONT_VIEW.copy()


def inkshape_rotation(blender_view):
    """inkshape's world -> view rotation (nine floats, row-major) of a Blender view matrix."""
    r = blender_view.to_3x3() @ meshes.Y_UP_TO_Z_UP.to_3x3()
    return tuple(round(r[i][j], 4) for i in range(3) for j in range(3))


def current():
    """(rotation, perspective, eye distance) of the first 3D view, or None without one."""
    region = view_region()
    if region is None:
        return None
    return (inkshape_rotation(rotation_of(region)), bool(region.is_perspective), round(region.view_distance, 3))
