// fuzz/scene_fuzz.cpp: the scene loader of `orient animate` (src/cli/scene.hpp, docs/scene.md).
//
// Input: the bytes are the scene file's text. Properties:
// - parse_scene either refuses with orient::invalid_input and a message, or returns a scene;
//   any other exception escapes and aborts (a crash for libFuzzer);
// - a returned scene samples, at wall times across and beyond one play, to finite poses with
//   unit rotations, and its output options are in their documented ranges.
#include "fuzz_support.hpp"

#include "scene.hpp"

#include <orient/error.hpp>

#include <optional>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace orient;
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::optional<cli::Scene> loaded;
    try {
        loaded.emplace(cli::parse_scene(text, "fuzz/scene.json"));
    } catch (const invalid_input& e) {
        fuzz::check_message(e);
        return 0;
    }
    const cli::Scene& scene = *loaded;
    const cli::SceneOutput& out = scene.output;
    ORIENT_FUZZ_CHECK(out.fps >= 1e-6 && out.fps <= 1e6, "output.fps out of range");
    ORIENT_FUZZ_CHECK(out.up_axis == 'y' || out.up_axis == 'z', "output up axis");
    const PathAnimation<double>& animation = scene.animation;
    const double period = animation.period();
    ORIENT_FUZZ_CHECK(period > 0 && std::isfinite(period), "period not finite and > 0");
    for (const double f : {-0.5, 0.0, 0.125, 0.3, 0.5, 0.77, 1.0, 1.5, 3.25}) {
        const Pose<double> pose = animation.sample(f * period);
        ORIENT_FUZZ_CHECK(fuzz::is_unit_within(pose.rotation, 64.0), "pose rotation not unit");
        ORIENT_FUZZ_CHECK(is_finite(pose.position), "pose position not finite");
        ORIENT_FUZZ_CHECK(is_finite(pose.velocity), "pose velocity not finite");
        ORIENT_FUZZ_CHECK(is_finite(pose.angular_velocity), "pose angular velocity not finite");
        ORIENT_FUZZ_CHECK(std::isfinite(pose.clip_time) &&
                              pose.clip_time >= animation.clip_start() &&
                              pose.clip_time <= animation.clip_end(),
                          "clip time outside the clip");
    }
    return 0;
}
