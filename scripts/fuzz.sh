#!/usr/bin/env bash
# Fuzzes the GDF and NEMOH mesh readers with libFuzzer (fuzz/), each for a bounded time; not in CI.
# Findings (inputs that crash, trip a sanitizer, hang or throw anything but tethys::InputError) are
# kept in build-fuzz/findings/TARGET/; turn each into a test (tests/bad_input_test.cpp).
# Usage: bash scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build="$here/build-fuzz"
# clang and its runtime (libFuzzer, ASan, UBSan); only here, not in setup.sh.
packages=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "fuzz: installing ${missing[*]}" >&2
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S "$here" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTETHYS_FUZZ=ON >/dev/null
cmake --build "$build" --target fuzz_gdf fuzz_nemoh -j2
status=0
for target in gdf nemoh; do
  corpus="$build/corpus/$target"  # grows from the seeds in fuzz/corpus/TARGET
  findings="$build/findings/$target"
  mkdir -p "$corpus" "$findings"
  echo "fuzz: fuzz_$target for $seconds s" >&2
  "$build/fuzz/fuzz_$target" "$corpus" "$here/fuzz/corpus/$target" -dict="$here/fuzz/mesh.dict" \
    -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$findings/" -print_final_stats=1 || status=1
done
if ((status)); then
  echo "fuzz: findings in $build/findings (reproduce: build-fuzz/fuzz/fuzz_TARGET FILE)" >&2
fi
exit $status
