#!/usr/bin/env python3
"""Checks an `inkshape inflate --mode contour --report` file: a closed oriented manifold of the
expected genus with no self-intersection, every stage timed, the completion summarized.
Usage: check_contour_report.py REPORT.json GENUS"""
import json
import sys

report = json.load(open(sys.argv[1]))
genus = int(sys.argv[2])
s = report["surface"]
problems = []
for key in ("closed", "manifold", "oriented"):
    if not s[key]:
        problems.append(f"not {key}")
if s["genus"] != genus:
    problems.append(f"genus {s['genus']}, expected {genus}")
if s["self_intersections"] != 0 or s["stack_order_violations"] != 0:
    problems.append(f"{s['self_intersections']} self-intersections, {s['stack_order_violations']} order violations")
if s["faces"] != report["parts"][0]["faces"]:
    problems.append("the part and the surface disagree on the face count")
for stage in ("completion", "triangulation", "panels", "paneling", "embedding", "inflation", "mesh"):
    if report["contour_stages"].get(stage + "_ms", -1) < 0:
        problems.append(f"no time for {stage}")
if not report["completion"]["configurations"]:
    problems.append("no completion configuration")
if problems:
    print("; ".join(problems))
    sys.exit(1)
print("ok")
