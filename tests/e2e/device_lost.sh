#!/usr/bin/env bash
# A trace that ends mid-stroke (the tablet unplugged while drawing) and carries malformed
# reports: the daemon cancels that stroke, ignores the bad reports, keeps the scene it had, and
# exits cleanly with --once.
#   device_lost.sh BUILD_DIR SKETCH WORK_DIR
set -euo pipefail
build="$1"; sketch="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$build/tools/replay/inkshape-replay" synth "$sketch" -o "$work/full.hid.txt"
# Keep the header and the events up to the middle of the second stroke: find the E: lines with
# the tip down (byte 1 has bit 0 set) and cut in the second run of them.
python3 - "$work/full.hid.txt" "$work/cut.hid.txt" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
out, runs, down_before = [], 0, False
for l in lines:
    if l.startswith("E:"):
        b = l.split()
        tip = int(b[4], 16) & 1
        if tip and not down_before:
            runs += 1
        down_before = bool(tip)
        if runs == 2 and tip:
            count = sum(1 for x in out if x.startswith("E:") and int(x.split()[4], 16) & 1)
            if count % 40 == 39:  # somewhere inside the stroke
                out.append("E: 000000.000000 3 01 ff ff")  # a report shorter than declared
                break
    out.append(l)
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
"$build/host/inkshaped" --replay "$work/cut.hid.txt" --speed 0 --once --socket "$work/s.sock" \
  --export "$work/export" --log-level debug 2> "$work/daemon.log"
grep -q "stroke cancelled" "$work/daemon.log" || { echo "no cancelled stroke:"; cat "$work/daemon.log"; exit 1; }
parts=$(grep -c '^g ' "$work/export/scene.obj")
echo "parts after the lost stroke: $parts"
test "$parts" -eq 1
test ! -e "$work/s.sock"
