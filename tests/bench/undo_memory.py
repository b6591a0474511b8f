#!/usr/bin/env python3
"""Peak resident memory and time of `inkshape` on long sessions (issue: undo with structural
sharing). Not part of ctest: it measures, it does not judge.

  tests/bench/undo_memory.py BUILD_DIR [OUT_DIR]

Makes three documents in OUT_DIR and runs each through the inkshape command:
  * animal:      tests/data/sessions/animal_session.json as it is (7 strokes, 9 operations);
  * translates:  the same plus 193 translate operations (200 operations after the strokes);
  * many_blobs:  sketch/1 drawings of the first 100, 200 and 300 of 300 small closed strokes,
                 16-80 px across.
and prints, for each, the peak resident set size (MB) and the wall time (s).
"""
import json, math, os, random, sys, time

def run(cmd, log):
    """Peak RSS (MB) and wall time (s) of one command, from wait4 on its own process."""
    t0 = time.monotonic()
    pid = os.posix_spawn(cmd[0], cmd, os.environ, file_actions=[
        (os.POSIX_SPAWN_OPEN, 1, os.devnull, os.O_WRONLY, 0),
        (os.POSIX_SPAWN_OPEN, 2, log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)])
    _, status, usage = os.wait4(pid, 0)
    dt = time.monotonic() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{open(log).read()}")
    return usage.ru_maxrss / 1024.0, dt

def circle(cx, cy, r, n=48):
    pts = [[round(cx + r * math.cos(2 * math.pi * i / n), 2), round(cy + r * math.sin(2 * math.pi * i / n), 2)]
           for i in range(n)]
    return {"points": pts + [pts[0]]}

def main():
    if len(sys.argv) < 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) >= 2 else 2
    build = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(build, "undo_memory")
    os.makedirs(out, exist_ok=True)
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    inkshape = os.path.join(build, "tools", "inkshape", "inkshape")
    animal_path = os.path.join(root, "tests", "data", "sessions", "animal_session.json")
    doc = json.load(open(animal_path))
    # No "part": each translate moves the selected part (the merged body, after the merge).
    doc["operations"] += [{"op": "translate", "dx": 1.0 if i % 2 else -1.0, "dy": 0.5} for i in range(193)]
    translates = os.path.join(out, "animal_translates.json")
    json.dump(doc, open(translates, "w"))
    rng = random.Random(300)
    strokes = []
    for i in range(300):
        gx, gy = i % 20, i // 20
        r = rng.uniform(8, 40)
        strokes.append(circle(30 + gx * 50 + rng.uniform(-5, 5), 30 + gy * 50 + rng.uniform(-5, 5), r))
    many = {}
    for n in (100, 200, 300):  # memory must grow linearly with the parts
        many[n] = os.path.join(out, f"many_blobs_{n}.json")
        json.dump({"inkshape": "sketch/1", "canvas": {"width": 1024, "height": 768}, "mode": "blobs",
                   "strokes": strokes[:n]}, open(many[n], "w"))
    rows = [("animal (7 strokes, 9 ops)", [inkshape, "run", animal_path, "-o", os.path.join(out, "a.glb")]),
            ("animal + 193 translates", [inkshape, "run", translates, "-o", os.path.join(out, "t.glb")]),
           ] + [(f"{n} small blobs", [inkshape, "inflate", many[n], "--mode", "blobs", "-o", os.path.join(out, f"m{n}.glb")])
                for n in (100, 200, 300)]
    print(f"{'document':32} {'peak RSS MB':>12} {'time s':>8}")
    for name, cmd in rows:
        mb, dt = run(cmd, os.path.join(out, "log.txt"))
        print(f"{name:32} {mb:12.0f} {dt:8.2f}", flush=True)
    return 0

if __name__ == "__main__":
    sys.exit(main())
