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

#if defined(__SSE2__)
/// b where the lanes of `mask` (each all ones or all zeros, as comparisons give) are set, a
/// elsewhere: SSE4.1's blendv, or its and/andnot/or form on SSE2 (the same lanes for such masks).
inline __m128 blend_by_mask(__m128 a, __m128 b, __m128 mask) {
#if defined(__SSE4_1__)
    return _mm_blendv_ps(a, b, mask);
#else
    return _mm_or_ps(_mm_and_ps(mask, b), _mm_andnot_ps(mask, a));
#endif
}

/// to_quat(m) for float (see the file comment).
inline Quat<float> matrix_quat_lanes(const Mat3<float>& m) {
    using std::sqrt;
    const float m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1),
                m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
    const float one = 1.0f;
    const float tr = m00 + m11 + m22;
    // Broadcasts, so that each comparison's mask is in every lane, as the blends take it.
    const __m128 vtr = _mm_set1_ps(tr), v00 = _mm_set1_ps(m00), v11 = _mm_set1_ps(m11),
                 v22 = _mm_set1_ps(m22);
    // matrix_quat_candidate_unsigned's choice: w, x (m00 largest), y (m11 ≥ m22), z.
    const __m128 c0 = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(vtr, v00), _mm_cmpge_ps(vtr, v11)),
                                 _mm_cmpge_ps(vtr, v22));
    const __m128 c1 = _mm_andnot_ps(c0, _mm_and_ps(_mm_cmpge_ps(v00, v11), _mm_cmpge_ps(v00, v22)));
    const __m128 c2 = _mm_andnot_ps(_mm_or_ps(c0, c1), _mm_cmpge_ps(v11, v22));
    const float d21 = m21 - m12, d02 = m02 - m20, d10 = m10 - m01;
    const float s01 = m01 + m10, s02 = m02 + m20, s12 = m12 + m21;
    const float dx = one + m00 - m11 - m22, dy = one - m00 + m11 - m22, dz = one - m00 - m11 + m22;
    __m128 v = blend_by_mask(_mm_setr_ps(s02, s12, dz, d10), _mm_setr_ps(s01, dy, s12, d02), c2);
    v = blend_by_mask(v, _mm_setr_ps(dx, s01, s02, d21), c1);
    v = blend_by_mask(v, _mm_setr_ps(d21, d02, d10, one + tr), c0);
    const __m128 sq = _mm_mul_ps(v, v);
    const float n2 = ((_mm_cvtss_f32(sq) + _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 1))) +
                      _mm_cvtss_f32(_mm_movehl_ps(sq, sq))) +
                     _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 3));
    const float w = _mm_cvtss_f32(_mm_shuffle_ps(v, v, 3));
    Quat<float> q = Quat<float>::identity();
    if (squared_norm_is_safe(n2) && w != 0.0f) [[likely]] {
        const float f = one / sqrt(n2);
        _mm_storeu_ps(&q.x, _mm_mul_ps(v, _mm_set1_ps(w < 0.0f ? -f : f)));
        return q;
    }
    _mm_storeu_ps(&q.x, v);
    return matrix_quat_rare(q);
}
#endif

#if defined(__AVX2__)
/// to_quat(m) for double, in AVX2 registers (see the file comment).
inline Quat<double> matrix_quat_lanes(const Mat3<double>& m) {
    using std::sqrt;
    const double m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2), m10 = m(1, 0), m11 = m(1, 1),
                 m12 = m(1, 2), m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
    const double one = 1.0;
    const double tr = m00 + m11 + m22;
    // Broadcasts, so that each comparison's mask is in every lane, as the blends take it
    // (_CMP_GE_OS: SSE2's cmpge, false for NaN).
    const __m256d vtr = _mm256_set1_pd(tr), v00 = _mm256_set1_pd(m00), v11 = _mm256_set1_pd(m11),
                  v22 = _mm256_set1_pd(m22);
    const auto ge = [](__m256d a, __m256d b) { return _mm256_cmp_pd(a, b, _CMP_GE_OS); };
    const __m256d c0 = _mm256_and_pd(_mm256_and_pd(ge(vtr, v00), ge(vtr, v11)), ge(vtr, v22));
    const __m256d c1 = _mm256_andnot_pd(c0, _mm256_and_pd(ge(v00, v11), ge(v00, v22)));
    const __m256d c2 = _mm256_andnot_pd(_mm256_or_pd(c0, c1), ge(v11, v22));
    const double d21 = m21 - m12, d02 = m02 - m20, d10 = m10 - m01;
    const double s01 = m01 + m10, s02 = m02 + m20, s12 = m12 + m21;
    const double dx = one + m00 - m11 - m22, dy = one - m00 + m11 - m22, dz = one - m00 - m11 + m22;
    __m256d v =
        _mm256_blendv_pd(_mm256_setr_pd(s02, s12, dz, d10), _mm256_setr_pd(s01, dy, s12, d02), c2);
    v = _mm256_blendv_pd(v, _mm256_setr_pd(dx, s01, s02, d21), c1);
    v = _mm256_blendv_pd(v, _mm256_setr_pd(d21, d02, d10, one + tr), c0);
    const __m256d sq = _mm256_mul_pd(v, v);
    const __m128d lo = _mm256_castpd256_pd128(sq), hi = _mm256_extractf128_pd(sq, 1);
    const double n2 =
        ((_mm_cvtsd_f64(lo) + _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo))) + _mm_cvtsd_f64(hi)) +
        _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
    const __m128d vhi = _mm256_extractf128_pd(v, 1);
    const double w = _mm_cvtsd_f64(_mm_unpackhi_pd(vhi, vhi));
    Quat<double> q = Quat<double>::identity();
    if (squared_norm_is_safe(n2) && w != 0.0) [[likely]] {
        const double f = one / sqrt(n2);
        _mm256_storeu_pd(&q.x, _mm256_mul_pd(v, _mm256_set1_pd(w < 0.0 ? -f : f)));
        return q;
    }
    _mm256_storeu_pd(&q.x, v);
    return matrix_quat_rare(q);
}
#endif

} // namespace orient::detail
