// orient/detail/matrix_quat_lanes.hpp: to_quat(Mat3)'s common path in SIMD registers, for float
// (SSE2; SSE4.1's blendv where the target has it) and double (AVX2): the same numbers as
// detail::matrix_quat_scalar (orient/convert/quaternion_matrix.hpp), bit for bit.
//
// The four largest-component candidates (matrix_quat_candidate_unsigned's, each element the same
// expression) are formed as vectors (x, y, z, w), and the choice among them is made by blends
// whose masks are the floating-point comparisons' own (cmpge: false for NaN, as `>=` is), where
// the scalar form's bool selects take each comparison through the integer registers and back:
// measured in the benchmark's loop, 65536 matrices, float 10.1 → 7.0 ns per element (Eigen 9.3).
// The comparisons are made on broadcast operands, so each mask is in every lane already (from
// single-lane operands, SSE2 code built each operand through an integer register and each mask
// needed a shuffle: float 15.8 → 12.2 ns at baseline x86-64, 8.4 → 7.6 with -march=native;
// double 8.6 → 7.5). The normalisation is the scalar form's: |v|² summed in order, 1/√|v|² and
// the sign of w, and the same rare path (detail::matrix_quat_rare) for w = 0 and |v|² that is
// not safe.
#pragma once

#include "../batch/always_inline.hpp"
#include "../matrix.hpp"
#include "../quaternion.hpp"
#include "../scalar.hpp"

#include <cmath>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE4_1__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace orient::detail {

/// Whether matrix_quat_lanes<T> exists for T on this target.
template<class T>
inline constexpr bool matrix_quat_lanes_available =
#if defined(__SSE2__)
    std::is_same_v<T, float> ||
#endif
#if defined(__AVX2__)
    std::is_same_v<T, double> ||
#endif
    false;

template<Scalar T>
Quat<T> matrix_quat_rare(const Quat<T>& candidate);

/// Declared for every type so that to_quat(Mat3) names it in a discarded `if constexpr` branch;
/// only the float and double overloads below exist (where matrix_quat_lanes_available).
template<Scalar T>
Quat<T> matrix_quat_lanes(const Mat3<T>& m);

/// The lane operations matrix_quat_lanes_for needs, for one register type: float in an SSE
/// register (SSE2; SSE4.1's blendv where the target has it), double in an AVX2 register. Each
/// is one intrinsic (or SSE2's and/andnot/or blend), always inlined.
template<class T>
struct MatrixQuatLanes;

