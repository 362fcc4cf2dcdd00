#!/usr/bin/env bash
# Runs `gripperlab bench` with the reference peers of ../shared/peers/mujoco-ode in the same run, where they can be
# built (libmujoco-dev, libode-dev: `./setup.sh bench` installs them). The peers are built into the build tree from
# ../shared; their code is not part of this project.
# Usage: tests/bench/run_simulation_bench.sh [BUILD_DIR=build] [N=100]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
n=${2:-100}
peers=../shared/peers/mujoco-ode
args=()
mkdir -p "$build/peers"
if [[ -f $peers/grasp_mj.cpp && -f /usr/include/mujoco/mujoco.h ]]; then
  g++ -O2 -std=c++17 "$peers/grasp_mj.cpp" -o "$build/peers/grasp_mj" -lmujoco
  args+=(--mujoco "$build/peers/grasp_mj")
else
  echo "note: the MuJoCo peer is not built (needs $peers and libmujoco-dev)"
fi
if [[ -f $peers/grasp_ode.cpp && -f /usr/include/ode/ode.h ]]; then
  g++ -O2 -std=c++17 "$peers/grasp_ode.cpp" -o "$build/peers/grasp_ode" -lode
  args+=(--ode "$build/peers/grasp_ode")
else
  echo "note: the ODE peer is not built (needs $peers and libode-dev)"
fi
"$build/runner/gripperlab" bench -n "$n" "${args[@]}"
