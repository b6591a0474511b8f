#!/usr/bin/env bash
# A tablet node the user cannot open: inkshaped, run as an unprivileged user, must name the node,
# the missing permission and the fix (the udev rule). Needs root (to make the node and switch user).
#   unreadable_tablet.sh INKSHAPED WORK_DIR
set -euo pipefail
daemon="$1"; work="$2"
if [ "$(id -u)" -ne 0 ] || ! command -v runuser >/dev/null; then echo "skipped: needs root and runuser"; exit 0; fi
rm -rf "$work"; mkdir -p "$work"; chmod 755 "$work"
node="$work/hidraw9"
echo x > "$node"; chmod 600 "$node"
set +e
out="$(runuser -u nobody -- "$daemon" --device "$node" --socket "$work/s.sock" 2>&1)"
rc=$?
set -e
echo "$out"
[ "$rc" -ne 0 ] || { echo "inkshaped started on a node it cannot open"; exit 1; }
grep -q "cannot open $node: user nobody lacks read and write permission (owner root, group root, mode 0600)" <<<"$out"
grep -q "fix: install inkshape's udev rule" <<<"$out"
grep -q "70-inkshape-tablets.rules /etc/udev/rules.d/" <<<"$out"
