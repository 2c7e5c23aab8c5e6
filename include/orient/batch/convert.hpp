// orient/batch/convert.hpp: the array conversions between every other pair of representations
// (3×3 and 4×4 matrices, axis-angle, rotation vectors, Euler angles of any sequence), through the
// unit quaternion as the scalar conversions go (orient/convert.hpp).
//
// Each call converts its arrays in blocks of detail::angle_block (256) elements: the block's
// quaternions, in an array on the stack (in L1), from the batch to_quat of the source, then the
// batch conversion from the quaternion to the target (orient/batch/quaternion_matrix.hpp,
// axis_angle.hpp, euler.hpp), so no array of n quaternions is allocated. Element i is, as a
// rotation, within a few ε of the scalar to_X(in[i]) (each leg is within its kernel's bound of
// the scalar leg: tests/batch_convert_test.cpp asserts 24 ε), and it has the scalar's gimbal-lock
// flag but within rounding of the lock threshold (batch::to_euler's decision). Component by
// component it is as close where the target is well conditioned; Euler angles near gimbal lock and
// the axis of a tiny angle are not (a few ε of rotation move them far, in any implementation).
// Conventions are the scalar conversions': unit axes, angles in radians, axis-angle angle in [0,
// π], |rotation vector| ≤ π, matrices acting on column vectors, a 4×4 with zero translation (from a
// 4×4, its upper-left 3×3; the translation is ignored), Euler angles in the letters' order of their
// sequence. Preconditions and errors as the legs': valid rotations in (orthonormal matrices, unit
// axes; any finite rotation vector and Euler angles); an Euler sequence of fewer than three axes,
// or arrays of different lengths, throw invalid_input naming the call. Outputs must not overlap the
// inputs, except Euler angles to Euler angles exactly in place (the output the very array, or
// arrays, of the input: each block is read whole before it is written). Threads: `policy` splits
// the elements (at least costly_elements_per_thread per thread). Layouts: arrays of orient's types
// for every pair; structures of arrays (Mat3SoA, EulerAnglesSoA) for matrix → Euler, Euler → matrix
// and Euler → Euler, the pairs of representations that have them besides the quaternion's own
// (batch/quaternion_matrix.hpp, euler.hpp).
#pragma once

#include "axis_angle.hpp"
#include "euler.hpp"
#include "loop.hpp"
#include "quaternion_matrix.hpp"
#include "soa.hpp"

#include <algorithm>
#include <array>
#include <span>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// out = from_q(to_q(in)) block by block, through a block of quaternions on the stack (file
/// comment): to_q(span<const In>, span<Quat<T>>) and from_q(span<const Quat<T>>, span<Out>) are
/// single-threaded batch calls on one block.
template<Scalar T, class In, class Out, class ToQuat, class FromQuat>
inline void through_quaternion(std::string_view call, std::span<const In> in, std::span<Out> out,
                               const parallel& policy, const ToQuat& to_q, const FromQuat& from_q) {
    check_sizes(call, in.size(), out.size());
    const In* pi = in.data();
    Out* po = out.data();
    run(
        policy, in.size(),
        [&](std::size_t begin, std::size_t end) {
            constexpr std::size_t B = angle_block;
            alignas(64) std::array<Quat<T>, B> q;
            for (std::size_t b = begin; b < end; b += B) {
                const std::size_t m = std::min(B, end - b);
                const std::span<Quat<T>> block(q.data(), m);
                to_q(std::span<const In>(pi + b, m), block);
                from_q(std::span<const Quat<T>>(block), std::span<Out>(po + b, m));
            }
        },
        costly_elements_per_thread);
}

/// The quaternions of one block of 4×4 matrices: their upper-left 3×3 blocks through the batch
/// to_quat (at most angle_block elements).
template<Scalar T>
inline void quats_of_mat4(std::span<const Mat4<T>> m, std::span<Quat<T>> q) {
    std::array<Mat3<T>, angle_block> linear;
    for (std::size_t e = 0; e < m.size(); ++e)
        linear[e] = m[e].linear();
    batch::to_quat<T>(std::span<const Mat3<T>>(linear.data(), m.size()), q);
}

