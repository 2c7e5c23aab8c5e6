// orient/batch/axis_angle.hpp: arrays of unit quaternions ⇄ arrays of axis/angle pairs and of
// rotation vectors.
//
// Conventions and preconditions as orient/convert/axis_angle.hpp (right-hand rule, radians, w ≥ 0
// out, angle in [0, π] out, identity → axis (1, 0, 0)). Every array of a call has the same length
// (invalid_input otherwise).
// - float and double: vectorised kernels (no branch in their loops), over blocks of
//   `angle_block` elements copied into component arrays:
//   - to_quat: sin and cos of θ/2 by orient's branch-free sincos (orient/detail/sincos.hpp,
//     within 0.76 ulp where the C library's are within about 0.56); for rotation vectors
//     sin(θ/2)/θ as sin(θ/2)·(1/θ), and below the threshold of orient::detail::sinc the
//     scalar's series.
//   - every |v| (θ = |r|, |v| of q): by a pass of square roots over the block
//     (orient/batch/square_root.hpp: on x86 the vector square root instruction), std::sqrt's
//     value, as the scalar's (a large θ's cosine would magnify a last-bit difference).
//   - to_axis_angle: float computed in double and rounded once, as the scalar; axis v·(1/|v|)
//     and the angle by the scalar's own branch-free atan2 of |v| and |w|
//     (atan2_nonnegative_float_method, atan2_nonnegative_compensated of
//     orient/detail/atan2.hpp, in their vector forms): with std::sqrt's |v|, the scalar's values
//     bit for bit.
//   - to_rotation_vector: float computed in double and rounded once, as the scalar; the
//     scalar's std::atan2 replaced by orient's atan2_compensated<double> (within 0.53 ulp).
//   So an element equals the scalar conversion within a few ulps (tests/batch_angles_test.cpp
//   measures it: under 2 ε), and w ≥ 0 as there. Elements the kernels do not take are recomputed
//   by the scalar conversion after the vector loop, so they get exactly its result: half-angles
//   outside sincos's range (|θ| > 2^22) or not finite, |r|², |q|² or |v|² outside the range of
//   safe squares (orient::detail::squared_norm_is_safe: huge, tiny or non-finite input; v = 0 is
//   the kernels'), and results or inputs with w = 0 exactly (canonical()'s tie-break).
// - other scalar types, and float and double on baseline x86-64 processors without AVX2 (a
//   build without -march runs the kernels compiled for AVX2 where the processor has it:
//   orient/batch/vector_target.hpp): the scalar conversions element by element, equal to them
//   bit for bit.
#pragma once

#include "../convert/axis_angle.hpp"
#include "../detail/atan2.hpp"
#include "../detail/sincos.hpp"
#include "loop.hpp"
#include "select.hpp"
#include "soa.hpp"
#include "square_root.hpp"
#include "vector_target.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// out[i] = convert(in[i]) over the policy's threads.
template<class In, class Out, class Convert>
inline void convert_each(std::string_view call, std::span<const In> in, std::span<Out> out,
                         const parallel& policy, Convert convert) {
    check_sizes(call, in.size(), out.size());
    const In* pi = in.data();
    Out* po = out.data();
    run(
        policy, in.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                po[i] = convert(pi[i]);
        },
        detail::costly_elements_per_thread);
}

/// Block size of the angle kernels: the elements are copied into component arrays of this many
/// elements, converted, and copied out (array-of-structures input and output, and in-place
/// structure-of-arrays calls, whose inputs the scalar second pass still needs).
inline constexpr std::size_t angle_block = 256;

/// −1 when w < 0, else 1: the factor canonical() applies (w = 0, its tie-break, is left to the
/// scalar pass).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T canonical_sign(T w) {
    return select(w < T(0), T(-1), T(1));
}

/// x, or NaN when `rejected`: the kernels mark the elements they leave to the scalar pass by a NaN
/// in one output component, which that pass looks for (a NaN result of NaN input is recomputed
/// as well, and comes out as the scalar gives it). So the two passes cannot disagree.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE T mark_rejected(bool rejected, T x) {
    return select(rejected, std::numeric_limits<T>::quiet_NaN(), x);
}

/// Whether the scalar pass is to redo an element whose marked component is x.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool is_marked(T x) {
    return x != x;
}

/// squared_norm_is_safe(n2) with the built-in types' constant bounds (false for NaN and ∞).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool squares_safe(T n2) {
    using S = orient::detail::SafeSquares<T>;
    const T lo = T(4) * (S::lo() * S::lo()), hi = S::hi() * S::hi();
    return (n2 >= lo) & (n2 <= hi);
}

