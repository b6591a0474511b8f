"""inkshape live: the model drawn on the tablet lands in Blender as it is drawn.

Connects to inkshaped's socket (docs/protocol.md) and keeps one object per part; models Grease
Pencil strokes and imports session/1 documents through the inkshape command. See README, Blender.
"""

bl_info = {
    "name": "inkshape live",
    "author": "inkshape",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > inkshape; File > Import > inkshape session",
    "description": "Live link to the inkshape sketching daemon; Grease Pencil to 3D with inkshape",
    "category": "Import-Export",
}

try:
    import bpy  # noqa: F401
except ImportError:  # outside Blender: the bpy-free modules (wire, link, obj_parts, cli) still import
    bpy = None

if bpy is not None:
    from .addon import register, unregister  # noqa: F401
