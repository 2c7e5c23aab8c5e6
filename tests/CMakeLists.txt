# Each tests/*_test.cpp is one GoogleTest program, registered with CTest test by test.
find_package(GTest REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_library(orient_test_support INTERFACE)
target_include_directories(orient_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orient_test_support INTERFACE orient::orient orient_project_flags
    GTest::gtest GTest::gtest_main Eigen3::Eigen glm::glm Boost::headers)
# glm's experimental extensions (gtx) are oracles in the tests only.
target_compile_definitions(orient_test_support INTERFACE GLM_ENABLE_EXPERIMENTAL
    GLM_FORCE_SILENT_WARNINGS)

# The heavy headers every test parses (GoogleTest, Boost.Multiprecision, Eigen, glm), compiled
# once and reused by every test program: this halves the test build.
add_library(orient_test_pch OBJECT support/precompiled.cpp)
target_link_libraries(orient_test_pch PRIVATE orient_test_support)
target_precompile_headers(orient_test_pch PRIVATE <gtest/gtest.h>
    <boost/multiprecision/cpp_bin_float.hpp> <Eigen/Geometry> <glm/glm.hpp>
    <glm/gtc/quaternion.hpp> <random> <vector> <string> <sstream>)

# An optimisation flag for the test programs, after the build type's: CI's release stage passes
# -O2, which builds them about 20 % faster than Release's -O3. The programs users build (CLI,
# demo, benchmarks) keep the build type's flags, and so do the -march=native copies below
# (ORIENT_TEST_NATIVE): there the batch kernels are tested as -O3's vectoriser transforms them.
set(ORIENT_TEST_OPTIMIZATION "" CACHE STRING
    "Optimisation flag for the test programs (e.g. -O2); empty: the build type's")
function(orient_test_optimization target)
    if(ORIENT_TEST_OPTIMIZATION)
        target_compile_options(${target} PRIVATE ${ORIENT_TEST_OPTIMIZATION})
    endif()
endfunction()
orient_test_optimization(orient_test_pch)

include(GoogleTest)
file(GLOB ORIENT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS ORIENT_TEST_SOURCES)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE orient_test_support)
    orient_test_optimization(${name})
    target_precompile_headers(${name} REUSE_FROM orient_test_pch)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endforeach()

# The tests of the code whose rounding the target's instructions can change (the batch kernels,
# the scalar speed paths, sin/cos and atan2), built a second time with -march=native as
# <name>_native (test names end in " (native)"): wider vectors and FMA contraction (GCC's default
# there; orient's other programs are built with -ffp-contract=off), which the default x86-64
# (SSE2) build does not have and users who build with -march do. CI's release stage turns it on.
option(ORIENT_TEST_NATIVE "Also build the codegen-sensitive tests with -march=native" OFF)
if(ORIENT_TEST_NATIVE)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-march=native ORIENT_COMPILER_HAS_MARCH_NATIVE)
    if(NOT ORIENT_COMPILER_HAS_MARCH_NATIVE)
        message(FATAL_ERROR "ORIENT_TEST_NATIVE: ${CMAKE_CXX_COMPILER} does not accept -march=native")
    endif()
    foreach(name batch_test batch_angles_test batch_track_test batch_convert_test
            convert_speed_paths_test sincos_test atan2_test)
        add_executable(${name}_native ${name}.cpp)
        target_link_libraries(${name}_native PRIVATE orient_test_support)
        target_compile_options(${name}_native PRIVATE -march=native)
        # With the compiler's default contraction (GCC: fused wherever it chooses): the kernels
        # must stay within their bounds as users who build with -march get them.
        set_target_properties(${name}_native PROPERTIES ORIENT_FP_CONTRACTION ON)
        gtest_discover_tests(${name}_native TEST_SUFFIX " (native)" DISCOVERY_TIMEOUT 120
            PROPERTIES TIMEOUT 600)
    endforeach()
endif()

