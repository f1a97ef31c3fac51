#!/usr/bin/env bash
# Builds and runs the stick-man demo. Headless by default: renders every view
# (the thesis's seven, and the walk + run jog) offscreen, under xvfb-run with
# Mesa's software renderer when there is no display, and writes PNG frames and
# a contact sheet to demo_frames/. `bash scripts/run.sh --window` opens a
# window instead (H lists the keys). Your own motion: `--walk FILE[#ANIM]
# --pose FILE@SECONDS` (BVH or glTF; bare names are looked up among Debian's
# assimp-testmodels, e.g. `--walk 01_01.bvh --pose 01_03.bvh@10.0`).
# Works on a fresh Debian machine with only Rust installed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh cmake make g++ libglm-dev libglfw3-dev libstb-dev libgl-dev xvfb xauth libgl1-mesa-dri assimp-testmodels
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
cmake --build build -j"$(nproc)" --target posewarp_demo warp_example
demo=./build/cpp_demo/posewarp_demo
if [ "${1:-}" = "--window" ]; then
  shift
  exec "$demo" "$@"
fi
args=(--headless --frames 8 --out demo_frames "$@")
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$demo" "${args[@]}"
fi
exec "$demo" "${args[@]}"
