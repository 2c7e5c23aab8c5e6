#!/usr/bin/env bash
# Builds and runs every test twice: Release with g++, and Debug with clang++ under
# AddressSanitizer + UndefinedBehaviorSanitizer, where the libFuzzer targets (fuzz/) also build
# and run a short smoke pass over their seed corpora; then the test programs that run batch
# calls on several threads (the worker pool, orient/batch/thread_pool.hpp) a third time, Debug
# with clang++ under ThreadSanitizer. Warnings are errors in all three.
# Usage: scripts/test.sh [release|sanitize|thread]   (default: all three)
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
if [[ $which == all || $which == thread ]]; then
    # The programs whose tests call batch::parallel (concurrent callers, nested calls, calls
    # at exit, chunks taken from other threads' shares), under ThreadSanitizer: about two
    # minutes, so only these are built.
    echo "=== debug-clang-tsan"
    tsan_tests=(batch_parallel_test batch_test batch_convert_test batch_track_test batch_path_test
        batch_streaming_test)
    cmake -S . -B build/debug-clang-tsan -G Ninja -DORIENT_WERROR=ON -DCMAKE_BUILD_TYPE=Debug \
        -DCMAKE_CXX_COMPILER=clang++ -DORIENT_SANITIZE=thread -DORIENT_TEST_HEADER_WARNINGS=OFF \
        -DORIENT_TEST_NO_DISPATCH=OFF >/dev/null
    cmake --build build/debug-clang-tsan -j "$jobs" --target "${tsan_tests[@]}"
    for t in "${tsan_tests[@]}"; do
        TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
            "build/debug-clang-tsan/tests/$t" --gtest_brief=1
    done
fi
