#!/usr/bin/env bash
# Times orient against Eigen and glm (bench/speed.cpp, Google Benchmark) and prints the table
# (scripts/bench_table.py): per operation, orient's time per element and its ratio to Eigen and
# glm, the batch kernels' cycles per element, and at 4,000,000 elements their fraction of the
# measured STREAM bandwidth. Configures a Release build with -DORIENT_BUILD_BENCH=ON into
# build-bench-speed (with -march=native: ORIENT_BENCH_NATIVE=ON, unless NATIVE=0 is set), builds
# `speed`, runs it with JSON output (kept in build-bench-speed/speed.json) and prints the table;
# on an AVX-512 machine also an x86-64-v3 (AVX2) build of the float batch kernels' compute-limit
# benchmarks (build-bench-speed-avx2, see below), and a build at -O2 of the batch kernels at
# N = 65536 (build-bench-speed-o2, see below; O2=0 skips it).
# Run it on an idle machine: every other process shows up in the numbers.
# Installs the Debian packages it needs when they are missing (as root).
# Usage: scripts/bench.sh [Google Benchmark options], default
#        --benchmark_repetitions=5 --benchmark_min_time=0.2 --benchmark_enable_random_interleaving=true
#        (the table takes the minimum);
#        e.g. scripts/bench.sh --benchmark_filter='^(quat_product|nlerp)/' --benchmark_repetitions=3
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
native=${NATIVE:-1}
build="$root/build-bench-speed"
[[ $native == 1 ]] || build="$root/build-bench-speed-generic"
bash "$root/scripts/ensure-packages.sh" cmake ninja-build g++ libbenchmark-dev libeigen3-dev \
    libglm-dev libboost-dev python3
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DORIENT_BUILD_BENCH=ON \
    -DORIENT_BENCH_NATIVE=$([[ $native == 1 ]] && echo ON || echo OFF) \
    -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target speed -j 2 >/dev/null
args=("$@")
# Repetitions in random order among all the benchmarks' (Google Benchmark's random interleaving),
# so that a noisy stretch of the machine's time does not fall on all repetitions of one library's
# loop: the table takes each benchmark's fastest repetition.
((${#args[@]})) || args=(--benchmark_repetitions=5 --benchmark_min_time=0.2
    --benchmark_enable_random_interleaving=true)
json="$build/speed.json"
"$build/bench/speed" "${args[@]}" --benchmark_out="$json" --benchmark_out_format=json >/dev/null
# On a processor with AVX-512, -march=native vectorises with 512-bit registers, but the batch
# kernels' compute-limit goals are stated for AVX2: so there the float batch kernels at N = 64 and
# 256 (and the clock) are also timed in a build for x86-64-v3 (AVX2 and FMA, 256-bit vectors:
# what an AVX2 machine's -march=native gives), whose cycles per element the table prints beside
# the native ones and judges those goals on. Same options, without a --benchmark_filter.
avx2_json=()
if [[ $native == 1 && $(uname -m) == x86_64 ]] && grep -qw avx512f /proc/cpuinfo; then
    avx2="$root/build-bench-speed-avx2"
    cmake -S "$root" -B "$avx2" -G Ninja -DCMAKE_BUILD_TYPE=Release -DORIENT_BUILD_BENCH=ON \
        -DORIENT_BENCH_MARCH=x86-64-v3 -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_EXAMPLES=OFF \
        >/dev/null
    cmake --build "$avx2" --target speed -j 2 >/dev/null
    rest=()
    for a in "${args[@]}"; do [[ $a == --benchmark_filter=* ]] || rest+=("$a"); done
    avx2_json=("$avx2/speed.json")
    "$avx2/bench/speed" "${rest[@]}" \
        --benchmark_filter='(/orient_(batch|soa)/float/(64|256)$)|^clock_add_chain/' \
        --benchmark_out="${avx2_json[0]}" --benchmark_out_format=json >/dev/null
fi
# The batch kernels at N = 65536 also from a build at -O2 (CMake's RelWithDebInfo, the first
# build's -march), where GCC vectorises with its "very cheap" cost model: the last table compares
# them with the -O3 build (orient/batch/loop.hpp, for_each_index). Set O2=0 to skip it.
o2_args=()
if [[ ${O2:-1} == 1 ]]; then
    o2="$root/build-bench-speed-o2"
    [[ $native == 1 ]] || o2="$root/build-bench-speed-generic-o2"
    cmake -S "$root" -B "$o2" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DORIENT_BUILD_BENCH=ON \
        -DORIENT_BENCH_NATIVE=$([[ $native == 1 ]] && echo ON || echo OFF) \
        -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_EXAMPLES=OFF >/dev/null
    cmake --build "$o2" --target speed -j 2 >/dev/null
    rest=()
    for a in "${args[@]}"; do [[ $a == --benchmark_filter=* ]] || rest+=("$a"); done
    o2_args=(--o2 "$o2/speed.json")
    "$o2/bench/speed" "${rest[@]}" --benchmark_filter='/orient_(batch|soa)/(float|double)/65536$' \
        --benchmark_out="$o2/speed.json" --benchmark_out_format=json >/dev/null
fi
python3 "$root/scripts/bench_table.py" "$json" "${avx2_json[@]}" "${o2_args[@]}"
