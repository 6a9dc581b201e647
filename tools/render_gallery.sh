#!/bin/sh
# Renders the lecture gallery (docs/gallery.md): every examples/lecture/*.glim
# to <name>.png with the labels of its "// labels:" line under its panels,
# plus the teaching outputs the gallery and the README show (lighting terms,
# shading comparison, wireframe and normals overlays, the vectors at a pixel,
# a glim diff heat map).
#   tools/render_gallery.sh [path/to/glim [OUTDIR]]   (default: build/glim, docs/images)
# The test suite runs it into a temporary folder and compares every image with
# the committed one (ctest -R teaching_gallery).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
glim=${1:-"$here/build/glim"}
out=${2:-"$here/docs/images"}
mkdir -p "$out"
if [ ! -x "$glim" ]; then
    echo "render_gallery.sh: no glim at $glim (build it first, or pass its path)" >&2
    exit 2
fi
lecture="$here/examples/lecture"
labels_of() {
    sed -n 's|^// labels: ||p' "$1" | head -n 1
}
for scene in "$lecture"/*.glim; do
    name=$(basename "$scene" .glim)
    labels=$(labels_of "$scene")
    if [ -z "$labels" ]; then
        echo "render_gallery.sh: $scene has no '// labels:' line" >&2
        exit 2
    fi
    "$glim" render "$scene" -o "$out/$name.png" --labels "$labels"
    echo "$out/$name.png"
done
# Teaching outputs: the lecture sphere's lighting terms, the teapot under the
# three shading models, the low-poly spheres with their triangle edges, the
# tent with its normals, the vectors at one pixel of the lecture sphere.
"$glim" render "$lecture/lecture_sphere.glim" --size 320x320 \
    -o "$out/terms.png" --terms ambient,diffuse,specular,emission
"$glim" render "$lecture/directional_333.glim" \
    -o "$out/compare.png" --compare flat,smooth,phong
"$glim" render "$lecture/flat_gouraud_phong.glim" \
    -o "$out/wireframe.png" --wireframe --labels "$(labels_of "$lecture/flat_gouraud_phong.glim")"
"$glim" render "$lecture/vertex_normals.glim" \
    -o "$out/normals_vertex_weights.png" --normals --labels "$(labels_of "$lecture/vertex_normals.glim")"
"$glim" explain "$lecture/lecture_sphere.glim" 190 205 --size 320x320 \
    --draw "$out/vectors.png" >/dev/null
# A glim diff heat map: the example class's ben against the reference (exit 1: they differ).
status=0
"$glim" diff "$here/examples/grading/reference.glim" "$here/examples/grading/class/ben.glim" \
    -o "$out/diff_ben.png" >/dev/null || status=$?
if [ "$status" -ne 1 ]; then
    echo "render_gallery.sh: glim diff exited $status, expected 1 (the scenes differ)" >&2
    exit 2
fi
echo "$out/terms*.png $out/compare.png $out/wireframe.png $out/normals_vertex_weights.png $out/vectors.png $out/diff_ben.png"
