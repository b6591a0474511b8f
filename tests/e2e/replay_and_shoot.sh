# Sourced by the e2e scripts (needs $build and $work): replays $work/trace.hid.txt through
# inkshaped (extra daemon options as arguments), takes the viewer's screenshot of the final scene
# into $work/shot.png under Xvfb (screen $screen, viewer options in the array viewer_args), then
# stops the daemon with SIGTERM. The daemon's and viewer's logs go to $work.
replay_and_shoot() {
  "$build/host/inkshaped" --replay "$work/trace.hid.txt" --speed 0 "$@" 2> "$work/daemon.log" &
  local daemon=$!
  xvfb-run -a -s "-screen 0 $screen" \
    "$build/viewer/inkshape-view" "${viewer_args[@]}" --screenshot "$work/shot.png" --timeout 90 \
    > "$work/view.log" 2>&1 || { echo "viewer failed:"; cat "$work/view.log"; kill "$daemon"; exit 1; }
  kill -TERM "$daemon"
  wait "$daemon" || { echo "daemon failed:"; cat "$work/daemon.log"; exit 1; }
}
