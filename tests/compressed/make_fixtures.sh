#!/bin/bash
# Regenerates tests/compressed/fixtures/ from our generated model with glTF-Transform (npm
# @gltf-transform/cli: not a Debian package, so CI tests the committed outputs):
#   draco.glb       KHR_draco_mesh_compression (glTF-Transform's defaults: 14-bit positions,
#                   10-bit normals, 12-bit UVs, edgebreaker)
#   webp_draco.glb  EXT_texture_webp (lossless) and then Draco
# Usage: make_fixtures.sh [OUT_DIR] (default: the fixtures folder). Needs gltf-transform on PATH.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${1:-$here/fixtures}
python=/usr/bin/python3  # Debian's, with python3-numpy
command -v gltf-transform >/dev/null || { echo "make_fixtures.sh: gltf-transform is not installed" >&2; exit 2; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" "$here/model.py" "$work/model.gltf"
gltf-transform draco "$work/model.gltf" "$out/draco.glb" >/dev/null
gltf-transform webp "$work/model.gltf" "$work/webp.glb" --lossless true >/dev/null
gltf-transform draco "$work/webp.glb" "$out/webp_draco.glb" >/dev/null
echo "wrote $out/draco.glb $out/webp_draco.glb ($(gltf-transform --version 2>/dev/null | tail -1))"
