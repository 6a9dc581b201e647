#!/bin/sh
# Checks a GL script's "// expect:" lines against Mesa: REFERENCE is the script compiled as
# C against OSMesa by the conformance harness (glim_mesa_reference), which runs its
# display() and prints what the script prints, then one line of its own facts.
# Usage: mesa_reference.sh REFERENCE SCRIPT WORK_DIR
set -eu
ref=$1
script=$2
work=$3
mkdir -p "$work"
name=$(basename "$script" .glim)
sed -n 's|.*// expect: ||p' "$script" > "$work/$name.expected"
[ -s "$work/$name.expected" ] || { echo "FAIL: $script has no expectations"; exit 1; }
"$ref" -o "$work/$name.png" --size 16x16 > "$work/$name.raw"
grep -v '^renderer=' "$work/$name.raw" > "$work/$name.out" || true
if ! diff -u "$work/$name.expected" "$work/$name.out"; then
    echo "FAIL: Mesa's output differs from the expectations of $script"
    exit 1
fi
echo "$script: $(wc -l < "$work/$name.expected") expectations agree with Mesa"