/// The 4×4 matrices (zero translation) of one block of quaternions (at most angle_block).
template<Scalar T>
inline void mat4s_of_quats(std::span<const Quat<T>> q, std::span<Mat4<T>> m) {
    std::array<Mat3<T>, angle_block> linear;
    batch::to_mat3<T>(q, std::span<Mat3<T>>(linear.data(), q.size()));
    for (std::size_t e = 0; e < q.size(); ++e)
        m[e] = Mat4<T>::from_linear(linear[e]);
}

/// One leg from an array of representations to its quaternions (the batch to_quat).
template<Scalar T>
inline auto to_quats() {
    return [](auto in, std::span<Quat<T>> q) {
        using In = typename decltype(in)::value_type;
        if constexpr (std::is_same_v<In, Mat4<T>>)
            quats_of_mat4<T>(in, q);
        else
            batch::to_quat<T>(in, q);
    };
}

/// The leg from Euler angles of sequence s to quaternions.
template<Scalar T>
inline auto euler_to_quats(const EulerSequence& s) {
    return [&s](std::span<const std::array<T, 3>> in, std::span<Quat<T>> q) {
        batch::to_quat<T>(in, s, q);
    };
}

/// The legs from quaternions to each target.
template<Scalar T>
inline auto quats_to_mat3() {
    return [](std::span<const Quat<T>> q, std::span<Mat3<T>> out) { batch::to_mat3<T>(q, out); };
}
template<Scalar T>
inline auto quats_to_mat4() {
    return [](std::span<const Quat<T>> q, std::span<Mat4<T>> out) { mat4s_of_quats<T>(q, out); };
}
template<Scalar T>
inline auto quats_to_axis_angle() {
    return [](std::span<const Quat<T>> q, std::span<AxisAngle<T>> out) {
        batch::to_axis_angle<T>(q, out);
    };
}
template<Scalar T>
inline auto quats_to_rotation_vector() {
    return [](std::span<const Quat<T>> q, std::span<RotationVector<T>> out) {
        batch::to_rotation_vector<T>(q, out);
    };
}
/// The leg from quaternions to Euler angles of sequence s, with the locks of the whole call's
/// `locked` (empty: none) from element `offset(out)` on.
template<Scalar T>
inline auto quats_to_euler(const EulerSequence& s, std::span<std::array<T, 3>> all_out,
                           std::span<bool> locked, T lock_tolerance) {
    return [&s, all_out, locked, lock_tolerance](std::span<const Quat<T>> q,
                                                 std::span<std::array<T, 3>> out) {
        const std::size_t offset = static_cast<std::size_t>(out.data() - all_out.data());
        batch::to_euler<T>(q, s, out,
                           locked.empty() ? std::span<bool>() : locked.subspan(offset, q.size()),
                           lock_tolerance);
    };
}

/// Elements [b, b + m) of a structure-of-arrays view.
template<class T>
inline Mat3SoA<T> part_of(const Mat3SoA<T>& v, std::size_t b, std::size_t m) {
    std::array<std::span<T>, 9> s;
    for (std::size_t k = 0; k < 9; ++k)
        s[k] = v.m[k].subspan(b, m);
    return Mat3SoA<T>(s);
}
template<class T>
inline EulerAnglesSoA<T> part_of(const EulerAnglesSoA<T>& v, std::size_t b, std::size_t m) {
    return EulerAnglesSoA<T>(v.first.subspan(b, m), v.second.subspan(b, m), v.third.subspan(b, m));
}

/// through_quaternion for structures of arrays: to_q(b, m, q) fills the quaternion block q
/// (QuatSoA<T>, four component arrays on the stack) from source elements [b, b + m), then
/// from_q(b, m, q) writes target elements [b, b + m) from it.
template<Scalar T, class ToQuat, class FromQuat>
inline void through_quaternion_soa(std::string_view call, std::size_t n, std::size_t n_out,
                                   const parallel& policy, const ToQuat& to_q,
                                   const FromQuat& from_q) {
    check_sizes(call, n, n_out);
    run(
        policy, n,
        [&](std::size_t begin, std::size_t end) {
            constexpr std::size_t B = angle_block;
            alignas(64) std::array<T, B> x, y, z, w;
            for (std::size_t b = begin; b < end; b += B) {
                const std::size_t m = std::min(B, end - b);
                const QuatSoA<T> q(std::span<T>(x.data(), m), std::span<T>(y.data(), m),
                                   std::span<T>(z.data(), m), std::span<T>(w.data(), m));
                to_q(b, m, q);
                from_q(b, m, QuatSoA<const T>(q));
            }
        },
        costly_elements_per_thread);
}

