#!/usr/bin/env bash
# CI step: builds the fuzz targets in build-fuzz/ (ASan + UBSan) and runs each for a few
# seconds on its seed corpus (DESPIN_FUZZ_CI_SECONDS, default 8). Fails on any crash, hang,
# out-of-memory or leak; the input is left in build-fuzz/artifacts/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Targets with an open finding (fuzz/README.md) can be left out with DESPIN_FUZZ_CI_SKIP="t1 t2"
# until it is fixed, so that CI stays a check of what is fixed; none is left out now.
skip=" ${DESPIN_FUZZ_CI_SKIP-} "
targets=()
for t in fuzz_scenario_text fuzz_mesh_obj fuzz_mesh_stl fuzz_mesh_ply fuzz_mesh_gltf \
         fuzz_merit_expression fuzz_mcap_reader fuzz_mcap_recover fuzz_dds_samples; do
  [[ "$skip" == *" $t "* ]] || targets+=("$t")
done
"$here/fuzz/build.sh" >/dev/null
DESPIN_FUZZ_NO_BUILD=1 exec "$here/bench/fuzz" "${DESPIN_FUZZ_CI_SECONDS:-8}" "${targets[@]}"
