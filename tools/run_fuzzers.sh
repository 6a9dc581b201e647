#!/bin/sh
# Runs glim's libFuzzer targets one after the other, each for SECONDS, at the
# lowest CPU priority and on one core (the machine is shared).
#
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DGLIM_FUZZ=ON
#   cmake --build build-fuzz --target glim_fuzz_script glim_fuzz_gltf -j1
#   tools/run_fuzzers.sh build-fuzz 600 [script|gltf ...]
#
# The seed corpora are rebuilt from the repository on every run (examples/,
# tests/ and fuzz/regressions/); what the fuzzer learns stays in
# BUILD/fuzz/corpus/<target>/. A crash, leak, timeout or broken invariant
# leaves its input in BUILD/fuzz/artifacts/<target>/: minimise it
# (BUILD/fuzz/glim_fuzz_<target> -minimize_crash=1 -runs=10000 FILE), fix the
# bug and copy the input to fuzz/regressions/<target>/, which the ordinary
# test suite replays (ctest -R stress_fuzz_regressions).
set -eu

build=${1:?usage: run_fuzzers.sh BUILD_DIR SECONDS [TARGET...]}
seconds=${2:?usage: run_fuzzers.sh BUILD_DIR SECONDS [TARGET...]}
shift 2
targets=${*:-script gltf}
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)

seed() {  # seed TARGET DIR: copy the repository's inputs for TARGET into DIR
    mkdir -p "$2"
    case $1 in
    script)
        find "$src/examples" "$src/tests/scripts" "$src/tests/grammar" "$src/tests/diagnostics" \
             "$src/tests/scenes" "$src/tests/stress" "$src/tests/gltf" "$src/bench/scenes" \
             -type f \( -name '*.glim' -o -name '*.c' \) 2>/dev/null ;;
    gltf)
        find "$src/examples/gltf" "$src/tests/gltf" -type f \( -name '*.gltf' -o -name '*.glb' \) 2>/dev/null ;;
    esac | while read -r f; do
        # Names by content, so re-seeding does not duplicate inputs.
        cp "$f" "$2/seed-$(cksum < "$f" | cut -d' ' -f1)"
    done
    if [ -d "$src/fuzz/regressions/$1" ]; then
        for f in "$src/fuzz/regressions/$1"/*; do [ -f "$f" ] && cp "$f" "$2/"; done
    fi
    return 0
}

status=0
for t in $targets; do
    bin=$build/fuzz/glim_fuzz_$t
    [ -x "$bin" ] || { echo "run_fuzzers: $bin is missing (build it first)" >&2; exit 2; }
    corpus=$build/fuzz/corpus/$t
    artifacts=$build/fuzz/artifacts/$t
    seed "$t" "$corpus"
    mkdir -p "$artifacts"
    dict=
    [ -f "$src/fuzz/$t.dict" ] && dict=-dict=$src/fuzz/$t.dict
    echo "== $t: $(ls "$corpus" | wc -l) corpus inputs, $seconds s" >&2
    # -timeout: one input may take 30 s at most (the limits keep real inputs
    # below 0.2 s; at nice 19 on a loaded machine 10 s gave false timeouts);
    # -rss_limit_mb catches runaway allocation; leaks are reported.
    log=$build/fuzz/$t.log
    if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
        nice -n 19 "$bin" "$corpus" $dict -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
            -max_len=16384 -print_final_stats=1 -artifact_prefix="$artifacts/" > "$log" 2>&1; then
        echo "== $t: no findings" >&2
    else
        echo "== $t: FINDING, see $log and $artifacts/" >&2
        status=1
    fi
    grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^Done [0-9]+ runs' "$log" >&2 || true
done
exit $status
