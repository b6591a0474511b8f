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
source "$(dirname "$0")/replay_and_shoot.sh"
screen=1280x1024x24; viewer_args=(--socket "$sock" --no-grid)
replay_and_shoot --socket "$sock" --export "$work/export"
test ! -e "$sock" || { echo "the daemon left its socket behind"; exit 1; }
parts=$(grep -c '^g ' "$work/export/scene.obj")
echo "exported parts: $parts"
test "$parts" -eq 7
"$iou" "$work/shot.png" "$sketch" 0.9
