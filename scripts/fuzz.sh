#!/usr/bin/env bash
# Fuzzes the BVH parser, glTF loading from memory, pw_clip_new's arrays,
# pw_warping_new's configurations, the layer and feet configurations and the feet batch against its
# single calls with cargo fuzz (libFuzzer), each for
# SECONDS (default 60; FUZZ_TARGETS picks some), seeded from Debian's assimp-testmodels and from the
# awkward inputs of issue 15. Usage: bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/deps.sh assimp-testmodels assimp-utils
command -v cargo-fuzz >/dev/null 2>&1 || cargo install cargo-fuzz --locked
# cargo fuzz needs nightly flags; this machine's toolchain is stable.
export RUSTC_BOOTSTRAP=1

seeds=fuzz/corpus
mkdir -p "$seeds/bvh" "$seeds/gltf" "$seeds/clip_arrays" "$seeds/warp_config" "$seeds/layer_feet" "$seeds/feet_batch"
for f in /usr/share/assimp/models/BVH/*.bvh; do
  head -c 20000 "$f" > "$seeds/bvh/$(basename "$f")"   # the hierarchy and some frames
done
cp /usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf "$seeds/gltf/"
assimp export /usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf "$seeds/gltf/simple_skin.glb" -fglb2 >/dev/null

# issue 15's shapes, small enough for -max_len: channel-less joints under a
# large frame count, a deep chain, a name with spaces
{ echo HIERARCHY; for j in $(seq 0 299); do [ "$j" = 0 ] && echo "ROOT j$j" || echo "JOINT j$j"; echo "{"; echo "OFFSET 0 1 0"; echo "CHANNELS 0"; done
  for j in $(seq 0 299); do echo "}"; done; echo MOTION; echo "Frames: 65536"; echo "Frame Time: 0.0333"; } > "$seeds/bvh/channelless.bvh"
printf 'HIERARCHY\nROOT Left Hip {\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.03\n1 2 3\n' > "$seeds/bvh/spaces.bvh"
head -c 64 /dev/zero > "$seeds/clip_arrays/zeros"
printf '\003\002\001\000\000\000\000\000\000\000\000\000\000\000\000\000\000\200\077' > "$seeds/clip_arrays/one"
head -c 80 /dev/zero > "$seeds/warp_config/defaults"
head -c 120 /dev/zero > "$seeds/layer_feet/defaults"
printf '\003\001\000\000\000\000\000\000\000\000\000\000\000\000\000\000\001\002\003\000\000\200\077\000\000\000\077\000\000\200\277\000\000\000\100' > "$seeds/layer_feet/weights"
head -c 400 /dev/zero > "$seeds/feet_batch/zeros"

for target in ${FUZZ_TARGETS:-bvh gltf clip_arrays warp_config layer_feet feet_batch}; do
  echo "== fuzzing $target for ${seconds}s"
  cargo fuzz run --fuzz-dir fuzz "$target" "$seeds/$target" -- -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048
done
echo "fuzz: no crashes in ${seconds}s per target"
