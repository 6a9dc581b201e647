#!/bin/sh
# Builds glim and the whole test suite with AddressSanitizer and
# UndefinedBehaviorSanitizer (GLIM_SANITIZE=ON: -fsanitize=address,undefined
# -fno-sanitize-recover=undefined, so any UB report fails its test) and runs
# every test with ctest, printing the build and test times.
#
#   tools/run_sanitizers.sh [BUILD_DIR] [JOBS] [ctest args...]   (default build-asan, 1)
#
# The Mesa references of the conformance suite are built with the same flags;
# Mesa itself (OSMesa, libGLU) is not instrumented, and its known leaks are
# not ours, so leak detection is off (ASan still reports every invalid access
# and use after free in glim's code).
set -eu
src=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$src/build-asan}
jobs=${2:-1}
[ $# -ge 2 ] && shift 2 || shift $#

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

t0=$(date +%s)
cmake -S "$src" -B "$build" -G Ninja -DGLIM_SANITIZE=ON -DBUILD_TESTING=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
nice -n 19 cmake --build "$build" -j"$jobs"
t1=$(date +%s)
status=0
ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@" || status=$?
t2=$(date +%s)
echo "sanitizers: build $((t1 - t0)) s, tests $((t2 - t1)) s, ctest status $status" >&2
exit $status
