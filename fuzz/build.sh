#!/usr/bin/env bash
# Configures and builds the libFuzzer targets into build-fuzz/ (clang, ASan + UBSan on every
# library they link, ccache when present). Only the libraries the targets need are built.
# Usage: fuzz/build.sh   (DESPIN_FUZZ_BUILD_DIR overrides the directory)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DESPIN_FUZZ_BUILD_DIR:-$here/build-fuzz}"
jobs="${DESPIN_JOBS:-$(nproc)}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$here}"
# -O1 and line tables only: fast to compile (CI builds this from scratch), enough for
# symbolised sanitizer reports. Build type "Fuzz" adds no flags of its own.
san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -gline-tables-only"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Fuzz \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$san -fsanitize=fuzzer-no-link" -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" \
  -DCMAKE_EXE_LINKER_FLAGS="$san" \
  -DDESPIN_BUILD_TESTS=OFF -DDESPIN_BUILD_BENCHMARKS=OFF -DDESPIN_BUILD_FUZZERS=ON >/dev/null
cmake --build "$build" -j "$jobs" --target fuzzers
