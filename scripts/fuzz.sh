#!/usr/bin/env bash
# Fuzzes the BVH parser and glTF loading from memory with cargo fuzz
# (libFuzzer), each for SECONDS (default 60), seeded from Debian's
# assimp-testmodels. Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/deps.sh assimp-testmodels assimp-utils
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked
# cargo fuzz needs nightly flags; this machine's toolchain is stable.
export RUSTC_BOOTSTRAP=1

seeds=fuzz/corpus
mkdir -p "$seeds/bvh" "$seeds/gltf"
for f in /usr/share/assimp/models/BVH/*.bvh; do
  head -c 20000 "$f" > "$seeds/bvh/$(basename "$f")"   # the hierarchy and some frames
done
cp /usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf "$seeds/gltf/"
assimp export /usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf "$seeds/gltf/simple_skin.glb" -fglb2 >/dev/null

for target in bvh gltf; do
  echo "== fuzzing $target for ${seconds}s"
  cargo fuzz run --fuzz-dir fuzz "$target" "$seeds/$target" -- -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048
done
echo "fuzz: no crashes in ${seconds}s per target"
