# The `orient` command-line tool (docs/cli.md). The CMake target is orient_cli, because `orient`
# is the header-only library; the program it builds is named orient.
add_executable(orient_cli main.cpp conventions.cpp convert.cpp number_io.cpp output_target.cpp
    preset_rep.cpp rep.cpp)
# interpolate and animate (the scene file is JSON: nlohmann-json, Debian nlohmann-json3-dev).
find_package(nlohmann_json 3.2 REQUIRED CONFIG)
target_sources(orient_cli PRIVATE interpolate.cpp rep_io.cpp animate.cpp scene.cpp svg_plot.cpp
    html_viewer.cpp)
target_link_libraries(orient_cli PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(orient_cli PROPERTIES OUTPUT_NAME orient)
target_link_libraries(orient_cli PRIVATE orient::orient orient_project_flags CLI11::CLI11)
target_compile_definitions(orient_cli PRIVATE ORIENT_VERSION="${PROJECT_VERSION}")
# The --html viewer page (three.js bundled at build time; needs Node.js and npm, else left out).
include(${PROJECT_SOURCE_DIR}/cmake/Viewer.cmake)
# `cmake --install` puts the tool beside the headers (configure with -DORIENT_BUILD_CLI=OFF for
# headers only).
install(TARGETS orient_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
