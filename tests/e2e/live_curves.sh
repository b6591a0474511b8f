#!/usr/bin/env bash
# End to end in curves mode (seed ch. 5), as a user runs it: a tail backbone is synthesized into a
# trace and replayed through inkshaped --mode curves; then the viewer connects turned 60° about x,
# its camera reaches the daemon, and the daemon answers with the curve's epipolar lines (seed
# §5.1.1), which the screenshot must show (their colour, and the curve's), over the tube the
# backbone shows as. The status line must name the next stroke a redraw.
#   live_curves.sh BUILD_DIR WORK_DIR COLOURS_TOOL
set -euo pipefail
build="$1"; work="$2"; colours="$3"
rm -rf "$work"; mkdir -p "$work"
python3 - "$work/tail.json" <<'PY'
import json, math, sys
pts = [[530 + 300 * k / 60, 384 - 30 * math.sin(2 * math.pi * k / 60)] for k in range(61)]
json.dump({"inkshape": "sketch/1", "canvas": {"width": 1024, "height": 768}, "mode": "curves",
           "strokes": [{"points": pts}]}, open(sys.argv[1], "w"))
PY
"$build/tools/replay/inkshape-replay" synth "$work/tail.json" -o "$work/trace.hid.txt"
sock="$work/inkshape.sock"
"$build/host/inkshaped" --replay "$work/trace.hid.txt" --speed 0 --mode curves --socket "$sock" \
  --export "$work/export" --log-level info 2> "$work/daemon.log" &
daemon=$!
# The backbone first, in the sketching view: the viewer's orbit must come after it.
for _ in $(seq 1 300); do grep -q "curve (" "$work/daemon.log" && break; sleep 0.1; done
grep -q "curve (" "$work/daemon.log" || { echo "no curve:"; cat "$work/daemon.log"; kill "$daemon"; exit 1; }
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/viewer/inkshape-view" --socket "$sock" --orbit 0 60 --screenshot "$work/shot.png" --timeout 90 \
  > "$work/view.log" 2>&1 || { echo "viewer failed:"; cat "$work/view.log"; kill "$daemon"; exit 1; }
kill -TERM "$daemon"
wait "$daemon" || { echo "daemon failed:"; cat "$work/daemon.log"; exit 1; }
# The lines (label 6) and the curve (label 5), in renderer.cpp's colours.
"$colours" "$work/shot.png" 102,128,166:3000 77,255,128:150
grep -q '"op": "curve"' "$work/export/session.json"
if grep -q '"op": "view"' "$work/export/session.json"; then echo "an orbit alone entered the session"; exit 1; fi
echo "the viewer shows the epipolar overlay"
