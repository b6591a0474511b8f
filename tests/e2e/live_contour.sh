#!/usr/bin/env bash
# End to end in contour mode (seed ch. 3), as a user runs it: synth the bean sketch into a trace,
# replay it through inkshaped --mode contour (the input ending completes the drawing), take the
# viewer's screenshot of the final scene, stop the daemon; then the rendered surface must cover
# the drawing (IoU >= 0.9), and the exported session, replayed by `inkshape run`, must give one
# closed genus-0 part with no self-intersection.
# With HAND_TOOL and SEED the pen draws a hand-drawn variant of the sketch instead
# (tests/core/hand_drawn.h): when it comes in pieces, the daemon must say it joined them, and the
# surface must still cover the exact drawing. Another drawing than the bean sets JUNCTIONS (what the
# daemon's completion line must say, "1 tee, 1 cusp" by default) and GENUS (0 by default).
#   live_contour.sh BUILD_DIR SKETCH WORK_DIR IOU_TOOL [HAND_TOOL SEED]
set -euo pipefail
build="$1"; sketch="$2"; work="$3"; iou="$4"; hand="${5:-}"; seed="${6:-}"
rm -rf "$work"; mkdir -p "$work"
drawn="$sketch"
if [ -n "$hand" ]; then
  drawn="$work/hand.json"
  "$hand" "$sketch" "$seed" "$drawn"
fi
"$build/tools/replay/inkshape-replay" synth "$drawn" -o "$work/trace.hid.txt"
sock="$work/inkshape.sock"
source "$(dirname "$0")/replay_and_shoot.sh"
screen=1280x1024x24; viewer_args=(--socket "$sock" --no-grid)
replay_and_shoot --mode contour --socket "$sock" --export "$work/export" --log-level info
grep -q "contour_stroke.*${JUNCTIONS:-1 tee, 1 cusp}" "$work/daemon.log" || { echo "no completion on pen-up:"; cat "$work/daemon.log"; exit 1; }
if [ -n "$hand" ] && [ "$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['strokes']))" "$drawn")" -gt 1 ]; then
  grep -q "contour_stroke.*continues stroke" "$work/daemon.log" || { echo "pieces not joined:"; cat "$work/daemon.log"; exit 1; }
fi
parts=$(grep -c '^g ' "$work/export/scene.obj")
echo "exported parts: $parts"
test "$parts" -eq 1
"$iou" "$work/shot.png" "$sketch" 0.9
"$build/tools/inkshape/inkshape" run "$work/export/session.json" -o "$work/replayed.obj" --report "$work/replayed.json"
python3 - "$work/replayed.json" "${GENUS:-0}" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
parts = r["parts"]
assert len(parts) == 1, parts
p = parts[0]
assert p["origin"] == "contour" and p["closed"] and p["manifold"] and p["genus"] == int(sys.argv[2]), p
print(f"replayed: one closed genus-{p['genus']} contour surface")
PY
cmp "$work/replayed.obj" "$work/export/scene.obj" && echo "replay gives the daemon's mesh"