/// Whether the axis/angle kernel leaves the element to the scalar pass, from the half-angle h and
/// the w it wrote.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool axis_angle_quat_rejected(T h, T w) {
    const bool reduces = orient::detail::sincos_reduces(h);
    return (!reduces) | (w == T(0));
}

/// One element of to_quat(AxisAngle): (axis·sin(θ/2), cos(θ/2)) with w ≥ 0.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool axis_angle_quat_element(T ax, T ay, T az, T angle, T& x, T& y, T& z,
                                                        T& w) {
    const T h = angle / T(2);
    const auto sc = orient::detail::sincos<T, true>(h);
    const T sg = canonical_sign(sc.cos), s = sc.sin * sg;
    x = ax * s, y = ay * s, z = az * s, w = sc.cos * sg;
    const bool rejected = axis_angle_quat_rejected(h, w);
    w = mark_rejected(rejected, w);
    return rejected;
}

/// Whether the rotation-vector kernel leaves the element to the scalar pass: |r|² outside the
/// safe squares (r not zero), the half-angle outside sincos's range, or w = 0.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool rotation_vector_quat_rejected(T vx, T vy, T vz, T n2, T h, T w) {
    const bool zero = (vx == T(0)) & (vy == T(0)) & (vz == T(0));
    const bool safe = squares_safe(n2), reduces = orient::detail::sincos_reduces(h);
    return (!safe & !zero) | (!reduces) | (w == T(0));
}

/// One element of to_quat(RotationVector): (r·sin(θ/2)/θ, cos(θ/2)), w ≥ 0, from r, n2 = |r|² and
/// θ = √n2 (square_roots_in_place); below `threshold` (orient::detail::sinc's) sin(h)/h by the
/// scalar's series.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool rotation_vector_quat_element(T vx, T vy, T vz, T n2, T theta,
                                                             T threshold, T& x, T& y, T& z, T& w) {
    const T inv = T(1) / select(theta == T(0), T(1), theta); // 1/θ (zero r: 1, θ = 0)
    const T h = theta / T(2);
    const auto sc = orient::detail::sincos<T, true>(h);
    const T h2 = h * h;
    const T series = T(1) - h2 / T(6) * (T(1) - h2 / T(20));
    const T sg = canonical_sign(sc.cos);
    const T f = select(h < threshold, series / T(2), sc.sin * inv) * sg; // sin(h)/θ
    x = vx * f, y = vy * f, z = vz * f, w = sc.cos * sg;
    const bool rejected = rotation_vector_quat_rejected(vx, vy, vz, n2, h, w);
    w = mark_rejected(rejected, w);
    return rejected;
}

/// to_quat(RotationVector) of m ≤ angle_block elements given as component arrays, into four
/// component arrays: |r|², then θ = |r| by square_roots_in_place (on x86 the vector square root
/// instruction, std::sqrt's value, as the scalar's θ), then the elements. Returns whether any
/// element is to be recomputed by the scalar conversion (its w is then marked).
template<class T>
inline bool rotation_vector_quat_kernel(const T* vx, const T* vy, const T* vz, std::size_t m,
                                        T threshold, T* x, T* y, T* z, T* w) {
    alignas(64) T n2[angle_block], theta[angle_block];
    detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        n2[e] = vx[e] * vx[e] + vy[e] * vy[e] + vz[e] * vz[e], theta[e] = n2[e];
    });
    square_roots_in_place(theta, m);
    return detail::any_index<int>(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        return rotation_vector_quat_element(vx[e], vy[e], vz[e], n2[e], theta[e], threshold, x[e],
                                            y[e], z[e], w[e]);
    });
}

/// Whether the quaternion → axis/angle (rotation vector) kernel leaves the element to the scalar
/// pass: |q|² outside the safe squares, |v|² too (v not zero), or w = 0.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE bool quat_axis_rejected(T x, T y, T z, T w) {
    const T n2v = x * x + y * y + z * z;
    const bool zero = (x == T(0)) & (y == T(0)) & (z == T(0));
    const bool safe_q = squares_safe(n2v + w * w), safe_v = squares_safe(n2v);
    return (!safe_q) | (!safe_v & !zero) | (w == T(0));
}

