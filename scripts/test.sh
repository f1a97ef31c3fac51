#!/usr/bin/env bash
# Runs every test: formatting and lints, then the CMake build and the whole
# ctest suite (C and C++ API tests, header tests, the installed-package
# consumer, the native link line, and `cargo test --workspace`).
# Works on a fresh Debian machine with only Rust installed.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh cmake make g++ pkg-config assimp-testmodels assimp-utils

for component in rustfmt clippy; do
  if ! cargo "${component/rustfmt/fmt}" --version >/dev/null 2>&1; then
    rustup component add "$component" || { echo "posewarp: cargo $component is missing and could not be installed" >&2; exit 1; }
  fi
done

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --quiet -- -D warnings

build=build-test
echo "== cmake ($build)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
echo "== ctest"
cd "$build"
ctest --output-on-failure -j1
