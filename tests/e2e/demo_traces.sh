#!/usr/bin/env bash
# The demo's bundled traces still make what scripts/demo shows (data/traces/README.md):
# the hand-drawn torus completes into one surface within MAX_MEAN of the true torus tilted 66
# degrees; the curves trace, with the director turning the view and pressing the buttons, gives a
# session with a curve, its redraw, a section, a cylinder and its merge: one part in the end.
#   demo_traces.sh SOURCE_DIR BUILD_DIR WORK_DIR ORACLE_TOOL MAX_MEAN MAX_BEND
set -euo pipefail
src="$1"; build="$2"; work="$3"; oracle="$4"; max_mean="$5"; max_bend="$6"
rm -rf "$work"; mkdir -p "$work"
"$build/host/inkshaped" --replay "$src/data/traces/torus_contour.hid.txt" --speed 0 --once --mode contour \
  --socket "$work/contour.sock" --export "$work/contour" --log-level warning
test "$(grep -c '^g ' "$work/contour/scene.obj")" -eq 1
"$oracle" check "torus tilted 66" "$work/contour/scene.obj" "$max_mean" "$max_bend"

sock="$work/curves.sock"
"$build/host/inkshaped" --replay "$src/data/traces/curves_lizard.hid.txt" --speed 1 --socket "$sock" \
  --export "$work/curves" --log-level info 2> "$work/curves.log" &
daemon=$!
python3 "$src/scripts/lib/demo_director.py" "$sock" "$src/data/traces/curves_lizard.director.json" > "$work/director.log" \
  || { cat "$work/director.log" "$work/curves.log"; kill "$daemon"; exit 1; }
for _ in $(seq 1 100); do grep -q "merge (" "$work/curves.log" && break; sleep 0.1; done
kill -TERM "$daemon"
wait "$daemon"
for op in mode curve view redraw cross_section cylinder merge; do
  grep -q "\"op\": \"$op\"" "$work/curves/session.json" || { echo "no $op in the session"; cat "$work/director.log"; exit 1; }
done
test "$(grep -c '^g ' "$work/curves/scene.obj")" -eq 1
echo "the demo's traces make the torus and the lizard"
