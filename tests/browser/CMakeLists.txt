# tests/browser: the page of `orient animate --html` in a real browser (headless Chromium, Debian
# `chromium`), driven by playwright-core (npm, tests/browser/package-lock.json, installed into the
# build directory by `npm ci`: the target orient_browser_test_deps, part of `all`).
#
# CTest test viewer_browser: writes the page of examples/scenes/drone_keys.json (keyframed, y
# up) and z_up_scene.json (derived from the path, z up), loads each from file:// with no
# network, asserts no console error, plays it, compares screenshots (not blank; the object
# moves; the scene's up axis points up the screen), renders the comparison views. Skipped
# (with a message saying why) when Chromium is not installed, or when this build has no viewer.
# Chromium: ORIENT_CHROMIUM (default /usr/bin/chromium).
set(ORIENT_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium for the viewer's browser test")

if(NOT ORIENT_BUILD_VIEWER)
    add_test(NAME viewer_browser COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: this build has no --html viewer (ORIENT_BUILD_VIEWER=OFF: Node.js and npm were not found)")
    set_tests_properties(viewer_browser PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
    return()
endif()

set(orient_browser_test_build ${CMAKE_CURRENT_BINARY_DIR})
add_custom_command(
    OUTPUT ${orient_browser_test_build}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
            ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${orient_browser_test_build}
    COMMAND ${ORIENT_NPM_EXECUTABLE} ci --ignore-scripts --prefer-offline --no-audit --no-fund
            --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${orient_browser_test_build}/npm-ci.stamp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    WORKING_DIRECTORY ${orient_browser_test_build}
    COMMENT "npm ci for the viewer's browser test (playwright-core)"
    VERBATIM)
add_custom_target(orient_browser_test_deps ALL DEPENDS ${orient_browser_test_build}/npm-ci.stamp)

add_test(NAME viewer_browser
    COMMAND ${ORIENT_NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs
            --orient $<TARGET_FILE:orient_cli>
            --modules ${orient_browser_test_build}/node_modules
            --chromium ${ORIENT_CHROMIUM}
            --scenes ${PROJECT_SOURCE_DIR}/examples/scenes/drone_keys.json,${CMAKE_CURRENT_SOURCE_DIR}/z_up_scene.json
            --work ${orient_browser_test_build}/work
            --screenshot ${PROJECT_BINARY_DIR}/viewer-screenshot.png)
# 77: Chromium is not installed (the test says so).
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
