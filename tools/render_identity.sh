#!/bin/sh
# Renders every scene of the tree (examples/, tests/scenes/, tests/stress/,
# bench/scenes/) as written and under Phong, at 1, 2 and 3 threads, and prints
# one "md5  name" line per image. Two runs' outputs are compared with diff to
# show that a change kept every picture byte for byte.
#   tools/render_identity.sh OUTDIR [path/to/glim] > sums.txt
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: render_identity.sh OUTDIR [glim]}
glim=${2:-"$here/build/glim"}
mkdir -p "$out"
for scene in "$here"/examples/*/*.glim "$here"/tests/scenes/*.glim \
             "$here"/tests/stress/*.glim "$here"/bench/scenes/*.glim; do
    name=$(basename "$(dirname "$scene")")_$(basename "$scene" .glim)
    for threads in 1 2 3; do
        for shading in written phong; do
            png="$out/${name}_${shading}_t$threads.png"
            if [ "$shading" = written ]; then
                "$glim" render "$scene" -o "$png" --threads "$threads" 2>/dev/null || echo "FAILED $png" >&2
            else
                "$glim" render "$scene" -o "$png" --threads "$threads" --shading phong 2>/dev/null || echo "FAILED $png" >&2
            fi
        done
    done
done
cd "$out" && md5sum -- *.png
