#!/usr/bin/env python3
"""Checks that `inkshape inflate --mode contour` tilts a ring drawn as two nested ellipses into the
plane where its rims are round, and that `--flat-rings` keeps it flat (docs/contour_surfaces.md §5):
the two OBJs cover the same drawing (x and y ranges within 1 %), the tilted one is deeper by at
least half (a ring tilted by t spans about width * sin t in depth on top of its tube).
Usage: check_ring_tilt.py TILTED.obj FLAT.obj"""
import sys


def ranges(path):
    lo, hi = [1e300] * 3, [-1e300] * 3
    for line in open(path):
        if line.startswith("v "):
            p = [float(x) for x in line.split()[1:4]]
            lo = [min(a, b) for a, b in zip(lo, p)]
            hi = [max(a, b) for a, b in zip(hi, p)]
    return [h - l for l, h in zip(lo, hi)]


tilted, flat = ranges(sys.argv[1]), ranges(sys.argv[2])
problems = []
for axis in (0, 1):
    if abs(tilted[axis] - flat[axis]) > 0.01 * flat[axis]:
        problems.append(f"axis {'xy'[axis]}: {tilted[axis]:.3f} tilted, {flat[axis]:.3f} flat")
if tilted[2] < 1.5 * flat[2]:
    problems.append(f"depth {tilted[2]:.3f} tilted, {flat[2]:.3f} flat: not tilted")
if problems:
    print("; ".join(problems))
    sys.exit(1)
print(f"ok: depth {flat[2]:.3f} flat, {tilted[2]:.3f} tilted")
