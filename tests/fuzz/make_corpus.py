#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (docs/fuzzing.md) from the real data of the repository:
tests/data (descriptors, traces, recordings, sketches, sessions), data/ (quirks, the kiosk
config) and the hand-written sessions of tests/fuzz/seeds; the protocol and serial seeds come from
the encoders (inkshape_fuzz_seeds). Strokes are thinned so that a run does real work quickly:
contour drawings to at most 4 strokes and 200 points, sessions to 40 points a stroke.

    make_corpus.py --root REPO --seeds PATH/inkshape_fuzz_seeds --out DIR
"""
import argparse
import json
import pathlib
import re
import shutil
import struct
import subprocess


def hexbytes(text):
    return bytes(int(t, 16) for t in re.findall(r"\b[0-9a-fA-F]{2}\b", text))


def descriptor_seeds(data, out):
    """A 2-byte length, the descriptor, then up to 200 length-prefixed reports."""
    for f in sorted((data / "rdesc").glob("*.hex")):
        body = "\n".join(line for line in f.read_text().splitlines() if not line.startswith("#"))
        d = hexbytes(body)
        (out / (f.stem + ".bin")).write_bytes(struct.pack("<H", len(d)) + d)
    for f in sorted((data / "recordings").glob("*.hid.txt")):
        lines = f.read_text(errors="replace").splitlines()
        r = next((line for line in lines if line.startswith("R:")), None)
        if r is None:
            continue
        d = hexbytes(" ".join(r.split()[2:]))
        seed = bytearray(struct.pack("<H", len(d)) + d)
        for line in [line for line in lines if line.startswith("E:")][:200]:
            rep = hexbytes(" ".join(line.split()[3:]))[:255]
            seed += bytes([len(rep)]) + rep
        (out / (f.name + ".bin")).write_bytes(bytes(seed))


def trace_seeds(data, out):
    """Every recording of every format, cut to 64 KiB."""
    for folder in ("recordings", "evdev"):
        for f in sorted((data / folder).iterdir()):
            if f.suffix != ".py":
                (out / f.name).write_bytes(f.read_bytes()[:65536])


def thinned(doc, per_stroke):
    """The document with each stroke's points thinned to at most `per_stroke`, ends kept."""
    def thin(points):
        if len(points) <= per_stroke:
            return points
        step = (len(points) - 1) / (per_stroke - 1)
        return [points[round(i * step)] for i in range(per_stroke)]
    for s in doc.get("strokes", []):
        s["points"] = thin(s["points"])
    for op in doc.get("operations", []):
        if "points" in op:
            op["points"] = thin(op["points"])
    doc.pop("expect", None)
    return doc


def contour_seeds(root, out):
    sketches = sorted((root / "tests/data/sketches").glob("*.json")) + sorted((root / "data/traces").glob("*.sketch.json"))
    for f in sketches:
        doc = json.loads(f.read_text())
        if doc.get("mode") != "contour":
            continue
        doc["strokes"] = doc["strokes"][:4]
        doc = thinned(doc, max(8, 200 // max(1, len(doc["strokes"]))))
        (out / f.name).write_text(json.dumps(doc))


def session_seeds(root, out):
    for f in sorted((root / "tests/data/sessions").glob("*.json")) + sorted((root / "tests/fuzz/seeds/session").glob("*.json")):
        (out / f.name).write_text(json.dumps(thinned(json.loads(f.read_text()), 40)))


def config_seeds(root, quirks, kiosk):
    for f in sorted((root / "data/quirks").glob("*.quirks")):
        shutil.copy(f, quirks / f.name)
    shutil.copy(root / "data/kiosk.conf", kiosk / "kiosk.conf")
    (kiosk / "every_key.conf").write_text(
        "canvas = 1920x1080\nactive-area = 0.1, 0.1, 0.9, 0.9\npressure-curve = 0.2, 0.1, 0.8, 0.9\n"
        "export = /tmp/kiosk\nsocket = /tmp/k.sock\nlog-level = debug\nquirks = /tmp/q\ndevice = /dev/hidraw3\n"
        "barrel = complete\nsecondary-barrel = undo\nmode = contour\npressure-depth = on\ngrab = off\n"
        "fullscreen = true\nidle-reset = 90\narchive-keep = 20\ncomplete-after = 1.5  # seconds\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", required=True, type=pathlib.Path)
    ap.add_argument("--seeds", required=True, help="the inkshape_fuzz_seeds program")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    shutil.rmtree(a.out, ignore_errors=True)
    dirs = {name: a.out / name for name in
            ("descriptor", "trace", "sketch", "contour", "session", "quirks", "kiosk")}
    for d in dirs.values():
        d.mkdir(parents=True)
    data = a.root / "tests/data/hid"
    descriptor_seeds(data, dirs["descriptor"])
    trace_seeds(data, dirs["trace"])
    for f in sorted((a.root / "tests/data/sketches").glob("*.json")):
        shutil.copy(f, dirs["sketch"] / f.name)
    contour_seeds(a.root, dirs["contour"])
    session_seeds(a.root, dirs["session"])
    config_seeds(a.root, dirs["quirks"], dirs["kiosk"])
    subprocess.run([a.seeds, str(a.out)], check=True)
    for d in sorted(a.out.iterdir()):
        print("%-10s %3d seeds" % (d.name, len(list(d.iterdir()))))


if __name__ == "__main__":
    main()
