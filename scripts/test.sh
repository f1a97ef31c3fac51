#!/usr/bin/env bash
# Runs every test: formatting and lints, the CMake build and the whole ctest
# suite (C and C++ API tests, header tests, the C++ bindings, the headless demo,
# the installed-package consumer, the native link line, and `cargo test
# --workspace` with the loaders' real-data tests and the differential tests
# against the transcription of the thesis's C++), then the C and C++ tests
# again under AddressSanitizer and UndefinedBehaviorSanitizer.
# Works on a fresh Debian machine with only Rust installed.
set -euo pipefail
cd "$(dirname "$0")/.."

began=$SECONDS
step() { echo "== $1 ($((SECONDS - began)) s)"; }
bash scripts/deps.sh cmake make g++ pkg-config assimp-testmodels assimp-utils \
  libglm-dev libglfw3-dev libstb-dev libgl-dev xvfb xauth libgl1-mesa-dri \
  blender python3-numpy chromium abigail-tools
# (npm from Debian only where no node is there: a node of another packaging
# may carry its own npm, and Debian's npm would conflict with it)
command -v npm >/dev/null 2>&1 || bash scripts/deps.sh nodejs npm
# three.js for the test that plays our glTF in Chromium (#30, 2), the version
# tests/threejs/package-lock.json pins
if ! grep -qs '"version": "0.187.0"' tests/threejs/node_modules/three/package.json; then
  npm ci --prefix tests/threejs --no-audit --no-fund --loglevel=error
fi

for component in rustfmt clippy; do
  if ! cargo "${component/rustfmt/fmt}" --version >/dev/null 2>&1; then
    rustup component add "$component" || { echo "posewarp: cargo $component is missing and could not be installed" >&2; exit 1; }
  fi
done

installs=$((SECONDS - began))
# One target directory for every cargo step (lints, docs, CMake's cargo steps,
# cargo test): nothing is built twice.
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
# Test builds keep line tables (backtraces name the line) but no full debug
# info: much less to generate and link for the thirty test binaries.
export CARGO_PROFILE_DEV_DEBUG="${CARGO_PROFILE_DEV_DEBUG:-line-tables-only}"
# And the same for build scripts and proc macros: cargo builds a crate that is
# both a host and a target dependency once, in the dev profile, and cargo
# test has such crates (cbindgen's syn) where the library's build has not;
# with the two profiles equal the host crates (and the core above them) are
# one build for every cargo step, not one for cargo test and one for the rest.
export CARGO_PROFILE_DEV_BUILD_OVERRIDE_DEBUG="${CARGO_PROFILE_DEV_BUILD_OVERRIDE_DEBUG:-$CARGO_PROFILE_DEV_DEBUG}"

step "cargo fmt --check"
cargo fmt --all -- --check
step "cargo clippy"
cargo clippy --workspace --all-targets --quiet -- -D warnings
step "cargo doc (broken links fail)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -p posewarp -p posewarp-ffi --quiet

build=build-test
step "cmake ($build)"
# C and C++ in release; the Rust library and the tool in cargo's dev profile
# (the core at opt-level 1), the profile cargo test builds them with, so
# nothing of Rust is compiled twice. A release build of the library is what
# `cmake -DCMAKE_BUILD_TYPE=Release` gives users; the benchmarks measure it.
# The C++ tests built without exceptions are left to the sanitizer tree
# below, which builds and runs them (about 14 s of CPU less).
# The C and C++ at -O2, not CMake's -O3 for Release: the warnings that need
# the optimiser (-Wmaybe-uninitialized and the like, -Werror here) come with
# -O2, and the tests, the demo and the port kits compile in 63 s of CPU, not 79.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DPOSEWARP_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" \
  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DPOSEWARP_CARGO_PROFILE=dev -DPOSEWARP_CLI_CARGO_PROFILE=dev -DPOSEWARP_TEST_NOEXCEPT=OFF >/dev/null
cmake --build "$build" -j"$(nproc)"

step "C and C++ tests under ASan + UBSan (build-asan)"
# (the library the build above made: nothing of Rust is built again)
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DPOSEWARP_SANITIZE=ON -DPOSEWARP_BUILD_DEMO=OFF \
  -DPOSEWARP_BUILD_CLI=OFF -DPOSEWARP_CARGO_PROFILE=dev -DPOSEWARP_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" >/dev/null
# every program of posewarp_test() in tests/CMakeLists.txt (the C and C++ API
# tests, the port kit), built side by side, run by their label
cmake --build build-asan -j"$(nproc)" --target posewarp_api_tests
# grep reads all of ldd's output: with -q it may exit first and, under pipefail, fail the pipeline
ldd build-asan/tests/c_api | grep libasan >/dev/null || { echo "posewarp: the sanitizer build is not linked with ASan" >&2; exit 1; }
(cd build-asan && ctest --output-on-failure --no-tests=error -j"$(nproc)" -L '^api$')

step "ctest"
(cd "$build" && ctest --output-on-failure -j"$(nproc)")

total=$((SECONDS - began))
echo "posewarp: package installs ${installs} s; build and test $((total - installs)) s (limit 300 s)"