# Built without AVX2 on x86-64, the batch angle conversions run kernels compiled for AVX2 when
# the processor has it (runtime dispatch, orient/batch/vector_target.hpp), and the tests above
# take that path on such a processor. The path of processors without AVX2 (the scalar
# conversions element by element on baseline x86-64, the SSE4.1 kernels on x86-64-v2) is tested
# by the same programs built with the dispatch off, <name>_no_dispatch (test names end in
# " (no dispatch)").
# scripts/test.sh builds them in its release stage only (ORIENT_TEST_NO_DISPATCH=OFF in the
# sanitizer stage, to keep CI inside its time: there the kernels' AVX2 forms run under the
# sanitizers, and the SSE code of orient/batch/matrix_elements.hpp is compiled either way).
option(ORIENT_TEST_NO_DISPATCH "Also build the batch tests with the runtime dispatch off" ON)
if(ORIENT_TEST_NO_DISPATCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    foreach(name batch_test batch_angles_test)
        add_executable(${name}_no_dispatch ${name}.cpp)
        target_link_libraries(${name}_no_dispatch PRIVATE orient_test_support)
        target_compile_definitions(${name}_no_dispatch PRIVATE ORIENT_BATCH_NO_RUNTIME_DISPATCH)
        orient_test_optimization(${name}_no_dispatch)
        target_precompile_headers(${name}_no_dispatch REUSE_FROM orient_test_pch)
        gtest_discover_tests(${name}_no_dispatch TEST_SUFFIX " (no dispatch)"
            DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
    endforeach()
endif()

# The batch nlerp's SIMD lanes (orient/batch/nlerp_lanes.hpp) are compiled for AVX targets
# without AVX-512 only, which neither the default build nor an AVX-512 machine's -march=native copies
# are: its test is built a second time for x86-64-v3 (AVX2 and FMA) where the compiler accepts
# that and this processor runs it (test names end in " (AVX2)").
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND EXISTS /proc/cpuinfo)
    include(CheckCXXCompilerFlag)
    check_cxx_compiler_flag(-march=x86-64-v3 ORIENT_COMPILER_HAS_MARCH_X86_64_V3)
    file(STRINGS /proc/cpuinfo ORIENT_CPU_FLAGS REGEX "^flags" LIMIT_COUNT 1)
    if(ORIENT_COMPILER_HAS_MARCH_X86_64_V3 AND ORIENT_CPU_FLAGS MATCHES " avx2 " AND
       ORIENT_CPU_FLAGS MATCHES " fma " AND ORIENT_CPU_FLAGS MATCHES " bmi2 ")
        add_executable(batch_nlerp_lanes_test_avx2 batch_nlerp_lanes_test.cpp)
        target_link_libraries(batch_nlerp_lanes_test_avx2 PRIVATE orient_test_support)
        target_compile_options(batch_nlerp_lanes_test_avx2 PRIVATE -march=x86-64-v3)
        orient_test_optimization(batch_nlerp_lanes_test_avx2)
        gtest_discover_tests(batch_nlerp_lanes_test_avx2 TEST_SUFFIX " (AVX2)"
            DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
    endif()
endif()

# The package works from another project: installed (find_package) and as a subdirectory.
add_test(NAME install_find_package
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_check -DMODE=find_package
            -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check.cmake)
add_test(NAME install_add_subdirectory
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subdir_check -DMODE=add_subdirectory
            -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check.cmake)
add_test(NAME install_pkg_config
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pkgconfig_check -DMODE=pkg_config
            -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check.cmake)
set_tests_properties(install_find_package install_add_subdirectory install_pkg_config
    PROPERTIES TIMEOUT 300)

# The batch headers compile free of warnings with optimisation under both compilers, whichever
# builds the tests: tests/compile/batch_instantiations.cpp compiled to an object (the optimiser's
# warnings need code generation; not linked) with -Werror at
# -O2, for baseline x86-64 and for x86-64-v3 (AVX2, FMA) where the target is x86-64. (clang
# reports, at -O2 and up only, loops it was asked to vectorise and could not; the sanitizer
# stage builds without optimisation and would not see it.)
# They do not depend on the build's own flags, so scripts/test.sh runs them in its release stage
# only (ORIENT_TEST_HEADER_WARNINGS=OFF in the sanitizer stage).
option(ORIENT_TEST_HEADER_WARNINGS "Test that the batch headers compile free of warnings" ON)
set(ORIENT_WARNING_FLAGS -std=c++20 -Wall -Wextra -Wpedantic -Werror -O2)
foreach(compiler g++ clang++)
    if(NOT ORIENT_TEST_HEADER_WARNINGS)
        break()
    endif()
    find_program(ORIENT_${compiler}_PATH ${compiler})
    if(NOT ORIENT_${compiler}_PATH)
        continue()
    endif()
    set(targets baseline)
    if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
        list(APPEND targets x86-64-v3)
    endif()
    foreach(target IN LISTS targets)
        set(march)
        if(NOT target STREQUAL "baseline")
            set(march -march=${target})
        endif()
        add_test(NAME batch_headers_warning_free_${compiler}_${target}
            COMMAND ${ORIENT_${compiler}_PATH} ${ORIENT_WARNING_FLAGS} ${march}
                    -I${PROJECT_SOURCE_DIR}/include -c
                    ${CMAKE_CURRENT_SOURCE_DIR}/compile/batch_instantiations.cpp
                    -o ${CMAKE_CURRENT_BINARY_DIR}/batch_instantiations_${compiler}_${target}.o)
    endforeach()
endforeach()

if(TARGET orient_cli)
    add_subdirectory(cli)
endif()
