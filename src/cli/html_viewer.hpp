// src/cli/html_viewer.hpp: the page of `orient animate --html`: one self-contained HTML file (the
// three.js viewer of web/viewer/, bundled at build time, no network at run time) with the
// scene's data inserted as JSON. docs/cli.md describes the page, web/viewer/README.md the build.
#pragma once

#include "number_io.hpp"
#include "scene.hpp"

#include <orient/animation.hpp>

#include <vector>

namespace orient::cli {

/// Whether this build has the viewer page (CMake option ORIENT_BUILD_VIEWER: Node.js and npm at
/// build time). Without it write_html_viewer must not be called: `--html` is a usage error.
bool html_viewer_available();

/// Writes the scene's data as one JSON object (the page's input; format "orient-viewer 1"):
/// - "samples": `poses` as given (the sampling of `--out`): wall times, positions (world, scene
///   length units), unit quaternions body → world `x y z w` with signs continuous, and |ω| (world
///   angular speed, rad per wall time unit);
/// - "path": the curve's points and the curve itself, 32 points per segment;
/// - "comparison": LERP (the raw blend, and its norm), SLERP and SQUAD through the scene's
///   orientation keys (the keyframed track's keys, hemisphere-aligned), or through a default key
///   set when the scene's orientation is derived from the path; each sampled at 48 times per key
///   interval, with its angular speed (LERP's is that of the normalised blend, nlerp);
/// - "euler_example": the lecture's halfway between (0, 0, 0) and (0, 180, 0) degrees, intrinsic
///   XYZ: the Euler angles interpolated linearly to (0, 180, 0) and to its alias (180, 0, 180) (the
///   same rotation), against the quaternion slerp between the two rotations, at 101 values of u.
/// Numbers are the shortest round-trip text, or `precision` significant digits (1 to 17). Every
/// '<', '>' and '&' of a string is written as a \u escape, so the JSON can sit inside a <script>
/// element. Precondition: at least 2 poses, all finite.
void write_viewer_data(OutputBuffer& out, const Scene& scene,
                       const std::vector<Pose<double>>& poses, int precision);

/// Writes the whole page: the template's head, write_viewer_data, the template's tail.
/// Precondition: html_viewer_available().
void write_html_viewer(OutputBuffer& out, const Scene& scene,
                       const std::vector<Pose<double>>& poses, int precision);

} // namespace orient::cli
