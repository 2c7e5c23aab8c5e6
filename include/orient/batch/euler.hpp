// orient/batch/euler.hpp: arrays of unit quaternions ⇄ arrays of Euler angles, for a sequence
// chosen at run time.
//
// Conventions as orient/euler.hpp and orient/convert/euler.hpp: uppercase letters intrinsic,
// lowercase extrinsic, angles in the order of the letters, radians; quaternions out have w ≥ 0;
// angles out in the canonical ranges, and at gimbal lock the third angle is 0 (the element's lock
// flag is set when a `locked` span is given).
// The sequence is decoded once per call (its axes, frame, permutation sign and the lock
// threshold tan(τ/2), orient::detail::gimbal_lock_threshold); the per-element work is the core's
// own formulas (orient::detail's Bernardes–Viollet parts, middle angle and atan2), so results equal
// the scalar to_euler and to_quat bit for bit. They need atan2 (or sin and cos) per element, which
// the compiler does not vectorise without -ffast-math. Three-axis sequences only (invalid_input for
// one- and two-axis ones: use the scalar to_euler, whose result is a projection). Every array of a
// call has the same length (invalid_input otherwise).
#pragma once

#include "../convert/euler.hpp"
#include "loop.hpp"
#include "soa.hpp"

namespace orient::batch {

/// Euler angles as three spans: first[i], second[i], third[i] are element i's angles in the order
/// of the sequence's letters. T may be const.
template<class T>
requires Scalar<std::remove_const_t<T>>
struct EulerAnglesSoA {
    std::span<T> first, second, third;

    EulerAnglesSoA() = default;
    /// Throws invalid_input when the three spans differ in length.
    EulerAnglesSoA(std::span<T> a, std::span<T> b, std::span<T> c) : first(a), second(b), third(c) {
        if (b.size() != a.size() || c.size() != a.size())
            throw invalid_input(orient::detail::describe("EulerAnglesSoA: spans of lengths ",
                                                         a.size(), ", ", b.size(), ", ", c.size(),
                                                         " differ"));
    }
    template<class U>
    requires(std::is_const_v<T>&& std::is_same_v<const U, T>)
        EulerAnglesSoA(const EulerAnglesSoA<U>& o)
        : first(o.first), second(o.second), third(o.third) {}

    std::size_t size() const { return first.size(); }
};

namespace detail {

inline void check_three_axis(std::string_view call, const EulerSequence& s) {
    if (s.size() != 3)
        throw invalid_input(orient::detail::describe(
            "batch::", call, ": sequence \"", s.name(),
            "\" has fewer than three axes; the batch conversions take the 24 three-axis "
            "conventions (use the scalar to_euler for projections onto one or two axes)"));
}

/// The scalar to_euler_three_axis for one element, with the layout and the lock threshold
/// k = tan(τ/2) decoded once per batch.
template<Scalar T>
inline std::array<T, 3> euler_of(const Quat<T>& q, const orient::detail::EulerLayout& L, const T& k,
                                 bool& locked) {
    using orient::detail::atan2_half_open;
    const orient::detail::EulerParts<T> p = orient::detail::euler_parts(q, L);
    const bool low = p.ncd <= k * p.nab;
    const bool high = !low && p.nab <= k * p.ncd;
    std::array<T, 3> t{T(0), orient::detail::euler_middle(q, p, L), T(0)};
    if (low) {
        const T sum = atan2_half_open(T(2) * p.a * p.b, p.a * p.a - p.b * p.b);
        (L.intrinsic ? t[2] : t[0]) = sum;
    } else if (high) {
        const T diff = atan2_half_open(T(2) * p.c * p.d, p.c * p.c - p.d * p.d);
        if (L.intrinsic)
            t[2] = diff;
        else
            t[0] = diff == pi<T>() ? diff : -diff;
    } else {
        t[0] = atan2_half_open(p.b * p.c - p.a * p.d, p.a * p.c + p.b * p.d);
        t[2] = atan2_half_open(p.b * p.c + p.a * p.d, p.a * p.c - p.b * p.d);
    }
    std::array<T, 3> a = L.from_internal(t);
    if (a[0] <= -pi<T>()) a[0] = pi<T>();
    if (a[2] <= -pi<T>()) a[2] = pi<T>();
    locked = low || high;
    return a;
}

/// The quaternion of three angles about axes a0, a1, a2, composed as the scalar to_quat does.
template<Scalar T>
inline Quat<T> quat_of(const T& e0, const T& e1, const T& e2, Axis a0, Axis a1, Axis a2,
                       bool intrinsic) {
    return canonical(orient::detail::three_axis_quat(e0, e1, e2, a0, a1, a2, intrinsic));
}

} // namespace detail

/// out[i] = to_euler(q[i], s, lock_tolerance).angles; locked[i] (when `locked` is not empty) =
/// its gimbal_lock flag. Precondition: q[i] finite and non-zero (need not be unit). Throws
/// invalid_input for a sequence of fewer than three axes.
template<Scalar T>
inline void to_euler(std::type_identity_t<std::span<const Quat<T>>> q, const EulerSequence& s,
                     std::span<std::array<T, 3>> out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", s);
    detail::check_sizes("to_euler", q.size(), out.size());
    if (!locked.empty()) detail::check_sizes("to_euler", q.size(), locked.size());
    const orient::detail::EulerLayout& L = orient::detail::euler_layout(s);
    const T k = orient::detail::gimbal_lock_threshold(lock_tolerance);
    const Quat<T>* pq = q.data();
    std::array<T, 3>* po = out.data();
    bool* pl = locked.empty() ? nullptr : locked.data();
    detail::run(policy, q.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            bool lk;
            po[i] = detail::euler_of(pq[i], L, k, lk);
            if (pl) pl[i] = lk;
        }
    });
}

