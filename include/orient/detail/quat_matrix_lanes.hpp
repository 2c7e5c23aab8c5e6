// orient/detail/quat_matrix_lanes.hpp: to_mat3's common case (|q|² near 1) in SIMD lanes, for
// float (SSE) and double (AVX2): the same numbers as detail::quat_matrix_scaled, bit for bit.
//
// The nine elements in storage (row-major) order are two rows of four lanes and one element:
//   (m00, m01, m02, m10) = S ⊙ (A₁·B₁ + C·D₁) + K,   A₁ = (y, x, x, x),  B₁ = (y, y, z, y),
//                                                    D₁ = (z, z, y, z) with signs (+, −, +, +),
//   (m11, m12, m20, m21) = S ⊙ (A₂·B₂ + C·D₂) + K,   A₂ = (x, y, x, y),  B₂ = (x, z, z, z),
//                                                    D₂ = (z, x, y, x) with signs (+, −, −, +),
//   m22 = (−s)·(x·x + y·y) + 1,
// with C = (z, w, w, w), S = (−s, s, s, s) and K = (1, −0, −0, −0). Each "a·b + c" is
// batch::detail::multiply_add's (fused on FMA targets, two roundings elsewhere), so every lane
// rounds as quat_matrix_scaled's expression for that element: m00 = (−s)·(y·y + z·z) + 1, m01 =
// s·(x·y + (−w·z)) + (−0), and −0 + x is x for every x, signed zeros included; the negations are
// exact. |q|² is summed in order, as matrix_squared_norm. Each row is one multiplication and
// two multiply-adds of lanes, its operands shuffles of (x, y, z, w), where the scalar code takes
// nine products and sums them one by one.
#pragma once

#include "../batch/multiply_add.hpp"
#include "../matrix.hpp"
#include "../quaternion.hpp"

#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__) || defined(__FMA__)
#include <immintrin.h>
#endif

namespace orient::detail {

/// Whether QuatMatrixLanes<T> exists for T on this target.
template<class T>
inline constexpr bool quat_matrix_lanes_available =
#if defined(__SSE2__)
    std::is_same_v<T, float> ||
#endif
#if defined(__AVX2__)
    std::is_same_v<T, double> ||
#endif
    false;

template<class T>
struct QuatMatrixLanes;

static_assert(sizeof(Mat3<float>) == 9 * sizeof(float) &&
              sizeof(Mat3<double>) == 9 * sizeof(double));

#if defined(__SSE2__)
/// a·b + c in float lanes: fused where batch::detail::multiply_add fuses (FMA targets), two
/// roundings elsewhere, as the scalar form rounds it.
inline __m128 lanes_multiply_add(__m128 a, __m128 b, __m128 c) {
#if defined(__FMA__)
    return _mm_fmadd_ps(a, b, c);
#else
    return _mm_add_ps(_mm_mul_ps(a, b), c);
#endif
}

/// q's lanes and squares for to_mat3 (float): n2 = |q|² summed in order; matrix(s) the rotation
/// matrix for the scale s = 2/|q|² (near_unit_matrix_scale(n2)).
template<>
struct QuatMatrixLanes<float> {
    __m128 v;
    float xx_plus_yy, n2;
    explicit QuatMatrixLanes(const Quat<float>& q) {
        v = _mm_loadu_ps(&q.x);
        const __m128 sq = _mm_mul_ps(v, v);
        const float xx = _mm_cvtss_f32(sq);
        const float yy = _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 1));
        const float zz = _mm_cvtss_f32(_mm_movehl_ps(sq, sq));
        const float ww = _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 3));
        xx_plus_yy = xx + yy;
        n2 = (xx_plus_yy + zz) + ww;
    }
    Mat3<float> matrix(float s) const {
        // Lane 0 first in the comments; _mm_set_ps takes lane 3 first.
        const __m128 sv = _mm_xor_ps(_mm_set1_ps(s), _mm_set_ps(0.0f, 0.0f, 0.0f, -0.0f));
        const __m128 k = _mm_set_ps(-0.0f, -0.0f, -0.0f, 1.0f);
        const __m128 c = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 2)); // (z, w, w, w)
        const __m128 q1 = _mm_xor_ps(_mm_mul_ps(c, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 2, 2))),
                                     _mm_set_ps(0.0f, 0.0f, -0.0f, 0.0f));
        const __m128 i1 = lanes_multiply_add(_mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 0, 0, 1)),
                                             _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 2, 1, 1)), q1);
        const __m128 q2 = _mm_xor_ps(_mm_mul_ps(c, _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 1, 0, 2))),
                                     _mm_set_ps(0.0f, -0.0f, -0.0f, 0.0f));
        const __m128 i2 = lanes_multiply_add(_mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 1, 0)),
                                             _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 0)), q2);
        alignas(16) float e[9];
        _mm_store_ps(e, lanes_multiply_add(sv, i1, k));
        _mm_store_ps(e + 4, lanes_multiply_add(sv, i2, k));
        e[8] = batch::detail::multiply_add(-s, xx_plus_yy, 1.0f);
        Mat3<float> m;
        std::memcpy(&m, e, sizeof m);
        return m;
    }
};
#endif

