#!/usr/bin/env bash
# Installs the core (cmake --install), builds examples/embed_session against the installed
# package as a separate project, and runs it; then checks the pkg-config file resolves and the
# udev rule and systemd user unit are installed.
#   embedding.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src="$1"; build="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" --component Unspecified > "$work/install.log"
cmake -S "$src/examples/embed_session" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/build" > "$work/build.log"
"$work/build/embed_session" "$work/model.glb"
test -s "$work/model.glb"
PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig" pkg-config --cflags --libs inkshape-core
# Running without root: the udev rule and the systemd user unit, which names the installed daemon.
test -s "$work/prefix/lib/udev/rules.d/70-inkshape-tablets.rules"
grep -q 'TAG+="uaccess"' "$work/prefix/lib/udev/rules.d/70-inkshape-tablets.rules"
grep -q "ExecStart=.*$work/prefix/bin/inkshaped" "$work/prefix/lib/systemd/user/inkshaped.service"
grep -q '^Restart=on-failure' "$work/prefix/lib/systemd/user/inkshaped.service"
