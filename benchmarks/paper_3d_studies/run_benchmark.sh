#!/usr/bin/env bash
# The shipped 3D studies (prm/paper_backrake_study_3d.prm and
# prm/paper_chamfer_study_3d.prm) shrunk to one groove level, a 1.2 mm cut
# and two cases each, on 2 ranks; prints each study table and the wall time.
# They were CI tests while the 3D cut ran implicitly; with the explicit
# engine (the main job's) a case takes longer than the CI budget allows, so
# they are measured here.
#
#   benchmarks/paper_3d_studies/run_benchmark.sh [backrake|chamfer|all]
#
# Run from the repository root after building rockcut into build/.
set -euo pipefail
which=${1:-all}
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${STUDY3D_WORK:-/tmp/rockcut-3d-studies}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$work"
for study in backrake chamfer; do
  [ "$which" = all ] || [ "$which" = "$study" ] || continue
  sed "s|@SOURCE_DIR@|$root/tests|g" \
    "$root/benchmarks/paper_3d_studies/$study.prm.in" > "$work/$study.prm"
  start=$(date +%s)
  (cd "$work" && mpirun -np 2 "$root/build/rockcut" "$study.prm" | tee "$study.log")
  echo "$study: wall time $(( $(date +%s) - start )) s"
done
