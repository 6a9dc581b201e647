#!/bin/sh
# Compiles every tests/scripts/**/*.glim whose first line is "// gcc-reference" as
# a C99 program with gcc (GL, GLU and math headers included, as the language
# promises) and checks that its output equals the script's "// expect:" lines:
# the expected values of glim's C-semantics tests come from C itself.
# Usage: gcc_reference.sh SCRIPTS_DIR WORK_DIR
set -eu
scripts=$1
work=$2
mkdir -p "$work"
cc=${CC:-gcc}
status=0
count=0
for f in $(find "$scripts" -name '*.glim' | sort); do
    head -n 1 "$f" | grep -q '^// gcc-reference' || continue
    count=$((count + 1))
    name=$(echo "$f" | sed "s|$scripts/||; s|/|_|g; s|\.glim$||")
    exe="$work/$name"
    if ! $cc -std=c99 -D_DEFAULT_SOURCE -w -x c -include stdio.h -include stdlib.h -include math.h \
        -include GL/gl.h -include GL/glu.h "$f" -o "$exe" -lm; then
        echo "FAIL (does not compile as C): $f"
        status=1
        continue
    fi
    sed -n 's|.*// expect: ||p' "$f" > "$exe.expected"
    "$exe" > "$exe.out" || true
    if ! diff -u "$exe.expected" "$exe.out" > "$exe.diff"; then
        echo "FAIL (C output differs from the expectations): $f"
        cat "$exe.diff"
        status=1
    fi
done
echo "$count scripts checked against gcc"
[ "$count" -gt 0 ] || status=1
exit $status
