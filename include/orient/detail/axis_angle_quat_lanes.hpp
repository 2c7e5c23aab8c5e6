// orient/detail/axis_angle_quat_lanes.hpp: to_quat(AxisAngle<float>)'s last step in one SSE
// register: the same numbers as detail::axis_angle_quat_scalar (orient/convert/axis_angle.hpp),
// bit for bit.
//
// Given s = sin(θ/2) and c = cos(θ/2), the quaternion is (axis·(s·sign c), |c|). The axis and the
// angle are one 16-byte load (x, y, z, θ), multiplied by s with c's sign bit xor-ed into it (±s:
// the scalar form's s·copysign(1, c), exactly), and |c| (c with its own sign bit xor-ed away)
// moved into the last lane by two shuffles. The scalar form's three multiplications and the
// packing of four floats into the result took longer than glibc's sincosf leaves room for (GCC
// loaded the axis before the call and kept it on the stack across it): in the benchmark's loop
// (65536 rotations, -march=native) 6.18 → 5.55 ns per element, glm's angleAxis 5.61, Eigen's
// 5.93. In double the scalar form measured as fast as glm's and Eigen's and is kept.
// SSE (part of every x86-64 target): float only; axis_angle_quat_lanes_available<T> is false for
// other types and targets (the scalar form runs).
#pragma once

#include "../axis_angle.hpp"
#include "../quaternion.hpp"

#include <cstddef>
#include <type_traits>

#if defined(__SSE__) || defined(_M_X64)
#include <xmmintrin.h>
#define ORIENT_AXIS_ANGLE_QUAT_LANES 1
#else
#define ORIENT_AXIS_ANGLE_QUAT_LANES 0
#endif

namespace orient::detail {

/// Whether axis_angle_quat_lanes<T> exists for T on this target.
template<class T>
inline constexpr bool axis_angle_quat_lanes_available =
    ORIENT_AXIS_ANGLE_QUAT_LANES != 0 && std::is_same_v<T, float>;

/// Declared for every type so that to_quat(AxisAngle) names it in a discarded `if constexpr`
/// branch; only the float overload below exists (where axis_angle_quat_lanes_available).
template<Scalar T>
Quat<T> axis_angle_quat_lanes(const AxisAngle<T>& aa, const T& s, const T& c);

#if ORIENT_AXIS_ANGLE_QUAT_LANES
// The load takes (axis.x, axis.y, axis.z, angle) as four consecutive floats from &aa.axis.x.
static_assert(sizeof(AxisAngle<float>) == 4 * sizeof(float) &&
              std::is_standard_layout_v<AxisAngle<float>> &&
              offsetof(AxisAngle<float>, angle) == 3 * sizeof(float));

/// (aa.axis·(s·sign c), |c|) for s = sin(aa.angle/2), c = cos(aa.angle/2) (see the file comment).
inline Quat<float> axis_angle_quat_lanes(const AxisAngle<float>& aa, const float& s,
                                         const float& c) {
    const __m128 v = _mm_loadu_ps(&aa.axis.x); // (x, y, z, θ)
    const __m128 vc = _mm_set1_ps(c);
    const __m128 sign = _mm_and_ps(vc, _mm_set1_ps(-0.0f));
    const __m128 scaled = _mm_mul_ps(v, _mm_xor_ps(_mm_set1_ps(s), sign)); // (x, y, z, θ)·(±s)
    const __m128 w = _mm_xor_ps(vc, sign);                                 // |c|
    // (scaled x, scaled y) then (scaled z, |c|): the high half of unpackhi(scaled, w).
    Quat<float> q;
    _mm_storeu_ps(&q.x, _mm_movelh_ps(scaled, _mm_unpackhi_ps(scaled, w)));
    return q;
}
#endif

} // namespace orient::detail

#undef ORIENT_AXIS_ANGLE_QUAT_LANES
