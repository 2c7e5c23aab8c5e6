#!/usr/bin/env bash
# Builds and runs every test twice: Release with g++, and Debug with clang++ under
# AddressSanitizer + UndefinedBehaviorSanitizer, where the libFuzzer targets (fuzz/) also build
# and run a short smoke pass over their seed corpora. Warnings are errors in both.
# Usage: scripts/test.sh [release|sanitize]   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/ensure-packages.sh cmake ninja-build g++ clang libclang-rt-14-dev pkg-config \
    libgtest-dev libgmock-dev libeigen3-dev libglm-dev libboost-dev libbenchmark-dev \
    libcli11-dev nlohmann-json3-dev chromium
# The --html viewer is bundled from the npm registry at build time (Node.js and npm; this
# machine kind has Node.js 20 with npm) and tested in headless Chromium (tests/browser/).
command -v node >/dev/null || bash scripts/ensure-packages.sh nodejs
command -v npm >/dev/null || bash scripts/ensure-packages.sh npm
jobs=$(nproc)
which=${1:-all}

run() { # name, then cmake options
    local name=$1
    shift
    echo "=== $name"
    cmake -S . -B "build/$name" -G Ninja -DORIENT_WERROR=ON "$@" >/dev/null
    cmake --build "build/$name" -j "$jobs"
    ctest --test-dir "build/$name" -j "$jobs" --output-on-failure
}

if [[ $which == all || $which == release ]]; then
    # The test programs at -O2 (the release build is CI's longest stage), and the
    # codegen-sensitive ones also at Release's -O3 with -march=native (tests/CMakeLists.txt).
    run release-gcc -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ \
        -DORIENT_TEST_OPTIMIZATION=-O2 -DORIENT_TEST_NATIVE=ON -DORIENT_BUILD_BENCH=ON
fi
if [[ $which == all || $which == sanitize ]]; then
    # Without the benchmark programs (the release stage builds them and runs speed_smoke), the
    # batch headers' warning checks (compiler runs that do not depend on this build's flags) and
    # the batch tests' " (no dispatch)" copies, which the release stage runs: CI's time. On
    # x86-64 for x86-64-v2 (SSE4.1), where the batch angle kernels are used (on baseline SSE2 the
    # batch conversions call the scalar ones: orient/batch/vector_target.hpp), so that they run
    # under the sanitizers too.
    march=()
    [[ $(uname -m) == x86_64 ]] && march=(-DCMAKE_CXX_FLAGS=-march=x86-64-v2)
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
        run debug-clang-asan-ubsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ \
        -DORIENT_SANITIZE=address,undefined -DORIENT_BUILD_FUZZ=ON \
        -DORIENT_TEST_HEADER_WARNINGS=OFF -DORIENT_TEST_NO_DISPATCH=OFF "${march[@]}"
fi
