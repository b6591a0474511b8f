"""inkshape models (a CLI run's parts) as Blender objects, and the operators that make them (bpy).

From Grease Pencil: the active frame's strokes seen from the view become a blob, contour or curves
model where the strokes were. Import: a session/1 file replayed by `inkshape run`, without the
glTF importer (Debian's numpy breaks Blender 3.4's). Both run the command in the background when
invoked from the UI (a modal timer polls it, so Blender never freezes), and to the end when called
from a script.
"""

import json

import bpy
from bpy.props import EnumProperty, StringProperty
from bpy_extras.io_utils import ImportHelper
from mathutils import Matrix

from . import cli, grease_pencil, meshes, view_camera
from .meshes import Y_UP_TO_Z_UP

MODELS = "inkshape models"


def add_model(parts, matrix, label):
    """One object per part (named as the export names it), placed by `matrix`; the objects."""
    coll = meshes.collection(MODELS)
    out = []
    for name, positions, normals, indices in parts:
        obj = meshes.new_object(name, coll)
        meshes.fill_mesh(obj.data, positions, normals, indices)
        obj.matrix_world = matrix
        obj["inkshape_model"] = label
        out.append(obj)
    return out


def cli_path(context):
    prefs = context.preferences.addons.get(__package__)
    return cli.find_cli(prefs.preferences.cli_path if prefs else "")


class _BackgroundRun:
    """Runs a cli.Job: to the end in execute(), polled by a modal timer after invoke()."""

    _job = None
    _timer = None

    def prepare(self, context):
        """(document, placement matrix, label), or raises with the reason."""
        raise NotImplementedError

    def execute(self, context):
        try:
            document, matrix, label = self.prepare(context)
            objects = add_model(cli.run(cli_path(context), document), matrix, label)
        except (cli.CliError, grease_pencil.DrawingError, OSError, ValueError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, "inkshape: %d parts" % len(objects))
        return {"FINISHED"}

    def invoke(self, context, event):
        try:
            document, self._matrix, self._label = self.prepare(context)
            self._job = cli.Job(cli_path(context), document)
        except (cli.CliError, grease_pencil.DrawingError, OSError, ValueError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self._timer = context.window_manager.event_timer_add(0.05, window=context.window)
        context.window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type != "TIMER" or not self._job.poll():
            return {"PASS_THROUGH"}
        context.window_manager.event_timer_remove(self._timer)
        try:
            objects = add_model(self._job.result(), self._matrix, self._label)
        except cli.CliError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, "inkshape: %d parts" % len(objects))
        return {"FINISHED"}


class INKSHAPE_OT_from_grease_pencil(_BackgroundRun, bpy.types.Operator):
    """Model the active Grease Pencil frame's strokes, seen from this view, with inkshape"""

    bl_idname = "inkshape.from_grease_pencil"
    bl_label = "Model from Grease Pencil"
    bl_options = {"REGISTER", "UNDO"}

    mode: EnumProperty(name="Mode", items=(
        ("blobs", "Blobs", "each closed stroke inflates into a blob (seed ch. 4)"),
        ("contour", "Contour", "the strokes are a contour drawing with tees and cusps (seed ch. 3)"),
        ("curves", "Curves", "each stroke is a 3D curve made a tube (seed ch. 5)")), default="blobs")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "GPENCIL"

    def prepare(self, context):
        strokes = grease_pencil.frame_strokes(context.active_object, context.scene.frame_current)
        projection = grease_pencil.Projection(strokes, view_camera.view_matrix(context))
        doc = grease_pencil.document(strokes, projection, self.mode)
        return doc, projection.model_matrix(), "grease pencil (%s)" % self.mode


class INKSHAPE_OT_import_session(_BackgroundRun, bpy.types.Operator, ImportHelper):
    """Replay an inkshape session/1 (or sketch/1) document and import its model"""

    bl_idname = "inkshape.import_session"
    bl_label = "Import inkshape session"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def prepare(self, context):
        with open(self.filepath) as f:
            try:
                doc = json.load(f)
            except json.JSONDecodeError as e:
                raise ValueError("%s is not JSON: %s" % (self.filepath, e)) from None
        if not isinstance(doc, dict) or doc.get("inkshape") not in ("session/1", "sketch/1"):
            raise ValueError("%s is not an inkshape session/1 or sketch/1 document" % self.filepath)
        return doc, Matrix(Y_UP_TO_Z_UP), bpy.path.basename(self.filepath)

    def invoke(self, context, event):
        if not self.filepath:
            return ImportHelper.invoke(self, context, event)
        return _BackgroundRun.invoke(self, context, event)


def menu_import(self, context):
    self.layout.operator(INKSHAPE_OT_import_session.bl_idname, text="inkshape session (.json)")


CLASSES = (INKSHAPE_OT_from_grease_pencil, INKSHAPE_OT_import_session)
