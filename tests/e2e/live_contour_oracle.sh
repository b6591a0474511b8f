#!/usr/bin/env bash
# Contour mode end to end on a drawing whose true surface is known (docs/contour_surfaces.md §5):
# the true visible contour of a sweep drawing is synthesized into a trace and replayed through
# inkshaped as live_contour.sh does; then the daemon's exported surface must come within MAX_MEAN
# of the true surface (mean distance over the width, after the best depth shift) and bend no edge
# more than MAX_BEND degrees, nor more than MAX_SHARE of its edges over 20 degrees: the figures the
# fidelity bench reports.
#   live_contour_oracle.sh BUILD_DIR WORK_DIR IOU_TOOL ORACLE_TOOL NAME MAX_MEAN MAX_BEND MAX_SHARE [JUNCTIONS GENUS]
set -euo pipefail
build="$1"; work="$2"; iou="$3"; oracle="$4"; name="$5"; max_mean="$6"; max_bend="$7"; max_share="$8"
if [ $# -ge 10 ]; then export JUNCTIONS="$9" GENUS="${10}"; fi
mkdir -p "$work"
"$oracle" sketch "$name" "$work.sketch.json"
"$(dirname "$0")/live_contour.sh" "$build" "$work.sketch.json" "$work" "$iou"
"$oracle" check "$name" "$work/export/scene.obj" "$max_mean" "$max_bend" "$max_share"
