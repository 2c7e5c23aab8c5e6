# cmake/Viewer.cmake: the browser viewer of `orient animate --html` (web/viewer/), included from
# src/cli/CMakeLists.txt after orient_cli is defined.
#
# ORIENT_BUILD_VIEWER (default: ON when Node.js and npm are found, else OFF with a message). When
# ON, the build
#   1. copies web/viewer/package.json and package-lock.json into BUILD/src/cli/viewer/ and runs
#      `npm ci` there (three.js and esbuild from the npm registry, or npm's cache: the only
#      network the build uses; node_modules never goes into the source tree),
#   2. runs web/viewer/build.mjs: bundles three.js and the viewer into one HTML template and
#      generates viewer_template.cpp (two byte arrays, viewer_template.hpp),
#   3. compiles that into orient_cli with ORIENT_HAVE_VIEWER defined.
# When OFF, `orient animate --html` is a usage error (status 2) that says the build had no viewer.
# Nothing else needs Node.js: the library, the CLI and the tests build without it.

find_program(ORIENT_NODE_EXECUTABLE NAMES node nodejs DOC "Node.js, for the --html viewer")
find_program(ORIENT_NPM_EXECUTABLE NAMES npm DOC "npm, for the --html viewer")
if(ORIENT_NODE_EXECUTABLE AND ORIENT_NPM_EXECUTABLE)
    set(orient_viewer_default ON)
else()
    set(orient_viewer_default OFF)
    message(STATUS "orient: Node.js or npm not found: building the CLI without the --html viewer "
                   "(ORIENT_BUILD_VIEWER=OFF; install Debian nodejs and npm to have it)")
endif()
option(ORIENT_BUILD_VIEWER "Build the browser viewer of orient animate --html (needs Node.js and npm)"
       ${orient_viewer_default})

if(ORIENT_BUILD_VIEWER)
    if(NOT ORIENT_NODE_EXECUTABLE OR NOT ORIENT_NPM_EXECUTABLE)
        message(FATAL_ERROR "ORIENT_BUILD_VIEWER is ON but Node.js (${ORIENT_NODE_EXECUTABLE}) or npm "
                            "(${ORIENT_NPM_EXECUTABLE}) was not found")
    endif()
    set(orient_viewer_source ${PROJECT_SOURCE_DIR}/web/viewer)
    set(orient_viewer_build ${CMAKE_CURRENT_BINARY_DIR}/viewer)
    file(MAKE_DIRECTORY ${orient_viewer_build})
    # npm ci: --ignore-scripts (esbuild's binary comes as the npm package @esbuild/<platform>, no
    # install script needed), --prefer-offline (npm's cache first), no audit or funding requests.
    add_custom_command(
        OUTPUT ${orient_viewer_build}/npm-ci.stamp
        COMMAND ${CMAKE_COMMAND} -E copy ${orient_viewer_source}/package.json
                ${orient_viewer_source}/package-lock.json ${orient_viewer_build}
        COMMAND ${ORIENT_NPM_EXECUTABLE} ci --ignore-scripts --prefer-offline --no-audit --no-fund
                --loglevel=error
        COMMAND ${CMAKE_COMMAND} -E touch ${orient_viewer_build}/npm-ci.stamp
        DEPENDS ${orient_viewer_source}/package.json ${orient_viewer_source}/package-lock.json
        WORKING_DIRECTORY ${orient_viewer_build}
        COMMENT "npm ci for the --html viewer (three.js, esbuild)"
        VERBATIM)
    add_custom_command(
        OUTPUT ${orient_viewer_build}/viewer_template.cpp
               ${orient_viewer_build}/orient-viewer-template.html
        COMMAND ${ORIENT_NODE_EXECUTABLE} ${orient_viewer_source}/build.mjs
                --modules ${orient_viewer_build}/node_modules
                --out-html ${orient_viewer_build}/orient-viewer-template.html
                --out-cpp ${orient_viewer_build}/viewer_template.cpp
        DEPENDS ${orient_viewer_build}/npm-ci.stamp ${orient_viewer_source}/build.mjs
                ${orient_viewer_source}/src/viewer.js ${orient_viewer_source}/src/viewer.css
                ${orient_viewer_source}/src/viewer.html
        COMMENT "Bundling the --html viewer into one HTML template"
        VERBATIM)
    target_sources(orient_cli PRIVATE ${orient_viewer_build}/viewer_template.cpp)
    target_include_directories(orient_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(orient_cli PRIVATE ORIENT_HAVE_VIEWER=1)
    message(STATUS "orient: building the --html viewer (Node.js ${ORIENT_NODE_EXECUTABLE})")
endif()
