#!/usr/bin/env bash
# Kiosk viewer: `inkshape-view --config kiosk.conf` with `fullscreen = true` fills the (Xvfb)
# screen, and its screenshot of a replayed scene has the screen's size.
#   fullscreen.sh BUILD_DIR SKETCH WORK_DIR
set -euo pipefail
build="$1"; sketch="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$build/tools/replay/inkshape-replay" synth "$sketch" -o "$work/trace.hid.txt"
sock="$work/inkshape.sock"
printf 'socket = %s\nfullscreen = true\nidle-reset = 600\n' "$sock" > "$work/kiosk.conf"
source "$(dirname "$0")/replay_and_shoot.sh"
screen=800x600x24; viewer_args=(--config "$work/kiosk.conf")
replay_and_shoot --config "$work/kiosk.conf"
size=$(python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$work/shot.png")
echo "screenshot: $size"
test "$size" = "800x600"
