#!/usr/bin/env bash
# Times what a fresh clone costs, stage by stage (docs/build_time.md): `cmake --preset ci`, the
# build, `ctest --preset ci`, and with --demo `scripts/demo` (its own preset and tree) after them.
# Prints one table row per stage and the build's job-seconds by kind of step from ninja's log.
#   tests/bench/build_time.sh [--demo] [--keep] [COMMIT]   (COMMIT: HEAD)
# Packages must be installed (scripts/bootstrap); nothing else should run beside it.
set -euo pipefail
src="$(cd "$(dirname "$0")/../.." && pwd)"
demo=0 keep=0 commit=HEAD
for arg in "$@"; do
  case "$arg" in
    --demo) demo=1 ;;
    --keep) keep=1 ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "build_time: unknown option $arg (try --help)" >&2; exit 2 ;;
    *) commit="$arg" ;;
  esac
done
work="$(mktemp -d "${TMPDIR:-/tmp}/inkshape-build-time.XXXXXX")"
chmod 755 "$work"  # e2e.unreadable_tablet_names_the_fix runs the daemon as nobody from the clone
[ "$keep" -eq 1 ] || trap 'rm -rf "$work"' EXIT
git clone -q "$src" "$work/clone"
git -C "$work/clone" checkout -q "$commit"
cd "$work/clone"

stage() {  # stage NAME COMMAND...: runs it, logs to $work/NAME.log, prints NAME and its seconds
  local name="$1" t0 t1
  shift
  t0=$(date +%s.%N)
  if ! "$@" >"$work/$name.log" 2>&1; then
    echo "build_time: $name failed (log: $work/$name.log)" >&2
    keep=1
    trap - EXIT
    exit 1
  fi
  t1=$(date +%s.%N)
  awk -v n="$name" -v a="$t0" -v b="$t1" 'BEGIN { printf "| %-9s | %7.1f s |\n", n, b - a }'
}

echo "fresh clone of $(git rev-parse --short HEAD) on $(nproc) cores"
echo "| stage     |    time   |"
echo "|-----------|----------:|"
stage configure cmake --preset ci
stage build cmake --build --preset ci
stage test ctest --preset ci
if [ "$demo" -eq 1 ]; then stage demo env INKSHAPE_HEADLESS=1 scripts/demo "$work/demo"; fi

python3 - "$work/clone/build-ci/.ninja_log" <<'EOF'
import collections, sys
steps = {}
for line in open(sys.argv[1]):
    if line.startswith('#'):
        continue
    start, end, _, out, _ = line.rstrip('\n').split('\t')
    steps[out] = int(end) - int(start)
kinds = collections.Counter()
for out, ms in steps.items():
    if out.endswith('.o'):
        kind = 'test files' if out.startswith('tests/') else out.split('/')[0] + ' files'
    elif 'firmware' in out:
        kind = 'firmware'
    elif out.endswith('.a'):
        kind = 'archives'
    else:
        kind = 'links and other'
    kinds[kind] += ms
print('\nbuild job-seconds by kind (ninja runs more jobs than cores):')
for kind, ms in kinds.most_common():
    print(f'  {kind:18s} {ms / 1000:7.1f}')
EOF