/// Checks the lengths and the sequences of a call to Euler angles (before any block runs).
inline void check_euler_call(std::string_view call, std::size_t n, std::size_t out,
                             std::size_t locked, const EulerSequence& s) {
    check_three_axis(call, s);
    check_sizes(call, n, out);
    if (locked != 0) check_sizes(call, n, locked);
}

} // namespace detail

// ---- to_quat ------------------------------------------------------------------------------------

/// out[i] = to_quat(m[i]) of 4×4 matrices (their upper-left 3×3; the translation is ignored), as
/// batch::to_quat of the 3×3 blocks.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const Mat4<T>>> m, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_quat", m.size(), out.size());
    const Mat4<T>* pm = m.data();
    Quat<T>* po = out.data();
    detail::run(
        policy, m.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t b = begin; b < end; b += detail::angle_block) {
                const std::size_t n = std::min(detail::angle_block, end - b);
                detail::quats_of_mat4<T>(std::span<const Mat4<T>>(pm + b, n),
                                         std::span<Quat<T>>(po + b, n));
            }
        },
        detail::costly_elements_per_thread);
}

// ---- to_mat3 ------------------------------------------------------------------------------------

/// out[i] = to_mat3(m[i]): the upper-left 3×3 of each 4×4 (exactly; the translation dropped).
template<Scalar T>
inline void to_mat3(std::type_identity_t<std::span<const Mat4<T>>> m, std::span<Mat3<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_mat3", m.size(), out.size());
    const Mat4<T>* pm = m.data();
    Mat3<T>* po = out.data();
    detail::run(policy, m.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            po[i] = pm[i].linear();
    });
}

/// out[i] = to_mat3(aa[i]), through the quaternion (file comment). Precondition: unit axes.
template<Scalar T>
inline void to_mat3(std::type_identity_t<std::span<const AxisAngle<T>>> aa, std::span<Mat3<T>> out,
                    const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_mat3", aa, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_mat3<T>());
}

/// out[i] = to_mat3(rv[i]), through the quaternion (file comment). Any finite vector.
template<Scalar T>
inline void to_mat3(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                    std::span<Mat3<T>> out, const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_mat3", rv, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_mat3<T>());
}

/// out[i] = to_mat3(EulerAngles(s, angles[i])), through the quaternion (file comment). Throws
/// invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_mat3(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                    const EulerSequence& s, std::span<Mat3<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_three_axis("to_mat3", s);
    detail::through_quaternion<T>("to_mat3", angles, out, policy, detail::euler_to_quats<T>(s),
                                  detail::quats_to_mat3<T>());
}

// ---- to_mat4 ------------------------------------------------------------------------------------

/// out[i] = to_mat4(q[i]): the rotation matrix with zero translation (batch::to_mat3's values in
/// the upper-left 3×3). Precondition as to_mat3's: q[i] finite and non-zero.
template<Scalar T>
inline void to_mat4(std::type_identity_t<std::span<const Quat<T>>> q, std::span<Mat4<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_mat4", q.size(), out.size());
    const Quat<T>* pq = q.data();
    Mat4<T>* po = out.data();
    detail::run(
        policy, q.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t b = begin; b < end; b += detail::angle_block) {
                const std::size_t n = std::min(detail::angle_block, end - b);
                detail::mat4s_of_quats<T>(std::span<const Quat<T>>(pq + b, n),
                                          std::span<Mat4<T>>(po + b, n));
            }
        },
        detail::costly_elements_per_thread);
}

/// out[i] = to_mat4(m[i]): each 3×3 with zero translation (exactly).
template<Scalar T>
inline void to_mat4(std::type_identity_t<std::span<const Mat3<T>>> m, std::span<Mat4<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_sizes("to_mat4", m.size(), out.size());
    const Mat3<T>* pm = m.data();
    Mat4<T>* po = out.data();
    detail::run(policy, m.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            po[i] = Mat4<T>::from_linear(pm[i]);
    });
}

