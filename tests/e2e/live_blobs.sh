#!/usr/bin/env bash
# End to end, as a user runs it: synth the animal sketch into a trace, replay it through
# inkshaped, take the viewer's screenshot of the final scene (the viewer may connect before,
# during or after the replay), stop the daemon with SIGTERM; then the rendered parts must cover
# the drawing (IoU >= 0.9), the exported scene hold 7 parts and the socket be gone.
#   live_blobs.sh BUILD_DIR SKETCH WORK_DIR IOU_TOOL
set -euo pipefail
build="$1"; sketch="$2"; work="$3"; iou="$4"
rm -rf "$work"; mkdir -p "$work"
"$build/tools/replay/inkshape-replay" synth "$sketch" -o "$work/trace.hid.txt"
sock="$work/inkshape.sock"
"$build/host/inkshaped" --replay "$work/trace.hid.txt" --speed 0 --socket "$sock" \
  --export "$work/export" 2> "$work/daemon.log" &
daemon=$!
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/viewer/inkshape-view" --socket "$sock" --screenshot "$work/shot.png" --no-grid --timeout 90 \
  > "$work/view.log" 2>&1 || { echo "viewer failed:"; cat "$work/view.log"; kill "$daemon"; exit 1; }
kill -TERM "$daemon"
wait "$daemon" || { echo "daemon failed:"; cat "$work/daemon.log"; exit 1; }
test ! -e "$sock" || { echo "the daemon left its socket behind"; exit 1; }
parts=$(grep -c '^g ' "$work/export/scene.obj")
echo "exported parts: $parts"
test "$parts" -eq 7
"$iou" "$work/shot.png" "$sketch" 0.9
