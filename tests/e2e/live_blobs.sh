#!/usr/bin/env bash
# End to end, as a user runs it: synth the animal sketch into a trace, start the viewer (it waits
# for the daemon), replay the trace through inkshaped --once, take the viewer's screenshot; then
# the rendered parts must cover the drawing (IoU >= 0.9) and the exported scene hold 7 parts.
#   live_blobs.sh BUILD_DIR SKETCH WORK_DIR IOU_TOOL
set -euo pipefail
build="$1"; sketch="$2"; work="$3"; iou="$4"
rm -rf "$work"; mkdir -p "$work"
"$build/tools/replay/inkshape-replay" synth "$sketch" -o "$work/trace.hid.txt"
sock="$work/inkshape.sock"
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/viewer/inkshape-view" --socket "$sock" --screenshot "$work/shot.png" --no-grid --timeout 60 \
  > "$work/view.log" 2>&1 &
viewer=$!
"$build/host/inkshaped" --replay "$work/trace.hid.txt" --speed 0 --once --socket "$sock" \
  --export "$work/export" 2> "$work/daemon.log"
wait "$viewer" || { echo "viewer failed:"; cat "$work/view.log"; exit 1; }
test ! -e "$sock" || { echo "the daemon left its socket behind"; exit 1; }
parts=$(grep -c '^g ' "$work/export/scene.obj")
echo "exported parts: $parts"
test "$parts" -eq 7
"$iou" "$work/shot.png" "$sketch" 0.9
