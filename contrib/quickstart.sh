#!/usr/bin/env bash
# Quick start, first command: install the Debian packages, configure and
# build rockcut in build/, run the main job (the paper's FEM cut in 2D:
# damage, erosion and friction) on 2 MPI ranks and print its headline
# numbers.
set -euo pipefail
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/contrib/install_dependencies.sh"
"$root/contrib/build.sh"
cd "$root"
mpirun -np 2 build/rockcut prm/paper_fem_2d.prm | grep -v "^[|+]" | tail -12
echo
echo "summary: $root/output-paper-fem-2d/summary.json"
grep -E '"(n_dofs|wall_time_s|cutting_force_N|normal_force_N|aggressiveness|force_angle_deg|mse_MPa|mse_nominal_MPa|removed_volume_m3)"' \
  "$root/output-paper-fem-2d/summary.json"
