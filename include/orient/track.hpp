// orient/track.hpp: rotation tracks over many keys at arbitrary key times: RotationTrack (step,
// linear, time-corrected SQUAD, C² cubic spline) and GltfRotationSampler (glTF 2.0 STEP, LINEAR,
// CUBICSPLINE). Both return TrackSample: rotation, world-frame angular velocity and acceleration.
#pragma once

#include "exp_map_jacobians.hpp"
#include "track/gltf.hpp"
#include "track/keys.hpp"
#include "track/rotation_track.hpp"
#include "track/spline.hpp"
#include "track/squad.hpp"
