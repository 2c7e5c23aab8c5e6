# The command-line tool's test: runs the built `orient` program (its path is compiled in).
add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE orient_test_support)
target_include_directories(cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(cli_test PRIVATE ORIENT_CLI_PATH="$<TARGET_FILE:orient_cli>"
    ORIENT_CLI_VERSION="${PROJECT_VERSION}")
add_dependencies(cli_test orient_cli)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# `orient interpolate` and `orient animate`, each against the library computed in the test
# (the animate test reads the example scenes' numbers with nlohmann-json).
foreach(name interpolate_cli_test animate_cli_test)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE orient_test_support)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE ORIENT_CLI_PATH="$<TARGET_FILE:orient_cli>"
        ORIENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} orient_cli)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endforeach()
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
target_link_libraries(animate_cli_test PRIVATE nlohmann_json::nlohmann_json)
# Whether `orient animate --html` has its viewer page in this build (cmake/Viewer.cmake).
target_compile_definitions(animate_cli_test PRIVATE
    ORIENT_CLI_HAS_VIEWER=$<BOOL:${ORIENT_BUILD_VIEWER}>)

# The presets as REPs, --from-frame / --to-frame, and `orient conventions` (the same program).
add_executable(presets_cli_test presets_cli_test.cpp)
target_link_libraries(presets_cli_test PRIVATE orient_test_support)
target_include_directories(presets_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(presets_cli_test PRIVATE ORIENT_CLI_PATH="$<TARGET_FILE:orient_cli>")
add_dependencies(presets_cli_test orient_cli)
gtest_discover_tests(presets_cli_test DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# The tool under abuse: hostile input of every kind (tests/data/abuse/ holds the small files; the
# big ones are made at run time in this build directory).
add_executable(abuse_cli_test abuse_cli_test.cpp)
target_link_libraries(abuse_cli_test PRIVATE orient_test_support)
target_include_directories(abuse_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(abuse_cli_test PRIVATE ORIENT_CLI_PATH="$<TARGET_FILE:orient_cli>"
    ORIENT_ABUSE_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/abuse"
    ORIENT_ABUSE_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(abuse_cli_test orient_cli)
gtest_discover_tests(abuse_cli_test DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

# Inputs the fuzz targets found in the tool's text input (fuzz/): LineReader and the number
# parser, compiled in directly.
add_executable(fuzz_regressions_cli_test fuzz_regressions_cli_test.cpp
    ${PROJECT_SOURCE_DIR}/src/cli/number_io.cpp)
target_link_libraries(fuzz_regressions_cli_test PRIVATE orient_test_support)
target_include_directories(fuzz_regressions_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
gtest_discover_tests(fuzz_regressions_cli_test DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)

foreach(name cli_test interpolate_cli_test animate_cli_test presets_cli_test abuse_cli_test
        fuzz_regressions_cli_test)
    orient_test_optimization(${name}) # tests/CMakeLists.txt: CI's release stage passes -O2
endforeach()