/// out[i] = to_mat4(aa[i]), through the quaternion (file comment). Precondition: unit axes.
template<Scalar T>
inline void to_mat4(std::type_identity_t<std::span<const AxisAngle<T>>> aa, std::span<Mat4<T>> out,
                    const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_mat4", aa, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_mat4<T>());
}

/// out[i] = to_mat4(rv[i]), through the quaternion (file comment). Any finite vector.
template<Scalar T>
inline void to_mat4(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                    std::span<Mat4<T>> out, const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_mat4", rv, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_mat4<T>());
}

/// out[i] = to_mat4(EulerAngles(s, angles[i])), through the quaternion (file comment). Throws
/// invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_mat4(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                    const EulerSequence& s, std::span<Mat4<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_three_axis("to_mat4", s);
    detail::through_quaternion<T>("to_mat4", angles, out, policy, detail::euler_to_quats<T>(s),
                                  detail::quats_to_mat4<T>());
}

// ---- to_axis_angle ------------------------------------------------------------------------------

/// out[i] = to_axis_angle(m[i]) (unit axis, angle in [0, π]), through the quaternion (file
/// comment). Precondition: orthonormal matrices.
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const Mat3<T>>> m,
                          std::span<AxisAngle<T>> out, const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_axis_angle", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_axis_angle<T>());
}

/// The same from 4×4 matrices (their upper-left 3×3).
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const Mat4<T>>> m,
                          std::span<AxisAngle<T>> out, const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_axis_angle", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_axis_angle<T>());
}

/// out[i] = to_axis_angle(rv[i]), through the quaternion (file comment). Any finite vector.
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                          std::span<AxisAngle<T>> out, const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_axis_angle", rv, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_axis_angle<T>());
}

/// out[i] = to_axis_angle(EulerAngles(s, angles[i])), through the quaternion (file comment).
/// Throws invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                          const EulerSequence& s, std::span<AxisAngle<T>> out,
                          const parallel& policy = parallel()) {
    detail::check_three_axis("to_axis_angle", s);
    detail::through_quaternion<T>("to_axis_angle", angles, out, policy,
                                  detail::euler_to_quats<T>(s), detail::quats_to_axis_angle<T>());
}

// ---- to_rotation_vector -------------------------------------------------------------------------

/// out[i] = to_rotation_vector(m[i]) (|v| ≤ π), through the quaternion (file comment).
/// Precondition: orthonormal matrices.
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const Mat3<T>>> m,
                               std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_rotation_vector", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_rotation_vector<T>());
}

/// The same from 4×4 matrices (their upper-left 3×3).
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const Mat4<T>>> m,
                               std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_rotation_vector", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_rotation_vector<T>());
}

/// out[i] = to_rotation_vector(aa[i]), through the quaternion (file comment). Precondition:
/// unit axes.
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const AxisAngle<T>>> aa,
                               std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    detail::through_quaternion<T>("to_rotation_vector", aa, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_rotation_vector<T>());
}

/// out[i] = to_rotation_vector(EulerAngles(s, angles[i])), through the quaternion (file
/// comment). Throws invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                               const EulerSequence& s, std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    detail::check_three_axis("to_rotation_vector", s);
    detail::through_quaternion<T>("to_rotation_vector", angles, out, policy,
                                  detail::euler_to_quats<T>(s),
                                  detail::quats_to_rotation_vector<T>());
}

// ---- to_euler -----------------------------------------------------------------------------------

/// out[i] = to_euler(m[i], s, lock_tolerance).angles and locked[i] (when `locked` is not empty)
/// its gimbal_lock flag, through the quaternion (file comment; the lock decided as batch::to_euler
/// of the quaternion decides it). Precondition: orthonormal matrices. Throws invalid_input for a
/// sequence of fewer than three axes or arrays of different lengths.
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const Mat3<T>>> m, const EulerSequence& s,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_euler_call("to_euler", m.size(), out.size(), locked.size(), s);
    detail::through_quaternion<T>("to_euler", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_euler<T>(s, out, locked, lock_tolerance));
}

/// The same from 4×4 matrices (their upper-left 3×3).
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const Mat4<T>>> m, const EulerSequence& s,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_euler_call("to_euler", m.size(), out.size(), locked.size(), s);
    detail::through_quaternion<T>("to_euler", m, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_euler<T>(s, out, locked, lock_tolerance));
}