#if defined(__AVX2__)
/// a·b + c in double lanes, fused as lanes_multiply_add(__m128, ...).
inline __m256d lanes_multiply_add(__m256d a, __m256d b, __m256d c) {
#if defined(__FMA__)
    return _mm256_fmadd_pd(a, b, c);
#else
    return _mm256_add_pd(_mm256_mul_pd(a, b), c);
#endif
}

/// The same for double, in AVX2 registers.
template<>
struct QuatMatrixLanes<double> {
    __m256d v;
    double xx_plus_yy, n2;
    explicit QuatMatrixLanes(const Quat<double>& q) {
        v = _mm256_loadu_pd(&q.x);
        const __m256d sq = _mm256_mul_pd(v, v);
        const __m128d lo = _mm256_castpd256_pd128(sq), hi = _mm256_extractf128_pd(sq, 1);
        const double xx = _mm_cvtsd_f64(lo), yy = _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
        const double zz = _mm_cvtsd_f64(hi), ww = _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
        xx_plus_yy = xx + yy;
        n2 = (xx_plus_yy + zz) + ww;
    }
    Mat3<double> matrix(double s) const {
        const __m256d sv = _mm256_xor_pd(_mm256_set1_pd(s), _mm256_set_pd(0.0, 0.0, 0.0, -0.0));
        const __m256d k = _mm256_set_pd(-0.0, -0.0, -0.0, 1.0);
        const __m256d c = _mm256_permute4x64_pd(v, _MM_SHUFFLE(3, 3, 3, 2));
        const __m256d q1 =
            _mm256_xor_pd(_mm256_mul_pd(c, _mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 1, 2, 2))),
                          _mm256_set_pd(0.0, 0.0, -0.0, 0.0));
        const __m256d i1 =
            lanes_multiply_add(_mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 0, 0, 1)),
                               _mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 2, 1, 1)), q1);
        const __m256d q2 =
            _mm256_xor_pd(_mm256_mul_pd(c, _mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 1, 0, 2))),
                          _mm256_set_pd(0.0, -0.0, -0.0, 0.0));
        const __m256d i2 =
            lanes_multiply_add(_mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 0, 1, 0)),
                               _mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 2, 2, 0)), q2);
        alignas(32) double e[9];
        _mm256_store_pd(e, lanes_multiply_add(sv, i1, k));
        _mm256_store_pd(e + 4, lanes_multiply_add(sv, i2, k));
        e[8] = batch::detail::multiply_add(-s, xx_plus_yy, 1.0);
        Mat3<double> m;
        std::memcpy(&m, e, sizeof m);
        return m;
    }
};
#endif

} // namespace orient::detail
