"""inkshape's OBJ export read back part by part (docs/formats.md, Meshes). No bpy.

The exports write one `o`/`g` group per part, `v` and `vn` lines per vertex (as many of each), and
triangles as `f a//a b//b c//c` with 1-based indices over the whole file. Blender's own importer
would do, but it splits and merges vertices on its own terms; this reader keeps every vertex, so an
imported part has exactly the vertex and triangle counts the export has.
"""

import array


class ObjError(Exception):
    """An OBJ file that is not one inkshape wrote (a line the exports never write, a bad index)."""


def read_parts(text):
    """[(name, positions, normals, indices)] with flat arrays, indices 0-based within the part."""
    parts = []
    base = 0
    current = None
    for number, line in enumerate(text.splitlines(), 1):
        if not line or line[0] == "#":
            continue
        key, _, rest = line.partition(" ")
        if key in ("o", "g"):
            if current is None or current[0] != rest:
                if current is not None:
                    base += len(current[1]) // 3
                current = (rest, array.array("f"), array.array("f"), array.array("I"))
                parts.append(current)
            continue
        if current is None:
            raise ObjError("line %d: %s before any part" % (number, key))
        try:
            if key == "v":
                current[1].extend(float(x) for x in rest.split()[:3])
            elif key == "vn":
                current[2].extend(float(x) for x in rest.split()[:3])
            elif key == "f":
                corners = [int(c.split("/")[0]) - 1 - base for c in rest.split()]
                if len(corners) != 3 or min(corners) < 0 or max(corners) >= len(current[1]) // 3:
                    raise ObjError("line %d: a face that is not a triangle of its part" % number)
                current[3].extend(corners)
            else:
                raise ObjError("line %d: unexpected \"%s\"" % (number, key))
        except ValueError:
            raise ObjError("line %d: not a number" % number) from None
    return parts
