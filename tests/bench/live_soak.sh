#!/usr/bin/env bash
# Live-path figures that need whole processes (not part of ctest):
#  1. idle CPU: inkshaped after its input ended, and inkshape-view (under Xvfb) showing a scene,
#     each sampled over 5 s from /proc/PID/stat;
#  2. one hour of 200 Hz pen input (open scribbles, refused by inflation, so the scene stays
#     empty and every report, ink frame and refused stroke goes through) replayed as fast as
#     possible, the daemon's resident memory sampled as it goes.
#   tests/bench/live_soak.sh [BUILD_DIR]
set -euo pipefail
build="${1:-build}"
work="$(mktemp -d)"
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
tick=$(getconf CLK_TCK)
cpu_ms() { awk -v t="$tick" '{ print ($14 + $15) * 1000 / t }' "/proc/$1/stat"; }

# 1. idle
"$build/host/inkshaped" --replay data/traces/animal_blobs.hid.txt --speed 0 --socket "$work/s.sock" --log-level error &
daemon=$!
sleep 3
xvfb-run -a -s "-screen 0 1280x1024x24" "$build/viewer/inkshape-view" --socket "$work/s.sock" &
sleep 4
viewer=$(pgrep -n -f "inkshape-view --socket $work/s.sock")
d0=$(cpu_ms $daemon); v0=$(cpu_ms $viewer)
sleep 5
d1=$(cpu_ms $daemon); v1=$(cpu_ms $viewer)
echo "idle over 5 s: inkshaped $(awk "BEGIN{print $d1 - $d0}") ms CPU, inkshape-view $(awk "BEGIN{print $v1 - $v0}") ms CPU"
kill -INT $daemon; wait $daemon || true
kill $viewer 2>/dev/null || true

# 2. one hour of input
python3 - "$work/hour.json" <<'PY'
import json, math, random, sys
random.seed(1)
strokes = []
t = 0.0
while t < 3600:
    x0, y0 = random.uniform(100, 700), random.uniform(100, 600)
    pts = [[x0 + 300 * i / 60, y0 + 20 * math.sin(i / 3)] for i in range(61)]  # an open zig-zag
    strokes.append({"points": pts})
    t += 300 / 600 + 0.41  # drawing at 600 px/s, plus approach, lift and away
json.dump({"inkshape": "sketch/1", "canvas": {"width": 1024, "height": 768}, "mode": "blobs", "strokes": strokes}, open(sys.argv[1], "w"))
PY
"$build/tools/replay/inkshape-replay" synth "$work/hour.json" -o "$work/hour.hid.txt" --rate 200
echo "trace: $(grep -c '^E:' "$work/hour.hid.txt") reports, $(du -h "$work/hour.hid.txt" | cut -f1)"
start=$(date +%s.%N)
"$build/host/inkshaped" --replay "$work/hour.hid.txt" --speed 0 --once --socket "$work/s2.sock" --log-level error &
daemon=$!
samples=()
while kill -0 $daemon 2>/dev/null; do
  rss=$(awk '/VmRSS/ { print $2 }' /proc/$daemon/status 2>/dev/null || true)
  [ -n "$rss" ] && samples+=("$rss")
  sleep 0.5
done
wait $daemon || true
end=$(date +%s.%N)
echo "replayed in $(awk "BEGIN{print $end - $start}") s; VmRSS samples (KiB): ${samples[*]}"
