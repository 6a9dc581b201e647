#!/bin/sh
# Renders the lecture gallery: every examples/lecture/*.glim to
# docs/images/<name>.png, plus the teaching outputs the README shows
# (lighting terms, shading comparison, wireframe and normals overlays).
#   tools/render_gallery.sh [path/to/glim]      (default: build/glim)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
glim=${1:-"$here/build/glim"}
out="$here/docs/images"
mkdir -p "$out"
if [ ! -x "$glim" ]; then
    echo "render_gallery.sh: no glim at $glim (build it first, or pass its path)" >&2
    exit 2
fi
for scene in "$here"/examples/lecture/*.glim; do
    name=$(basename "$scene" .glim)
    "$glim" render "$scene" -o "$out/$name.png"
    echo "$out/$name.png"
done
# Teaching outputs: the lecture sphere's lighting terms, the teapot under the
# three shading models, the low-poly spheres with their triangle edges, the
# tent with its normals.
"$glim" render "$here/examples/lecture/lecture_sphere.glim" --size 192x192 \
    -o "$out/terms.png" --terms ambient,diffuse,specular,emission
"$glim" render "$here/examples/lecture/directional_333.glim" --size 256x256 \
    -o "$out/compare.png" --compare flat,smooth,phong
"$glim" render "$here/examples/lecture/flat_gouraud_phong.glim" \
    -o "$out/wireframe.png" --wireframe
# The tent's face and vertex normals under the three weightings.
"$glim" render "$here/examples/lecture/vertex_normals.glim" \
    -o "$out/normals_vertex_weights.png" --normals
echo "$out/terms*.png $out/compare.png $out/wireframe.png $out/normals_vertex_weights.png"
