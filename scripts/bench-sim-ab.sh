#!/usr/bin/env bash
# bench-sim-ab.sh [BASE_REV] [RUNS]: times the ship model of the working tree against that of
# BASE_REV (default HEAD) in one process, run by run in turn (server/tools/bench_ab). Each build
# is compiled as the release build compiles the model (-O2, -fno-math-errno, -ffp-contract=off)
# into its own shared object; NEW_FLAGS adds compiler flags to the working tree's
# (NEW_FLAGS=-march=x86-64-v3 with BASE_REV HEAD times a flag alone; add -ffp-contract=fast to
# let it fuse multiply-adds). Prints, per case, the best and median times and the median
# ratio new / base.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
base_rev=${1:-HEAD}
runs=${2:-60}
if ! git -C "$here" rev-parse --verify --quiet "$base_rev^{commit}" > /dev/null; then
  echo "bench-sim-ab: '$base_rev' is not a revision of this repository" >&2
  exit 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/base"
git -C "$here" archive "$base_rev" server/core server/sim server/shipfile server/tools/src \
  server/tools/include | tar -x -C "$work/base"
flags=(-O2 -g -DNDEBUG -std=c++20 -fno-math-errno -ffp-contract=off -fPIC -shared -Wl,-Bsymbolic -w)
build_object() {  # build_object TREE OUT [FLAGS...]: the kernel with TREE's model
  local tree=$1 out=$2
  shift 2
  c++ "${flags[@]}" "$@" -isystem /usr/include/eigen3 \
    -I"$tree/server/core/include" -I"$tree/server/sim/include" \
    -I"$tree/server/shipfile/include" -I"$tree/server/tools/include" \
    -o "$out" "$here/server/tools/bench_ab/ab_kernel.cpp" "$tree"/server/sim/src/*.cpp \
    "$tree"/server/core/src/*.cpp "$tree"/server/shipfile/src/*.cpp \
    "$tree/server/tools/src/wave_forcing.cpp"
}
echo "building $base_rev and the working tree ..."
build_object "$work/base" "$work/base.so" &
read -r -a new_flags <<< "${NEW_FLAGS:-}"
build_object "$here" "$work/new.so" "${new_flags[@]}" &
c++ -O2 -std=c++20 -o "$work/driver" "$here/server/tools/bench_ab/ab_driver.cpp" -ldl &
wait %1 && wait %2 && wait %3
"$work/driver" "$work/base.so" "$work/new.so" "$here/scenarios/ships" "$runs"