/// The same from axis-angle pairs (unit axes).
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const AxisAngle<T>>> aa, const EulerSequence& s,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_euler_call("to_euler", aa.size(), out.size(), locked.size(), s);
    detail::through_quaternion<T>("to_euler", aa, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_euler<T>(s, out, locked, lock_tolerance));
}

/// The same from rotation vectors (any finite vector).
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                     const EulerSequence& s, std::span<std::array<T, 3>> out,
                     std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_euler_call("to_euler", rv.size(), out.size(), locked.size(), s);
    detail::through_quaternion<T>("to_euler", rv, out, policy, detail::to_quats<T>(),
                                  detail::quats_to_euler<T>(s, out, locked, lock_tolerance));
}

/// out[i] = to_euler(EulerAngles(from, angles[i]), to, lock_tolerance).angles: Euler angles of
/// one sequence to another (any of the 24 to any), through the quaternion (file comment), and
/// locked[i] as above. Throws invalid_input for a sequence of fewer than three axes or arrays of
/// different lengths.
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                     const EulerSequence& from, const EulerSequence& to,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", from);
    detail::check_euler_call("to_euler", angles.size(), out.size(), locked.size(), to);
    detail::through_quaternion<T>("to_euler", angles, out, policy, detail::euler_to_quats<T>(from),
                                  detail::quats_to_euler<T>(to, out, locked, lock_tolerance));
}

// ---- structures of arrays -----------------------------------------------------------------------

/// The to_euler of 3×3 matrices above, structures of arrays (out.first/second/third: the angles in
/// the letters' order; locked as above).
template<Scalar T>
inline void to_euler(std::type_identity_t<Mat3SoA<const T>> m, const EulerSequence& s,
                     const EulerAnglesSoA<T>& out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_euler_call("to_euler", m.size(), out.size(), locked.size(), s);
    detail::through_quaternion_soa<T>(
        "to_euler", m.size(), out.size(), policy,
        [&](std::size_t b, std::size_t n, const QuatSoA<T>& q) {
            batch::to_quat<T>(detail::part_of(m, b, n), q);
        },
        [&](std::size_t b, std::size_t n, const QuatSoA<const T>& q) {
            batch::to_euler<T>(q, s, detail::part_of(out, b, n),
                               locked.empty() ? std::span<bool>() : locked.subspan(b, n),
                               lock_tolerance);
        });
}

/// The to_mat3 of Euler angles above, structures of arrays.
template<Scalar T>
inline void to_mat3(std::type_identity_t<EulerAnglesSoA<const T>> angles, const EulerSequence& s,
                    const Mat3SoA<T>& out, const parallel& policy = parallel()) {
    detail::check_three_axis("to_mat3", s);
    detail::through_quaternion_soa<T>(
        "to_mat3", angles.size(), out.size(), policy,
        [&](std::size_t b, std::size_t n, const QuatSoA<T>& q) {
            batch::to_quat<T>(detail::part_of(angles, b, n), s, q);
        },
        [&](std::size_t b, std::size_t n, const QuatSoA<const T>& q) {
            batch::to_mat3<T>(q, detail::part_of(out, b, n));
        });
}

/// The to_euler of Euler angles above (sequence `from` to `to`), structures of arrays; `out` may
/// be the very arrays of `angles` (in place).
template<Scalar T>
inline void to_euler(std::type_identity_t<EulerAnglesSoA<const T>> angles,
                     const EulerSequence& from, const EulerSequence& to,
                     const EulerAnglesSoA<T>& out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", from);
    detail::check_euler_call("to_euler", angles.size(), out.size(), locked.size(), to);
    detail::through_quaternion_soa<T>(
        "to_euler", angles.size(), out.size(), policy,
        [&](std::size_t b, std::size_t n, const QuatSoA<T>& q) {
            batch::to_quat<T>(detail::part_of(angles, b, n), from, q);
        },
        [&](std::size_t b, std::size_t n, const QuatSoA<const T>& q) {
            batch::to_euler<T>(q, to, detail::part_of(out, b, n),
                               locked.empty() ? std::span<bool>() : locked.subspan(b, n),
                               lock_tolerance);
        });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
