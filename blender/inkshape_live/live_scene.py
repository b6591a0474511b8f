"""The daemon's scene as Blender objects: one object per part, kept in step with the frames (bpy).

Objects carry the part's id as the custom property "inkshape_part", so they are found again after
the .blend is saved and reopened. A part's object is called as the exports call it
("part3_blob3", from the version-5 part frame; "part3" until then), has the part's colour as a
material, and the daemon's parent as its Blender parent.
"""

import time

import bpy

from . import meshes

COLLECTION = "inkshape live"
PART_KEY = "inkshape_part"


class LiveScene:
    """Applies frames to the Blender scene. `applied_at` holds when each part's mesh last changed."""

    def __init__(self, collection_name=COLLECTION):
        self.collection_name = collection_name
        self.poses = {}  # part -> (parent, transform as Matrix), the daemon's
        self.infos = {}  # part -> (name, colour)
        self.unconfirmed = set()  # parts from before a (re)connect, not yet in the new scene
        self.applied_at = {}
        self.kept = 0  # objects of an earlier daemon's scene, left in Blender as ordinary objects

    def objects(self):
        """part id -> object, for the objects of this link."""
        out = {}
        for obj in bpy.data.objects:
            part = obj.get(PART_KEY)
            if part is not None and obj.get("inkshape_collection", COLLECTION) == self.collection_name:
                out[int(part)] = obj
        return out

    def apply(self, frames):
        """Every frame in order; True when an object changed."""
        changed = False
        objects = self.objects()
        for f in frames:
            kind = f["type"]
            if kind == "hello":
                self.unconfirmed = set(objects)
            elif kind == "mesh":
                self._mesh(f, objects)
                changed = True
            elif kind == "part":
                self.infos[f["part"]] = (f["name"], f["colour"])
                if f["part"] in objects:
                    self._name(objects[f["part"]], f["part"])
                changed = True
            elif kind == "remove":
                self._remove(f["part"], objects)
                changed = True
            elif kind == "scene_end":
                changed = self._scene_end(objects) or changed
        if changed:
            self._pose_all(objects)
        return changed

    def _mesh(self, f, objects):
        part = f["part"]
        self.unconfirmed.discard(part)
        obj = objects.get(part)
        if obj is None:
            obj = meshes.new_object("part%d" % part, meshes.collection(self.collection_name))
            obj[PART_KEY] = part
            obj["inkshape_collection"] = self.collection_name
            objects[part] = obj
        meshes.fill_mesh(obj.data, f["positions"], f["normals"], f["indices"])
        self.poses[part] = (f["parent"], meshes.matrix_from_column_major(f["transform"]))
        self._name(obj, part)
        self.applied_at[part] = time.monotonic()

    def _name(self, obj, part):
        name, colour = self.infos.get(part, ("part%d" % part, None))
        if obj.name != name:
            obj.name = name
            obj.data.name = name
        if colour is not None:
            meshes.set_material(obj, meshes.part_material(name, colour))

    def _remove(self, part, objects):
        obj = objects.pop(part, None)
        self.poses.pop(part, None)
        self.infos.pop(part, None)
        self.applied_at.pop(part, None)
        if obj is not None:
            meshes.remove_object(obj)

    def _scene_end(self, objects):
        """After a (re)connect's first scene: parts the daemon no longer has stay in Blender, as
        ordinary objects (the work is not lost), no longer tied to the link."""
        if not self.unconfirmed:
            return False
        for part in self.unconfirmed:
            obj = objects.pop(part, None)
            if obj is not None:
                del obj[PART_KEY]
                obj.name = obj.name + " (kept)"
                self.kept += 1
        self.unconfirmed = set()
        return True

    def _pose_all(self, objects):
        """World matrices from the daemon's transforms: a part with a parent gets the parent's
        inverse in its basis, so its world is the daemon's whatever order the frames came in."""
        for part, obj in objects.items():
            if part not in self.poses:
                continue
            parent, t = self.poses[part]
            parent_obj = objects.get(parent) if parent else None
            if parent_obj is not None and parent in self.poses:
                if obj.parent != parent_obj:
                    obj.parent = parent_obj
                obj.matrix_parent_inverse.identity()
                obj.matrix_basis = self.poses[parent][1].inverted() @ t
            else:
                if obj.parent is not None:
                    obj.parent = None
                obj.matrix_basis = meshes.Y_UP_TO_Z_UP @ t
