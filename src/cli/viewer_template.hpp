// src/cli/viewer_template.hpp: the HTML template of the viewer page (`orient animate --html`),
// split where the scene's JSON goes. With the viewer (CMake ORIENT_BUILD_VIEWER) its definition
// is generated at build time by web/viewer/build.mjs: the page with three.js and the viewer's
// script and style inlined, as two byte arrays. Without it, both parts are empty.
#pragma once

#include <string_view>

namespace orient::cli::viewer_template {

/// The page before and after the scene data (a JSON object inside a <script> element).
struct Parts {
    std::string_view head, tail;
};

Parts parts();

} // namespace orient::cli::viewer_template
