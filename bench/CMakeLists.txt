# bench/: programs that measure orient against its peers. Not tests: CTest never runs them.
#   accuracy  backward error of every conversion vs Eigen and glm, 50-digit reference
#             (run through scripts/accuracy.sh)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE orient::orient orient_project_flags Eigen3::Eigen glm::glm
    Boost::headers)
# glm's gtx extensions (extractEulerAngle*) are experimental in glm's terms.
target_compile_definitions(accuracy PRIVATE GLM_ENABLE_EXPERIMENTAL GLM_FORCE_SILENT_WARNINGS)

# speed: Google Benchmark timings of orient's scalar and batch operations against Eigen and glm
# (run through scripts/bench.sh, which prints the table). Not a test: CTest only runs it for a
# moment (speed_smoke) so that CI builds and exercises it.
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
option(ORIENT_BENCH_NATIVE "Compile the speed benchmark with -march=native (AVX2 and up)" OFF)
# Another target than the build machine's, e.g. x86-64-v3 (AVX2 and FMA, no AVX-512): what
# scripts/bench.sh builds beside the native benchmark on an AVX-512 machine, so that the batch
# kernels' compute-limit goals, stated for AVX2, are measured on AVX2 code. Overrides
# ORIENT_BENCH_NATIVE.
set(ORIENT_BENCH_MARCH "" CACHE STRING "-march= value for the speed benchmark (empty: see ORIENT_BENCH_NATIVE)")
add_executable(speed speed.cpp speed_quaternion_float.cpp speed_quaternion_double.cpp
    speed_representation_float.cpp speed_representation_double.cpp speed_track_and_stream.cpp
    speed_path.cpp)
target_link_libraries(speed PRIVATE orient::orient orient_project_flags Eigen3::Eigen glm::glm
    benchmark::benchmark Threads::Threads)
target_compile_definitions(speed PRIVATE GLM_ENABLE_EXPERIMENTAL GLM_FORCE_SILENT_WARNINGS)
if(ORIENT_BENCH_MARCH)
    target_compile_options(speed PRIVATE -march=${ORIENT_BENCH_MARCH})
elseif(ORIENT_BENCH_NATIVE)
    target_compile_options(speed PRIVATE -march=native)
    # On AVX-512 targets GCC 12 reports -Wmaybe-uninitialized inside its own avx512fintrin.h
    # (_mm512_undefined_ps in _mm512_max_ps) for Eigen's stableNorm, which Eigen's AngleAxis
    # from a quaternion calls (the float quaternion → axis-angle benchmark): a false positive in
    # system headers' code, not orient's, that would fail an ORIENT_WERROR build of the benchmark.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        set_source_files_properties(speed_representation_float.cpp PROPERTIES
            COMPILE_OPTIONS -Wno-maybe-uninitialized)
    endif()
endif()
if(ORIENT_BUILD_TESTS)
    add_test(NAME speed_smoke COMMAND speed --benchmark_min_time=0.001
        "--benchmark_filter=^(quat_product|rotate_vec3|mat3_to_quat|nlerp|quat_to_euler_zxz)/(orient|orient_soa|orient_soa_mt2)/float/65536$")
    set_tests_properties(speed_smoke PROPERTIES TIMEOUT 300)
    # scripts/bench_table.py on a moment's run of a few rows (the scalar loops and the batch
    # kernels at N = 64, 256 and 65,536 and the clock): the table and its goals summary print, and
    # the -O2 table (given the same file as the -O2 run, so every ratio is 1.00).
    find_package(Python3 COMPONENTS Interpreter)
    if(Python3_Interpreter_FOUND)
        set(table_json "${CMAKE_CURRENT_BINARY_DIR}/speed_table_smoke.json")
        add_test(NAME speed_table_smoke COMMAND bash -c
            "set -eo pipefail; \"$1\" --benchmark_min_time=0.001 --benchmark_out=\"$2\" --benchmark_out_format=json \"--benchmark_filter=^(quat_product|nlerp)/(orient|eigen|glm|orient_batch|orient_soa|orient_soa_mt2)/float/(64|256|65536)$|^clock_add_chain/\" >/dev/null; \"$3\" \"$4\" \"$2\" --o2 \"$2\" >\"$2.txt\"; grep -q '^| nlerp, float batch, in L1, ' \"$2.txt\"; grep -q '^| nlerp | float | soa | .* | 1.00 |$' \"$2.txt\""
            bash $<TARGET_FILE:speed> ${table_json} ${Python3_EXECUTABLE}
            ${PROJECT_SOURCE_DIR}/scripts/bench_table.py)
        set_tests_properties(speed_table_smoke PROPERTIES TIMEOUT 300)
    endif()
endif()