/// The same, structure of arrays.
template<Scalar T>
inline void to_euler(std::type_identity_t<QuatSoA<const T>> q, const EulerSequence& s,
                     const EulerAnglesSoA<T>& out, std::span<bool> locked = {},
                     std::type_identity_t<T> lock_tolerance = default_gimbal_lock_tolerance<T>(),
                     const parallel& policy = parallel()) {
    detail::check_three_axis("to_euler", s);
    detail::check_sizes("to_euler", q.size(), out.size());
    if (!locked.empty()) detail::check_sizes("to_euler", q.size(), locked.size());
    const orient::detail::EulerLayout& L = orient::detail::euler_layout(s);
    const T k = orient::detail::gimbal_lock_threshold(lock_tolerance);
    const T *qx = q.x.data(), *qy = q.y.data(), *qz = q.z.data(), *qw = q.w.data();
    T *o0 = out.first.data(), *o1 = out.second.data(), *o2 = out.third.data();
    bool* pl = locked.empty() ? nullptr : locked.data();
    detail::run(policy, q.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            bool lk;
            const std::array<T, 3> a =
                detail::euler_of(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]), L, k, lk);
            o0[i] = a[0], o1[i] = a[1], o2[i] = a[2];
            if (pl) pl[i] = lk;
        }
    });
}

/// out[i] = to_quat(EulerAngles(s, angles[i])) (w ≥ 0). Throws invalid_input for a sequence of
/// fewer than three axes.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const std::array<T, 3>>> angles,
                    const EulerSequence& s, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    detail::check_three_axis("to_quat", s);
    detail::check_sizes("to_quat", angles.size(), out.size());
    const Axis a0 = s.axis(0), a1 = s.axis(1), a2 = s.axis(2);
    const bool intrinsic = s.is_intrinsic();
    const std::array<T, 3>* pa = angles.data();
    Quat<T>* po = out.data();
    detail::run(policy, angles.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            po[i] = detail::quat_of(pa[i][0], pa[i][1], pa[i][2], a0, a1, a2, intrinsic);
    });
}

/// The same, structure of arrays.
template<Scalar T>
inline void to_quat(std::type_identity_t<EulerAnglesSoA<const T>> angles, const EulerSequence& s,
                    const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_three_axis("to_quat", s);
    detail::check_sizes("to_quat", angles.size(), out.size());
    const Axis a0 = s.axis(0), a1 = s.axis(1), a2 = s.axis(2);
    const bool intrinsic = s.is_intrinsic();
    const T *e0 = angles.first.data(), *e1 = angles.second.data(), *e2 = angles.third.data();
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    detail::run(policy, angles.size(), [=](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Quat<T> q = detail::quat_of(e0[i], e1[i], e2[i], a0, a1, a2, intrinsic);
            ox[i] = q.x, oy[i] = q.y, oz[i] = q.z, ow[i] = q.w;
        }
    });
}

} // namespace orient::batch
