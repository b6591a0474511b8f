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
"$build/host/inkshaped" --config "$work/kiosk.conf" --replay "$work/trace.hid.txt" --speed 0 2> "$work/daemon.log" &
daemon=$!
xvfb-run -a -s "-screen 0 800x600x24" \
  "$build/viewer/inkshape-view" --config "$work/kiosk.conf" --screenshot "$work/shot.png" --timeout 90 \
  > "$work/view.log" 2>&1 || { echo "viewer failed:"; cat "$work/view.log"; kill "$daemon"; exit 1; }
kill -TERM "$daemon"
wait "$daemon" || { echo "daemon failed:"; cat "$work/daemon.log"; exit 1; }
size=$(python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$work/shot.png")
echo "screenshot: $size"
test "$size" = "800x600"