#if defined(__SSE2__)
template<>
struct MatrixQuatLanes<float> {
    using V = __m128;
    ORIENT_BATCH_ALWAYS_INLINE static V broadcast(float a) { return _mm_set1_ps(a); }
    ORIENT_BATCH_ALWAYS_INLINE static V lanes(float x, float y, float z, float w) {
        return _mm_setr_ps(x, y, z, w);
    }
    /// a >= b per lane: all ones or all zeros (false for NaN).
    ORIENT_BATCH_ALWAYS_INLINE static V ge(V a, V b) { return _mm_cmpge_ps(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static V both(V a, V b) { return _mm_and_ps(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static V either(V a, V b) { return _mm_or_ps(a, b); }
    /// b and not a.
    ORIENT_BATCH_ALWAYS_INLINE static V and_not(V a, V b) { return _mm_andnot_ps(a, b); }
    /// b where the lanes of `mask` (each all ones or all zeros, as comparisons give) are set, a
    /// elsewhere: blendv, or its and/andnot/or form on SSE2 (the same lanes for such masks).
    ORIENT_BATCH_ALWAYS_INLINE static V blend(V a, V b, V mask) {
#if defined(__SSE4_1__)
        return _mm_blendv_ps(a, b, mask);
#else
        return _mm_or_ps(_mm_and_ps(mask, b), _mm_andnot_ps(mask, a));
#endif
    }
    ORIENT_BATCH_ALWAYS_INLINE static V mul(V a, V b) {
        return _mm_mul_ps(a, b);
    }
    /// ((l0 + l1) + l2) + l3: |v|² in the scalar form's order.
    ORIENT_BATCH_ALWAYS_INLINE static float sum_in_order(V v) {
        return ((_mm_cvtss_f32(v) + _mm_cvtss_f32(_mm_shuffle_ps(v, v, 1))) +
                _mm_cvtss_f32(_mm_movehl_ps(v, v))) +
               _mm_cvtss_f32(_mm_shuffle_ps(v, v, 3));
    }
    ORIENT_BATCH_ALWAYS_INLINE static float last(V v) {
        return _mm_cvtss_f32(_mm_shuffle_ps(v, v, 3));
    }
    ORIENT_BATCH_ALWAYS_INLINE static void store(float* p, V v) {
        _mm_storeu_ps(p, v);
    }
};
#endif

#if defined(__AVX2__)
template<>
struct MatrixQuatLanes<double> {
    using V = __m256d;
    ORIENT_BATCH_ALWAYS_INLINE static V broadcast(double a) { return _mm256_set1_pd(a); }
    ORIENT_BATCH_ALWAYS_INLINE static V lanes(double x, double y, double z, double w) {
        return _mm256_setr_pd(x, y, z, w);
    }
    /// a >= b per lane (_CMP_GE_OS: SSE2's cmpge, false for NaN).
    ORIENT_BATCH_ALWAYS_INLINE static V ge(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GE_OS); }
    ORIENT_BATCH_ALWAYS_INLINE static V both(V a, V b) { return _mm256_and_pd(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static V either(V a, V b) { return _mm256_or_pd(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static V and_not(V a, V b) { return _mm256_andnot_pd(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static V blend(V a, V b, V mask) {
        return _mm256_blendv_pd(a, b, mask);
    }
    ORIENT_BATCH_ALWAYS_INLINE static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
    ORIENT_BATCH_ALWAYS_INLINE static double sum_in_order(V v) {
        const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
        return ((_mm_cvtsd_f64(lo) + _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo))) + _mm_cvtsd_f64(hi)) +
               _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
    }
    ORIENT_BATCH_ALWAYS_INLINE static double last(V v) {
        const __m128d hi = _mm256_extractf128_pd(v, 1);
        return _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
    }
    ORIENT_BATCH_ALWAYS_INLINE static void store(double* p, V v) { _mm256_storeu_pd(p, v); }
};
#endif

/// to_quat(m) in the lanes of L = MatrixQuatLanes<T> (see the file comment).
template<class T, class L = MatrixQuatLanes<T>>
inline Quat<T> matrix_quat_lanes_for(const Mat3<T>& m) {
    using std::sqrt;
    using V = typename L::V;
    const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1),
            m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
    const T one = T(1);
    const T tr = m00 + m11 + m22;
    // Broadcasts, so that each comparison's mask is in every lane, as the blends take it.
    const V vtr = L::broadcast(tr), v00 = L::broadcast(m00), v11 = L::broadcast(m11),
            v22 = L::broadcast(m22);
    // matrix_quat_candidate_unsigned's choice: w, x (m00 largest), y (m11 ≥ m22), z.
    const V c0 = L::both(L::both(L::ge(vtr, v00), L::ge(vtr, v11)), L::ge(vtr, v22));
    const V c1 = L::and_not(c0, L::both(L::ge(v00, v11), L::ge(v00, v22)));
    const V c2 = L::and_not(L::either(c0, c1), L::ge(v11, v22));
    const T d21 = m21 - m12, d02 = m02 - m20, d10 = m10 - m01;
    const T s01 = m01 + m10, s02 = m02 + m20, s12 = m12 + m21;
    const T dx = one + m00 - m11 - m22, dy = one - m00 + m11 - m22, dz = one - m00 - m11 + m22;
    V v = L::blend(L::lanes(s02, s12, dz, d10), L::lanes(s01, dy, s12, d02), c2);
    v = L::blend(v, L::lanes(dx, s01, s02, d21), c1);
    v = L::blend(v, L::lanes(d21, d02, d10, one + tr), c0);
    const T n2 = L::sum_in_order(L::mul(v, v));
    const T w = L::last(v);
    Quat<T> q = Quat<T>::identity();
    if (squared_norm_is_safe(n2) && w != T(0)) [[likely]] {
        const T f = one / sqrt(n2);
        L::store(&q.x, L::mul(v, L::broadcast(w < T(0) ? -f : f)));
        return q;
    }
    L::store(&q.x, v);
    return matrix_quat_rare(q);
}

#if defined(__SSE2__)
/// to_quat(m) for float (see the file comment).
inline Quat<float> matrix_quat_lanes(const Mat3<float>& m) {
    return matrix_quat_lanes_for(m);
}
#endif

#if defined(__AVX2__)
/// to_quat(m) for double, in AVX2 registers (see the file comment).
inline Quat<double> matrix_quat_lanes(const Mat3<double>& m) {
    return matrix_quat_lanes_for(m);
}
#endif

} // namespace orient::detail
