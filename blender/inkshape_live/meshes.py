"""Blender meshes, objects and materials from inkshape's triangle meshes (bpy).

inkshape's world is y up with the eye on +z (docs/coordinates.md); Blender's is z up. Objects get
the conversion (x, y, z) -> (x, -z, y) in their world matrix, as Blender's own OBJ importer does,
so a model stands upright; the mesh data stays in the part's own frame.
"""

import bpy
from mathutils import Matrix

Y_UP_TO_Z_UP = Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))


def matrix_from_column_major(t):
    """A 4x4 transform sent column-major (the mesh frame's) as a Blender Matrix."""
    return Matrix([[t[c * 4 + r] for c in range(4)] for r in range(4)])


def fill_mesh(mesh, positions, normals, indices):
    """Sets `mesh` to the triangles: flat xyz positions and normals per vertex, three indices each.

    foreach_set writes Blender's arrays in one call each; the normals become custom split normals
    (per vertex), so the shading is the surface's, not the facets'.
    """
    mesh.clear_geometry()
    nv, nt = len(positions) // 3, len(indices) // 3
    mesh.vertices.add(nv)
    mesh.vertices.foreach_set("co", positions)
    mesh.loops.add(3 * nt)
    mesh.loops.foreach_set("vertex_index", indices)
    mesh.polygons.add(nt)
    mesh.polygons.foreach_set("loop_start", range(0, 3 * nt, 3))
    mesh.polygons.foreach_set("loop_total", [3] * nt)
    mesh.polygons.foreach_set("use_smooth", [True] * nt)
    mesh.update(calc_edges=True)
    if normals and len(normals) == len(positions):
        mesh.use_auto_smooth = True
        it = iter(normals)
        mesh.normals_split_custom_set_from_vertices(list(zip(it, it, it)))


def part_material(name, colour):
    """The part's material: its colour in the viewport and as the Principled BSDF's base colour."""
    mat = bpy.data.materials.get(name) or bpy.data.materials.new(name)
    rgba = (colour[0], colour[1], colour[2], 1.0)
    mat.diffuse_color = rgba
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = rgba
        bsdf.inputs["Roughness"].default_value = 0.8
    return mat


def set_material(obj, mat):
    if obj.data.materials:
        obj.data.materials[0] = mat
    else:
        obj.data.materials.append(mat)


def new_object(name, collection):
    """An empty mesh object called `name`, linked into `collection`."""
    obj = bpy.data.objects.new(name, bpy.data.meshes.new(name))
    collection.objects.link(obj)
    return obj


def remove_object(obj):
    """Deletes the object with its mesh; its material goes once nothing uses it."""
    mesh = obj.data
    mats = list(mesh.materials) if mesh else []
    bpy.data.objects.remove(obj, do_unlink=True)
    if mesh is not None and mesh.users == 0:
        bpy.data.meshes.remove(mesh)
    for m in mats:
        if m is not None and m.users == 0:
            bpy.data.materials.remove(m)


def collection(name):
    """The scene's collection `name`, made and linked under the scene's root when missing."""
    coll = bpy.data.collections.get(name)
    if coll is None:
        coll = bpy.data.collections.new(name)
    if coll.name not in bpy.context.scene.collection.children:
        bpy.context.scene.collection.children.link(coll)
    return coll