/// to_axis_angle(Quat) of m ≤ angle_block elements given as component arrays: axis v/|v|
/// (identity: (1, 0, 0)), angle 2·atan2(|v|, w), in double for float input as the scalar computes
/// it. Returns whether any element is to be recomputed by the scalar conversion (its angle is then
/// marked, mark_rejected). In loops over the block, each with a shorter dependency chain than the
/// element's, so that the processor overlaps more elements: q made canonical with |v|² and w;
/// |v| by square_roots_in_place (on x86 the vector square root instruction, std::sqrt's value:
/// the scalar's |v| exactly); the axis v·(1/|v|); the angle's atan2. Measured (Zen 5, cycles per
/// element from N = 64 to 256, array of structures, in-process minima): x86-64-v3 float 22.8 →
/// 19.4 in two loops with the batch inverse square root (05746cd), → 16.5 so; double 25.2 →
/// 21.6 → 17.4; -march=native 11.8 → 11.1 → 10.6 and 12.9 → 12.2 → 11.6. The same values
/// throughout.
template<class T>
inline bool quat_axis_angle_kernel(const T* x, const T* y, const T* z, const T* w, std::size_t m,
                                   T* ax, T* ay, T* az, T* angle) {
    using D = double;
    alignas(64) D s[angle_block], cw[angle_block], n2[angle_block];
    detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        const D sg = canonical_sign(D(w[e]));
        const D vx = D(x[e]) * sg, vy = D(y[e]) * sg, vz = D(z[e]) * sg;
        n2[e] = vx * vx + vy * vy + vz * vz;
        s[e] = n2[e], cw[e] = D(w[e]) * sg;
    });
    square_roots_in_place(s, m); // |v| (0 for v = 0)
    detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        const D sg = canonical_sign(D(w[e]));
        const bool zero = (x[e] == T(0)) & (y[e] == T(0)) & (z[e] == T(0));
        // v·(1/|v|) with a division, as the scalar (then the axis is its value bit for bit).
        const D r = D(1) / select(zero, D(1), s[e]);
        ax[e] = static_cast<T>(select(zero, D(1), D(x[e]) * sg * r));
        ay[e] = static_cast<T>(select(zero, D(0), D(y[e]) * sg * r));
        az[e] = static_cast<T>(select(zero, D(0), D(z[e]) * sg * r));
    });
    return detail::any_index<int>(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        // The scalar's atan2 for its arguments (w ≥ 0 here), vector form.
        D half;
        if constexpr (std::is_same_v<T, float>)
            half = orient::detail::atan2_nonnegative_float_method<true>(s[e], cw[e], n2[e],
                                                                        cw[e] * cw[e]);
        else
            half = orient::detail::atan2_nonnegative_compensated<true>(s[e], cw[e], n2[e],
                                                                       cw[e] * cw[e]);
        const bool r = quat_axis_rejected(D(x[e]), D(y[e]), D(z[e]), D(w[e]));
        angle[e] = mark_rejected(r, static_cast<T>(D(2) * half));
        return r;
    });
}

/// to_rotation_vector(Quat) of m ≤ angle_block elements given as component arrays, in double for
/// float input as the scalar: v·2·atan2(|v|, w)/|v| (identity: 0), q made canonical (w ≥ 0). In
/// loops over the block: q made canonical with |v|²; |v| by square_roots_in_place (on x86 the
/// vector square root instruction, std::sqrt's value, as the scalar's); the vectors. Returns
/// whether any element is to be recomputed by the scalar conversion (its x is then marked).
template<class T>
inline bool quat_rotation_vector_kernel(const T* x, const T* y, const T* z, const T* w,
                                        std::size_t m, T* rx, T* ry, T* rz) {
    using D = double;
    alignas(64) D s[angle_block];
    detail::for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        const D sg = canonical_sign(D(w[e]));
        const D vx = D(x[e]) * sg, vy = D(y[e]) * sg, vz = D(z[e]) * sg;
        s[e] = vx * vx + vy * vy + vz * vz;
    });
    square_roots_in_place(s, m); // |v| (0 for v = 0)
    return detail::any_index<int>(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
        const D sg = canonical_sign(D(w[e]));
        const D vx = D(x[e]) * sg, vy = D(y[e]) * sg, vz = D(z[e]) * sg, cw = D(w[e]) * sg;
        const bool zero = (x[e] == T(0)) & (y[e] == T(0)) & (z[e] == T(0));
        const D inv = D(1) / select(zero, D(1), s[e]);
        const D f =
            select(zero, D(0), D(2) * orient::detail::atan2_compensated<D, true>(s[e], cw) * inv);
        const bool r = quat_axis_rejected(D(x[e]), D(y[e]), D(z[e]), D(w[e]));
        rx[e] = static_cast<T>(mark_rejected(r, vx * f));
        ry[e] = static_cast<T>(vy * f), rz[e] = static_cast<T>(vz * f);
        return r;
    });
}

