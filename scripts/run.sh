#!/usr/bin/env bash
# Builds the library with CMake and runs the example: the built-in walk
# warped onto each built-in pose, printed as numbers.
# Works on a fresh Debian machine with only Rust installed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh cmake make g++
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
cmake --build build -j"$(nproc)" --target warp_example
./build/warp_example "$@"
