#!/usr/bin/env bash
# The discrepancy workflow at a larger size than its tests, and its MPI
# speed-up: makes synthetic triaxial data at 10 confinements (0-60 MPa, two
# strain rates, 40 strains per curve, stress and volumetric channels) with
# softening, pressure-dependent strength and rate dependence hidden, then
# runs the workflow with the run cache off on 1 and on N ranks and prints
# the named effects and the wall times.
#
#   benchmarks/discrepancy/run_benchmark.sh [ranks (default 2)]
#
# Run from the repository root after building rockcut into build/.
set -euo pipefail
ranks=${1:-2}
root=$(cd "$(dirname "$0")/../.." && pwd)
work=${DISCREPANCY_WORK:-/tmp/rockcut-discrepancy-benchmark}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work" && mkdir -p "$work" && cd "$work"

{
  echo "test_id,kind,confinement_Pa,strain_rate_per_s"
  for i in 0 1 2 3 4 5 6 7 8 9; do
    rate=$([ $((i % 2)) -eq 0 ] && echo 1e-5 || echo 1e-3)
    echo "T$i,triaxial,$((i * 6667000)),$rate"
  done
} > tests.csv

cat > data.prm <<PRM
set Simulation type = synthetic data
include $root/prm/discrepancy_demo_material.prm
subsection Synthetic data
  set Tests file              = tests.csv
  set Hidden effects          = post-peak softening : 0.5, pressure-dependent strength : 6, rate dependence : 0.03
  set Points per curve        = 40
  set Maximum axial strain    = 0.012
  set Strain steps            = 1000
  set Volumetric strain noise = 5e-5
  set Seed                    = 7
end
subsection Output
  set Output directory = data
end
PRM
"$root/build/rockcut" data.prm

for n in 1 "$ranks"; do
  cat > fit_$n.prm <<PRM
set Simulation type = discrepancy
include $root/prm/discrepancy_demo_material.prm
subsection Discrepancy
  set Tests file        = data/tests.csv
  set Observations file = data/observations.csv
  set Base parameters   = initial strength
  set Cache runs        = false
end
subsection Output
  set Output directory = fit_$n
end
PRM
  t0=$(date +%s.%N)
  mpirun -np "$n" "$root/build/rockcut" fit_$n.prm > fit_$n.log 2>&1
  t1=$(date +%s.%N)
  echo "ranks $n: $(awk "BEGIN {print $t1 - $t0}") s wall;" \
    "$(grep 'named effects' fit_$n.log);" \
    "$(grep 'forward runs' fit_$n/discrepancy_report.txt)"
done
grep -A8 '^Final fit' fit_1/discrepancy_report.txt