/// The block loop of the AoS calls: for each block of up to angle_block elements in [begin, end),
/// load(e, i) copies element i into slot e of the component arrays `in`, the kernel converts
/// them into `out` (returning whether any element was rejected), store(e, i) copies slot e out to
/// element i, and fix(out, e, i) redoes element i by the scalar conversion when slot e is marked
/// (mark_rejected).
template<class T, int In, int Out, class Load, class Kernel, class Store, class Fix>
inline void angle_blocks(std::size_t begin, std::size_t end, Load load, Kernel kernel, Store store,
                         Fix fix) {
    constexpr std::size_t B = angle_block;
    alignas(64) T in[In][B], out[Out][B];
    for (std::size_t b = begin; b < end; b += B) {
        const std::size_t m = std::min(B, end - b);
        for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY { load(in, e, b + e); });
        const bool rejected = call_kernel<T>(kernel, in, out, m);
        for_each_index(m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY { store(out, e, b + e); });
        if (rejected)
            for (std::size_t e = 0; e < m; ++e)
                fix(out, e, b + e);
    }
}

} // namespace detail

/// out[i] = to_quat(aa[i]) (w ≥ 0): for float and double by the vectorised kernel (within a few
/// ulps of the scalar result; see the file comment), for other types bit for bit. Precondition:
/// unit axes (any angle; angles beyond 2^22 and non-finite ones get the scalar's result).
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const AxisAngle<T>>> aa, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            detail::check_sizes("to_quat", aa.size(), out.size());
            const AxisAngle<T>* pa = aa.data();
            Quat<T>* po = out.data();
            using Block = T[detail::angle_block];
            detail::run(
                policy, aa.size(),
                [=](std::size_t begin, std::size_t end) {
                    detail::angle_blocks<T, 4, 4>(
                        begin, end,
                        [pa](Block* c, std::size_t e, std::size_t i) {
                            c[0][e] = pa[i].axis.x, c[1][e] = pa[i].axis.y, c[2][e] = pa[i].axis.z,
                            c[3][e] = pa[i].angle;
                        },
                        [](Block* c, Block* o, std::size_t m) {
                            return detail::any_index<int>(
                                m, [&](std::size_t e) ORIENT_BATCH_LOOP_BODY {
                                    return detail::axis_angle_quat_element(
                                        c[0][e], c[1][e], c[2][e], c[3][e], o[0][e], o[1][e],
                                        o[2][e], o[3][e]);
                                });
                        },
                        [po](Block* o, std::size_t e, std::size_t i) {
                            po[i] = Quat<T>::from_xyzw(o[0][e], o[1][e], o[2][e], o[3][e]);
                        },
                        [pa, po](Block* o, std::size_t e, std::size_t i) {
                            if (detail::is_marked(o[3][e])) po[i] = orient::to_quat(pa[i]);
                        });
                },
                detail::cheap_elements_per_thread);
            return;
        }
    }
    detail::convert_each<AxisAngle<T>, Quat<T>>(
        "to_quat", aa, out, policy, [](const AxisAngle<T>& a) { return orient::to_quat(a); });
}

/// out[i] = to_axis_angle(q[i]): unit axis, angle in [0, π]; for float and double by the
/// vectorised kernel (within a few ulps of the scalar result; see the file comment), for other
/// types bit for bit. Precondition: q[i] finite and non-zero (need not be unit).
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const Quat<T>>> q,
                          std::span<AxisAngle<T>> out, const parallel& policy = parallel()) {
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            detail::check_sizes("to_axis_angle", q.size(), out.size());
            const Quat<T>* pq = q.data();
            AxisAngle<T>* po = out.data();
            using Block = T[detail::angle_block];
            detail::run(
                policy, q.size(),
                [=](std::size_t begin, std::size_t end) {
                    detail::angle_blocks<T, 4, 4>(
                        begin, end,
                        [pq](Block* c, std::size_t e, std::size_t i) {
                            c[0][e] = pq[i].x, c[1][e] = pq[i].y, c[2][e] = pq[i].z,
                            c[3][e] = pq[i].w;
                        },
                        [](Block* c, Block* o, std::size_t m) {
                            return detail::quat_axis_angle_kernel<T>(c[0], c[1], c[2], c[3], m,
                                                                     o[0], o[1], o[2], o[3]);
                        },
                        [po](Block* o, std::size_t e, std::size_t i) {
                            po[i] = AxisAngle<T>{Vec3<T>{o[0][e], o[1][e], o[2][e]}, o[3][e]};
                        },
                        [pq, po](Block* o, std::size_t e, std::size_t i) {
                            if (detail::is_marked(o[3][e])) po[i] = orient::to_axis_angle(pq[i]);
                        });
                },
                detail::costly_elements_per_thread);
            return;
        }
    }
    detail::convert_each<Quat<T>, AxisAngle<T>>(
        "to_axis_angle", q, out, policy, [](const Quat<T>& a) { return orient::to_axis_angle(a); });
}

