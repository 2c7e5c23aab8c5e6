cmake_minimum_required(VERSION 3.25)
project(orient VERSION 0.1.0 DESCRIPTION "3D orientation: every representation, every conversion"
        HOMEPAGE_URL "https://orient.invalid" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ORIENT_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(ORIENT_BUILD_TESTS "Build orient's tests" ${ORIENT_TOP_LEVEL})
option(ORIENT_BUILD_EXAMPLES "Build orient's examples" ${ORIENT_TOP_LEVEL})
option(ORIENT_BUILD_CLI "Build the orient command-line tool (needs CLI11)" ${ORIENT_TOP_LEVEL})
option(ORIENT_BUILD_BENCH "Build the benchmark and accuracy programs" OFF)
option(ORIENT_BUILD_FUZZ "Build the libFuzzer targets and their CTest smoke runs (needs clang++)" OFF)
option(ORIENT_WERROR "Treat warnings as errors in orient's own programs" OFF)
set(ORIENT_SANITIZE "" CACHE STRING "Sanitizers for orient's own programs, e.g. address,undefined")

# The library: header-only, C++20, no dependencies.
add_library(orient INTERFACE)
add_library(orient::orient ALIAS orient)
target_include_directories(orient INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(orient INTERFACE cxx_std_20)

# Flags for orient's own programs (tests, examples, benchmarks), never imposed on users.
add_library(orient_project_flags INTERFACE)
target_compile_options(orient_project_flags INTERFACE -Wall -Wextra -Wpedantic
    $<$<BOOL:${ORIENT_WERROR}>:-Werror>)
# No floating-point contraction (ISO C++'s rule; GCC's GNU modes fuse a*b + c into an FMA where
# the target has one, e.g. with -march=native): orient's exact results (key hits, the same bits
# along two paths, continuity at keys in float) assume each operation rounds on its own; README
# "Floating-point contraction". A program that sets the target property ORIENT_FP_CONTRACTION
# to ON keeps the compiler's default (tests/CMakeLists.txt: the -march=native test copies).
target_compile_options(orient_project_flags INTERFACE
    "$<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<NOT:$<BOOL:$<TARGET_PROPERTY:ORIENT_FP_CONTRACTION>>>>:-ffp-contract=off>")
if(ORIENT_SANITIZE)
    target_compile_options(orient_project_flags INTERFACE -fsanitize=${ORIENT_SANITIZE}
        -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(orient_project_flags INTERFACE -fsanitize=${ORIENT_SANITIZE})
endif()

if(ORIENT_BUILD_CLI)
    find_package(CLI11 2.1 REQUIRED CONFIG)
    add_subdirectory(src/cli)
endif()
if(ORIENT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
    if(TARGET orient_cli)
        add_subdirectory(tests/browser) # the --html page in headless Chromium
    endif()
endif()
if(ORIENT_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(ORIENT_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(ORIENT_BUILD_FUZZ)
    enable_testing()
    add_subdirectory(fuzz)
endif()

# Installation: headers, CMake package (find_package(orient CONFIG)), pkg-config file.
install(DIRECTORY include/orient DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS orient EXPORT orientTargets)
install(EXPORT orientTargets NAMESPACE orient:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)
configure_package_config_file(cmake/orientConfig.cmake.in
    ${PROJECT_BINARY_DIR}/orientConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/orientConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/orientConfig.cmake ${PROJECT_BINARY_DIR}/orientConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/orient)
configure_file(cmake/orient.pc.in ${PROJECT_BINARY_DIR}/orient.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/orient.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
