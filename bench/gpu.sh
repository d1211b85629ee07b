#!/usr/bin/env bash
# On a machine with a GPU: quatview render on the GPU (EGL device) against OSMesa (llvmpipe) and f3d, a
# Markdown table (bench/backends.py). Unattended: installs f3d and Xvfb if missing, builds quatview, and
# prints "no GPU found" and exits 0 where EGL lists no hardware device. Arguments go to bench/backends.py,
# e.g. bench/gpu.sh --runs 11. See bench/README.md and docs/PERFORMANCE.md ("Backends").
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo"

missing=()
command -v f3d >/dev/null 2>&1 || missing+=(f3d)
command -v Xvfb >/dev/null 2>&1 || missing+=(xvfb)
command -v python3 >/dev/null 2>&1 || missing+=(python3)
if ((${#missing[@]})); then
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  echo "bench/gpu.sh: installing ${missing[*]}" >&2
  "${sudo[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

quatview="${QUATVIEW:-$repo/build/quatview}"
if [ -z "${QUATVIEW:-}" ]; then
  build_log="$(mktemp)"
  if ! { cmake -S . -B build && cmake --build build -j"$(nproc)" --target quatview; } >"$build_log" 2>&1; then
    cat "$build_log" >&2
    rm -f "$build_log"
    echo "bench/gpu.sh: building quatview failed" >&2
    exit 1
  fi
  rm -f "$build_log"
fi

# quatview's own choice: --backend auto takes an EGL hardware device when EGL lists one.
drawn="$(env -u DISPLAY "$quatview" verify --backend auto --axis-angle 0,1,0,30 --size 64x64 2>&1 | head -n 1 || true)"
case "$drawn" in
  "backend: egl device: "*) echo "GPU: ${drawn#backend: egl device: }" ;;
  *)
    echo "no GPU found (--backend auto draws with ${drawn#backend: })"
    exit 0
    ;;
esac

exec python3 "$repo/bench/backends.py" --quatview "$quatview" --backends egl,osmesa --f3d \
  --cases "default@512x512,bench@512x512,bench@2048x2048,bench@4096x4096" "$@"
