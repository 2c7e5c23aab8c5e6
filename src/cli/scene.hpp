// src/cli/scene.hpp: a scene file (JSON, docs/scene.md) read into an orient::PathAnimation and
// the options of its output. Every field has a default; a bad field is reported by its JSON
// path ("orientation.keys[3].rotation: expected 4 numbers (quat: x y z w), found 3").
#pragma once

#include <orient/animation.hpp>
#include <orient/euler.hpp>

#include <optional>
#include <string>

namespace orient::cli {

/// What `orient animate` writes, as the scene's "output" object says (command-line options may
/// override it).
struct SceneOutput {
    double fps = 30;                    ///< samples per second of wall time, > 0
    std::optional<EulerSequence> euler; ///< Euler angles in the samples, if set
    bool degrees = false;               ///< Euler angles (and plotted angular speed) in degrees
    bool continuous_euler = false;      ///< Euler angles unwrapped (to_euler_nearest), not in
                                        ///< the canonical ranges
    char up_axis = 'y';                 ///< 'y' or 'z': which world axis is "up" in the plots
};

/// A loaded scene.
struct Scene {
    std::string name;                ///< "name", default: the file name without directories
    PathAnimation<double> animation; ///< position curve, timing, orientation, playback
    SceneOutput output;
};

/// Parses the JSON text of a scene. `file_name` names it in the default name. Throws
/// orient::invalid_input with "JSON.PATH: what is wrong" for a bad field, "JSON syntax error at
/// line L, column C: ..." for text that is not JSON, and "scene: ..." (or "path: ...",
/// "orientation.keys: ...") for what the library refuses as a whole (a curve of zero length at
/// constant speed...).
Scene parse_scene(const std::string& json_text, const std::string& file_name);

/// Reads and parses the scene file at `path`. Throws io_error when it cannot be read,
/// orient::invalid_input when it is larger than 16 MiB (memory stays bounded), and as
/// parse_scene.
Scene load_scene(const std::string& path);

} // namespace orient::cli
