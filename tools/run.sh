#!/usr/bin/env bash
# The main job on the bundled default mesh: build, then print the hierarchy of testdata/blob.ply and
# write every level (rebuilt from the base) to build/levels/blob_level<K>.ply.
# Any other mesh: tools/run.sh path/to/mesh.{ply,obj,stl,gltf,glb}
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
mesh=${1:-testdata/blob.ply}
mkdir -p build/levels
name=$(basename "${mesh%.*}")
build/iwavelet_hierarchy -i "$mesh" -o "build/levels/$name"
