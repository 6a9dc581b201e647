#!/bin/sh
# Compares whole GL programs as glim renders them with the real programs on
# Mesa: each program is compiled as C against OSMesa (llvmpipe), libGLU and
# freeglut through the conformance harness's GLUT shim
# (tests/conformance/reference), its first frame rendered by both, and the
# images compared with the conformance metrics and limits
# (tests/scenes/README.md). Prints one line per program and a count.
#   tools/program_conformance.sh BUILD_DIR PROGRAM.c...    (BUILD_DIR: configured with -DBUILD_TESTING=ON and built)
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:?usage: program_conformance.sh BUILD_DIR PROGRAM.c...}
shift
harness="$build/tests/conformance/CMakeFiles/glim_ref_harness.dir/reference"
compare="$build/tests/conformance/glim_conformance_compare"
glim="$build/glim"
for tool in "$compare" "$glim"; do
    [ -x "$tool" ] || { echo "program_conformance.sh: no $tool (build with -DBUILD_TESTING=ON first)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
matched=0 total=0
for program in "$@"; do
    total=$((total + 1))
    name=$(basename "$program" .c)
    program=$(cd "$(dirname "$program")" && pwd)/$(basename "$program")
    printf '#include "ref_prelude.h"\n#line 1 "%s"\n#include "%s"\n' "$program" "$program" > "$work/$name.unit.c"
    if ! cc -std=c99 -w -I"$here/tests/conformance/reference" -I"$here" "$work/$name.unit.c" "$harness"/*.o \
            -o "$work/ref_$name" -lOSMesa -lGLU -lglut -lm -ldl 2> "$work/$name.cc.log"; then
        echo "$name: not compiled as C against Mesa: $(head -1 "$work/$name.cc.log")"
        continue
    fi
    if ! "$work/ref_$name" -o "$work/$name.probe.png" > "$work/$name.ref.log" 2>&1; then
        echo "$name: the Mesa reference failed: $(head -1 "$work/$name.ref.log")"
        continue
    fi
    size=$(grep -o 'size=[0-9]*x[0-9]*' "$work/$name.ref.log" | cut -d= -f2)
    if "$compare" --name "$name" --scene "$program" --size "$size" --reference "$work/ref_$name" \
            --out "$work" --glim "$glim" > "$work/$name.cmp.log" 2>&1; then
        matched=$((matched + 1))
    fi
    tail -1 "$work/$name.cmp.log"
done
echo "$matched of $total programs match Mesa"
