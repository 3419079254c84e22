#!/usr/bin/env bash
# Builds the libFuzzer targets (scene parser, mesh loader) with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz, and runs each for SECONDS (default 60):
#   ./scripts/fuzz.sh [SECONDS]
# Findings (crash-*, timeout-*, oom-*) are left in build-fuzz/tests/fuzz_<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
./scripts/install-deps.sh
missing=()
for p in clang libclang-rt-14-dev libomp-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  [ "$(id -u)" -eq 0 ] || { echo "fuzz: missing packages: ${missing[*]}" >&2; exit 1; }
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISPH_FUZZ=ON -DISPH_FUZZ_SECONDS="$seconds"
cmake --build build-fuzz -j2 --target scene_fuzz mesh_fuzz
ctest --test-dir build-fuzz -L fuzz --output-on-failure
