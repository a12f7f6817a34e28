#!/usr/bin/env bash
# Builds the server and its tests under sanitizers and runs their ctest (docs/hardening.md,
# "Sanitizers"): ASan+UBSan in build/asan, TSan in build/tsan, both with g++ at -O1 -g1 and
# without the bridge client. ASan+UBSan runs every test folder of the server, the HLA adapter's
# core, the fuzz replays and the security and fault tests (ASAN_FOLDERS); TSan the folders
# whose code runs threads: store, net, session and app (TSAN_FOLDERS).
# SANITIZERS picks the builds (default "asan tsan"); JOBS the parallel jobs (default 2);
# CTEST_ARGS is passed to ctest (e.g. "-R store"). Prints each build's and folder's wall time.
# Warnings are not errors here: the release build holds -Werror, and GCC 12 reports false
# positives under instrumentation (-Wmaybe-uninitialized in <regex>, -Wmismatched-new-delete
# in the tests that count operator new).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=${JOBS:-2}
builds=${SANITIZERS:-"asan tsan"}
server_folders=$(cd "$here" && for f in tests/server/*/CMakeLists.txt; do printf '%s ' "$(dirname "$f")"; done)
asan_folders=${ASAN_FOLDERS:-"$server_folders tests/hla-adapter tests/fuzz tests/security tests/fault"}
tsan_folders=${TSAN_FOLDERS:-"tests/server/store tests/server/net tests/server/session tests/server/app"}
# tests that count radar frames in a fixed wall-clock window, which the sanitizers' slow-down
# (2-3x ASan, 5-15x TSan) makes a test of the machine's speed: they run in make test
asan_skip=${ASAN_SKIP:-"^at 8x and 10x time scale every revolution the shore radar"}
tsan_skip=${TSAN_SKIP:-"$asan_skip|^a shore radar subscriber gets binary spoke frames|^exclusion areas over the wire stop automatic acquisition"}
# UBSan reports abort the test; leak checks stay on; TSan fails the test on the first race
# (tests/sanitizers/tsan.supp: the few reports that come from inside uninstrumented libstdc++)
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$here/tests/sanitizers/tsan.supp}
status=0
for b in $builds; do
  case $b in
    asan) sanitize="address;undefined"; folders=$asan_folders; skip=$asan_skip ;;
    tsan) sanitize="thread"; folders=$tsan_folders; skip=$tsan_skip ;;
    *) echo "sanitize.sh: unknown build '$b' (expected asan or tsan)" >&2; exit 2 ;;
  esac
  dir="$here/build/$b"
  mkdir -p "$dir"
  start=$(date +%s)
  cmake -S "$here" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DLASTMILE_SANITIZE=$sanitize" \
    -DLASTMILE_BUILD_BRIDGE=OFF -DLASTMILE_WERROR=OFF \
    "-DCMAKE_CXX_FLAGS=-Wno-mismatched-new-delete -Wno-maybe-uninitialized" \
    > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
  # the binaries that tests start: the server (app, security and fault tests), the headless
  # scenario runner (session tests)
  cmake --build "$dir" -j "$jobs" --target lastmile-server lastmile-run-scenario $(for f in $folders; do printf '%s/all ' "$f"; done)
  built=$(date +%s)
  echo "sanitize: $b built in $((built - start)) s"
  for f in $folders; do
    folder_start=$(date +%s)
    (cd "$dir/$f" && ctest --output-on-failure -j "$jobs" --timeout 900 -E "$skip" ${CTEST_ARGS:-}) || status=1
    echo "sanitize: $b $f: $(( $(date +%s) - folder_start )) s"
  done
  echo "sanitize: $b tests ran in $(( $(date +%s) - built )) s"
done
exit $status
