"""The add-on's Blender side: preferences, the sidebar panel, the live operators, registration."""

import bpy
from bpy.props import BoolProperty, EnumProperty, StringProperty

from . import link, live, models


class InkshapePreferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    cli_path: StringProperty(name="inkshape command", subtype="FILE_PATH",
                             description="the inkshape command (empty: $INKSHAPE_CLI, or inkshape on PATH)")


class INKSHAPE_OT_connect(bpy.types.Operator):
    """Connect to inkshaped: its scene appears, and follows the pen"""

    bl_idname = "inkshape.connect"
    bl_label = "Connect"

    def execute(self, context):
        settings = context.window_manager.inkshape
        session = live.SESSIONS.connect(settings.socket_path or link.default_socket_path(), settings.send_view)
        if not session.link.connected and session.link.faults:
            self.report({"WARNING"}, session.link.faults[-1] + "; retrying")
        return {"FINISHED"}


class INKSHAPE_OT_disconnect(bpy.types.Operator):
    """Disconnect from inkshaped (the objects stay)"""

    bl_idname = "inkshape.disconnect"
    bl_label = "Disconnect"

    def execute(self, context):
        live.SESSIONS.disconnect()
        return {"FINISHED"}


class INKSHAPE_OT_command(bpy.types.Operator):
    """Ask inkshaped to undo, redo, complete the contour drawing or switch mode"""

    bl_idname = "inkshape.command"
    bl_label = "inkshape command"

    kind: EnumProperty(items=(("undo", "Undo", ""), ("redo", "Redo", ""), ("complete", "Complete", ""),
                              ("mode", "Next mode", "")), default="undo")

    def execute(self, context):
        session = live.SESSIONS.live
        if session is None or not session.command(self.kind, "next" if self.kind == "mode" else ""):
            self.report({"ERROR"}, "not connected to inkshaped" + (": " + session.status if session else ""))
            return {"CANCELLED"}
        return {"FINISHED"}


class INKSHAPE_OT_report_fault(bpy.types.Operator):
    """Shows a live-link fault in the report line"""

    bl_idname = "inkshape.report_fault"
    bl_label = "inkshape fault"
    bl_options = {"INTERNAL"}

    message: StringProperty()

    def execute(self, context):
        self.report({"WARNING"}, "inkshape live: " + self.message)
        return {"FINISHED"}


class InkshapeSettings(bpy.types.PropertyGroup):
    socket_path: StringProperty(name="Socket", default=link.default_socket_path(),
                                description="inkshaped's Unix socket")
    send_view: BoolProperty(name="Send view", default=False,
                            description="orbiting this view turns inkshape's (curves mode redraws from it)")


class INKSHAPE_PT_live(bpy.types.Panel):
    bl_label = "inkshape live"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "inkshape"

    def draw(self, context):
        settings = context.window_manager.inkshape
        session = live.SESSIONS.live
        col = self.layout.column()
        col.prop(settings, "socket_path")
        col.prop(settings, "send_view")
        row = col.row()
        row.operator(INKSHAPE_OT_connect.bl_idname)
        row.operator(INKSHAPE_OT_disconnect.bl_idname)
        col.label(text=session.status if session else "not connected")
        row = col.row()
        for kind in ("undo", "redo", "complete"):
            row.operator(INKSHAPE_OT_command.bl_idname, text=kind.capitalize()).kind = kind
        col.separator()
        col.label(text="Grease Pencil to 3D:")
        row = col.row()
        for mode in ("blobs", "contour", "curves"):
            row.operator(models.INKSHAPE_OT_from_grease_pencil.bl_idname, text=mode.capitalize()).mode = mode


CLASSES = (InkshapePreferences, InkshapeSettings, INKSHAPE_OT_connect, INKSHAPE_OT_disconnect,
           INKSHAPE_OT_command, INKSHAPE_OT_report_fault, INKSHAPE_PT_live) + models.CLASSES


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.WindowManager.inkshape = bpy.props.PointerProperty(type=InkshapeSettings)
    bpy.types.TOPBAR_MT_file_import.append(models.menu_import)


def unregister():
    live.SESSIONS.disconnect()
    bpy.types.TOPBAR_MT_file_import.remove(models.menu_import)
    del bpy.types.WindowManager.inkshape
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
