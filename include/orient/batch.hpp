// orient/batch.hpp: the batch API: the core's operations over arrays, spans in and spans out.
//
// Layouts: `std::span` of orient's own types (array of structures) or the structure-of-arrays
// views QuatSoA, Vec3SoA, Mat3SoA, EulerAnglesSoA (orient/batch/soa.hpp, batch/euler.hpp).
// Every call takes a trailing execution policy, `batch::parallel(n)` for n threads
// (orient/batch/loop.hpp). Each file states how its results compare with the scalar functions'
// (bit for bit where the formula is the same, else within a few ε).
//   multiply     (batch/product.hpp)            rotate        (batch/rotate.hpp)
//   normalize    (batch/normalize.hpp)          to_mat3 / to_quat (batch/quaternion_matrix.hpp)
//   to_quat / to_axis_angle / to_rotation_vector (batch/axis_angle.hpp)
//   to_euler / to_quat with a run-time sequence  (batch/euler.hpp)
//   every other pair (matrices 3×3 and 4×4, axis-angle, rotation vectors, Euler of any sequence
//   to any), through the quaternion in blocks (batch/convert.hpp)
//   nlerp / slerp / slerp_fast (batch/interpolate.hpp)
//   sample: a RotationTrack at many times (batch/track.hpp), a PathAnimation at many times
//           (batch/path.hpp)
#pragma once

#include "batch/axis_angle.hpp"
#include "batch/convert.hpp"
#include "batch/euler.hpp"
#include "batch/interpolate.hpp"
#include "batch/loop.hpp"
#include "batch/normalize.hpp"
#include "batch/path.hpp"
#include "batch/product.hpp"
#include "batch/quaternion_matrix.hpp"
#include "batch/rotate.hpp"
#include "batch/soa.hpp"
#include "batch/track.hpp"
