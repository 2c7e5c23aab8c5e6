# libFuzzer targets (docs/reliability.md): one program per target, <target>_fuzz, built with
# -fsanitize=fuzzer,address,undefined, and a CTest smoke run of each (fuzz_smoke_<target>):
# its seed corpus fuzz/corpus/<target>/ plus a fixed number of seeded mutations, so it is
# repeatable and short. scripts/fuzz.sh runs them for longer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ORIENT_BUILD_FUZZ needs clang++ (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json 3.2 REQUIRED CONFIG)

set(ORIENT_FUZZ_SMOKE_RUNS 3000 CACHE STRING
    "Mutations each fuzz_smoke_<target> test runs after its seed corpus (with -seed=1)")

add_library(orient_fuzz_flags INTERFACE)
target_compile_options(orient_fuzz_flags INTERFACE -g -fno-omit-frame-pointer $<$<CONFIG:Debug>:-O1>
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
target_link_options(orient_fuzz_flags INTERFACE -fsanitize=address,undefined)
target_link_libraries(orient_fuzz_flags INTERFACE orient::orient orient_project_flags)

# The command-line tool's parsers, compiled here with the fuzzer's instrumentation (the tool
# itself, orient_cli, is built as before).
set(cli ${PROJECT_SOURCE_DIR}/src/cli)
add_library(orient_fuzz_cli STATIC ${cli}/number_io.cpp ${cli}/rep.cpp ${cli}/preset_rep.cpp
    ${cli}/rep_io.cpp ${cli}/scene.cpp)
target_include_directories(orient_fuzz_cli PUBLIC ${cli})
target_link_libraries(orient_fuzz_cli PUBLIC orient_fuzz_flags nlohmann_json::nlohmann_json)

set(ORIENT_FUZZ_TARGETS numbers scene euler_sequence convert track)
foreach(target IN LISTS ORIENT_FUZZ_TARGETS)
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    target_link_libraries(${target}_fuzz PRIVATE orient_fuzz_flags)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_smoke_${target}
        COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}_fuzz>
                -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/smoke/${target}
                -DRUNS=${ORIENT_FUZZ_SMOKE_RUNS} -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke.cmake)
    set_tests_properties(fuzz_smoke_${target} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()
foreach(target numbers scene)
    target_link_libraries(${target}_fuzz PRIVATE orient_fuzz_cli)
endforeach()
