#!/usr/bin/env bash
# Runs the simulation benchmark and, where ../shared/peers/mujoco-ode and libmujoco-dev are available, the MuJoCo
# peer in the same run (built into the build tree from ../shared; its code is not part of this project).
# Usage: tests/bench/run_simulation_bench.sh [BUILD_DIR=build] [N=100]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
n=${2:-100}
peer_src=../shared/peers/mujoco-ode/grasp_mj.cpp
peer_arg=()
if [[ -f $peer_src ]] && [[ -f /usr/include/mujoco/mujoco.h ]]; then
  mkdir -p "$build/peers"
  g++ -O2 -std=c++17 "$peer_src" -o "$build/peers/grasp_mj" -lmujoco
  peer_arg=(peer="$build/peers/grasp_mj")
else
  echo "note: the MuJoCo peer is not built (needs $peer_src and libmujoco-dev)"
fi
"$build/tests/simulation_bench" N="$n" "${peer_arg[@]}"
