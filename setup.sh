#!/usr/bin/env bash
# GripperLab set-up on Debian 12: installs the Debian packages it needs (a no-op when they are present), builds, and
# runs a job. Run from the repository root.
#   ./setup.sh quickstart   install, build (Release), run experiments/quickstart.yaml; out/quickstart/report.html
#   ./setup.sh test         install (plus slurm-wlm, munge, chromium, strace, clang for the tests), build, run the whole
#                           test suite in Release, then under ASan + UBSan (clang) the unit and integration tests
#                           (labels: tests/CMakeLists.txt), then each libFuzzer target for FUZZ_SECONDS (default 20)
#   ./setup.sh install      the packages, three.js (npm ci in report/web), and Simbody built from Debian's source
#                           package into SIMBODY_PREFIX (once)
#   ./setup.sh build        install, then the Release build (build/runner/gripperlab)
#   ./setup.sh bench        install (plus the peers' libmujoco-dev, libode-dev), build, run the simulation benchmark
# With CI=true in the environment, compiler warnings are errors. SIMBODY_PREFIX (default /opt/gripperlab/simbody) is
# where deps/simbody/build.sh installs the project's Release Simbody; a later run, or CI, reuses it.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  g++ cmake make ninja-build pkg-config
  libeigen3-dev libfcl-dev libassimp-dev libosmesa6-dev libembree-dev
  libqhull-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libnlopt-cxx-dev libcgal-dev libsqlite3-dev
  libgtest-dev libpng-dev libxxhash-dev
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev libocct-data-exchange-dev  # STEP
  dpkg-dev liblapack-dev libblas-dev  # Simbody's source package (apt-get source) and its build dependencies
)
# The one-machine Slurm cluster of tests/slurm/slurm_cluster_test.sh, the browser of the report test, strace for
# the kill-point test (it kills a run at its N-th write), and clang with libFuzzer for the fuzz targets.
TEST_PACKAGES=(slurm-wlm munge chromium strace clang libclang-rt-14-dev)
JOBS=$(nproc 2>/dev/null || echo 2)
SIMBODY_PREFIX=${SIMBODY_PREFIX:-/opt/gripperlab/simbody}
WERROR=OFF
[[ "${CI:-}" == "true" ]] && WERROR=ON

install_packages() {  # [extra packages...]
  local missing=() wanted=("${PACKAGES[@]}" "$@")
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]} == 0)); then
    echo "setup: all ${#wanted[@]} Debian packages are present"
    return
  fi
  echo "setup: installing ${missing[*]}"
  local sudo=()
  [[ $(id -u) -ne 0 ]] && sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# three.js for the report's 3D views, at the version report/web/package-lock.json pins (npm ci; skipped when that
# version is there). npm is Debian's package unless the machine already has one (NodeSource's nodejs carries its own).
install_web() {
  local pinned
  pinned=$(sed -n 's/.*"three": "\(.*\)".*/\1/p' report/web/package.json)
  if grep -qs "\"version\": \"$pinned\"" report/web/node_modules/three/package.json; then
    echo "setup: three.js $pinned is present"
    return
  fi
  (cd report/web && npm ci --no-audit --no-fund --ignore-scripts)
}

install_all() {  # [extra packages...]
  local web=()
  command -v npm >/dev/null || web=(npm)
  install_packages "${web[@]}" "$@"
  install_web
  deps/simbody/build.sh "$SIMBODY_PREFIX"
}

build() {  # build DIR TYPE [TARGET | -DOPTION=VALUE ...]: all targets, or only the TARGETs named (the quickstart and
  # the bench need the program alone, the sanitizer pass its test programs); an option is passed to CMake
  local dir=$1 type=$2 targets=() options=()
  shift 2
  for a in "$@"; do if [[ $a == -D* ]]; then options+=("$a"); else targets+=(--target "$a"); fi; done
  # A folder configured for another compiler is configured afresh (CMake cannot switch a folder's compiler).
  local compiler="" generator=()
  for a in "${options[@]}"; do [[ $a == -DCMAKE_CXX_COMPILER=* ]] && compiler=${a#*=}; done
  if [[ -n $compiler && -f $dir/CMakeCache.txt ]] &&
    ! grep -q "^CMAKE_CXX_COMPILER:[A-Z]*=.*${compiler}\$" "$dir/CMakeCache.txt"; then
    rm -rf "$dir"
  fi
  [[ -f $dir/CMakeCache.txt ]] || generator=(-G Ninja)  # a folder made earlier keeps its generator
  cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" -DGRIPPERLAB_WERROR="$WERROR" \
    -DGRIPPERLAB_SIMBODY_PREFIX="$SIMBODY_PREFIX" "${options[@]}" >/dev/null
  cmake --build "$dir" -j "$JOBS" "${targets[@]}"
}

case "${1:-}" in
  install)
    install_all ;;
  build)
    install_all
    build build Release ;;
  quickstart)
    install_all
    build build Release gripperlab
    build/runner/gripperlab run experiments/quickstart.yaml --out out/quickstart
    echo "setup: quickstart done: open out/quickstart/report.html (results in out/quickstart/results.sqlite)" ;;
  bench)
    install_all libmujoco-dev libode-dev
    build build Release gripperlab
    tests/bench/run_simulation_bench.sh build "${2:-100}" ;;
  test)
    install_all "${TEST_PACKAGES[@]}"
    build build Release
    ctest --test-dir build --output-on-failure -j "$JOBS"
    # One clang tree for the sanitizer pass and the bounded fuzz run: libFuzzer's edge counters cost its tests ~3 %.
    build build-sanitize Sanitize -DCMAKE_CXX_COMPILER=clang++ -DGRIPPERLAB_TEST_SHARDS=2 -DGRIPPERLAB_FUZZ=EDGES \
      tests-unit-integration
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
      LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp" \
      ctest --test-dir build-sanitize --output-on-failure -j "$JOBS" --label-regex "unit|integration"
    tests/fuzz/run_fuzzers.sh build-sanitize "${FUZZ_SECONDS:-20}" "$SIMBODY_PREFIX" ;;
  *)
    sed -n '2,12p' "$0"
    exit 1 ;;
esac
