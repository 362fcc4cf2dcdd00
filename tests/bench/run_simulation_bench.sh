#!/usr/bin/env bash
# Runs `gripperlab bench` with the MuJoCo and ODE peers in the same run. The peers are this project's own programs
# (tests/bench/peers/, the reference grasp written for each engine from the scene's facts), built here against
# Debian's libmujoco-dev and libode-dev (`./setup.sh bench` installs them).
# Usage: tests/bench/run_simulation_bench.sh [BUILD_DIR=build] [N=100] [BENCH OPTIONS, e.g. --explicit-step 5e-4]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
n=${2:-100}
peers=tests/bench/peers
args=()
mkdir -p "$build/peers"
if [[ -f /usr/include/mujoco/mujoco.h ]]; then
  g++ -O2 -std=c++17 "$peers/grasp_mj.cpp" -o "$build/peers/grasp_mj" -lmujoco
  args+=(--mujoco "$build/peers/grasp_mj")
else
  echo "note: the MuJoCo peer is not built (needs libmujoco-dev)"
fi
if [[ -f /usr/include/ode/ode.h ]]; then
  g++ -O2 -std=c++17 "$peers/grasp_ode.cpp" -o "$build/peers/grasp_ode" -lode
  args+=(--ode "$build/peers/grasp_ode")
else
  echo "note: the ODE peer is not built (needs libode-dev)"
fi
"$build/runner/gripperlab" bench -n "$n" "${args[@]}" "${@:3}"