/// out[i] = to_quat(rv[i]) (w ≥ 0): for float and double by the vectorised kernel (within a few
/// ulps of the scalar result; see the file comment), for other types bit for bit. Any finite r.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                    std::span<Quat<T>> out, const parallel& policy = parallel()) {
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            detail::check_sizes("to_quat", rv.size(), out.size());
            const RotationVector<T>* pr = rv.data();
            Quat<T>* po = out.data();
            using Block = T[detail::angle_block];
            // orient::detail::sinc's threshold, (2520 ε)^(1/6), by the same expression.
            const T threshold = std::pow(T(2520) * epsilon<T>(), T(1) / T(6));
            detail::run(
                policy, rv.size(),
                [=](std::size_t begin, std::size_t end) {
                    detail::angle_blocks<T, 3, 4>(
                        begin, end,
                        [pr](Block* c, std::size_t e, std::size_t i) {
                            c[0][e] = pr[i].v.x, c[1][e] = pr[i].v.y, c[2][e] = pr[i].v.z;
                        },
                        [threshold](Block* c, Block* o, std::size_t m) {
                            return detail::rotation_vector_quat_kernel<T>(
                                c[0], c[1], c[2], m, threshold, o[0], o[1], o[2], o[3]);
                        },
                        [po](Block* o, std::size_t e, std::size_t i) {
                            po[i] = Quat<T>::from_xyzw(o[0][e], o[1][e], o[2][e], o[3][e]);
                        },
                        [pr, po](Block* o, std::size_t e, std::size_t i) {
                            if (detail::is_marked(o[3][e])) po[i] = orient::to_quat(pr[i]);
                        });
                },
                detail::cheap_elements_per_thread);
            return;
        }
    }
    detail::convert_each<RotationVector<T>, Quat<T>>(
        "to_quat", rv, out, policy, [](const RotationVector<T>& r) { return orient::to_quat(r); });
}

/// out[i] = to_rotation_vector(q[i]), |out[i]| ≤ π: for float and double by the vectorised kernel
/// (float computed in double and rounded once, as the scalar; within a few ulps of the scalar
/// result: see the file comment), for other types bit for bit. Precondition: q[i] finite and
/// non-zero (need not be unit).
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const Quat<T>>> q,
                               std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    if constexpr (detail::angle_kernels_compiled<T>) {
        if (detail::angle_kernels_run<T>()) {
            detail::check_sizes("to_rotation_vector", q.size(), out.size());
            const Quat<T>* pq = q.data();
            RotationVector<T>* po = out.data();
            using Block = T[detail::angle_block];
            detail::run(
                policy, q.size(),
                [=](std::size_t begin, std::size_t end) {
                    detail::angle_blocks<T, 4, 3>(
                        begin, end,
                        [pq](Block* c, std::size_t e, std::size_t i) {
                            c[0][e] = pq[i].x, c[1][e] = pq[i].y, c[2][e] = pq[i].z,
                            c[3][e] = pq[i].w;
                        },
                        [](Block* c, Block* o, std::size_t m) {
                            return detail::quat_rotation_vector_kernel<T>(c[0], c[1], c[2], c[3], m,
                                                                          o[0], o[1], o[2]);
                        },
                        [po](Block* o, std::size_t e, std::size_t i) {
                            po[i] = RotationVector<T>{Vec3<T>{o[0][e], o[1][e], o[2][e]}};
                        },
                        [pq, po](Block* o, std::size_t e, std::size_t i) {
                            if (detail::is_marked(o[0][e]))
                                po[i] = orient::to_rotation_vector(pq[i]);
                        });
                },
                detail::costly_elements_per_thread);
            return;
        }
    }
    detail::convert_each<Quat<T>, RotationVector<T>>(
        "to_rotation_vector", q, out, policy,
        [](const Quat<T>& a) { return orient::to_rotation_vector(a); });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
