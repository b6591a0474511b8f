#!/usr/bin/env bash
# Installs the core (cmake --install), builds examples/embed_session against the installed
# package as a separate project, and runs it; then checks the pkg-config file resolves.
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
