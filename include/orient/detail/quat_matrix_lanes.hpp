// orient/detail/quat_matrix_lanes.hpp: to_mat3's common case (|q|² near 1) in SIMD lanes, for
// float (SSE) and double (AVX2): the same numbers as detail::quat_matrix_scaled, bit for bit.
//
// The nine elements in storage (row-major) order are two rows of four lanes and one element:
//   (m00, m01, m02, m10) = K + s·(P₁ + Q₁),  P₁ = (−y·y, x·y, x·z, x·y), Q₁ = (−z·z, −w·z, w·y,
//   w·z) (m11, m12, m20, m21) = K + s·(P₂ + Q₂),  P₂ = (−x·x, y·z, x·z, y·z), Q₂ = (−z·z, −w·x,
//   −w·y, w·x) m22 = 1 − s·(x·x + y·y)
// with K = (1, −0, −0, −0): every lane rounds as quat_matrix_scaled's expression for that element
// (1 − s·(yy + zz) is 1 + s·(−yy − zz), the negations exact; s·(xy − wz) is −0 + s·(xy + (−wz)),
// and −0 + x is x for every x, signed zeros included). |q|² is summed in order, as
// matrix_squared_norm. The products' operands are shuffles of (x, y, z, w) and the signs are
// flipped by masks, so each row costs two multiplications of lanes where the scalar code takes
// eight products and sums one by one.
#pragma once

#include "../matrix.hpp"
#include "../quaternion.hpp"

#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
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
/// q's lanes and squares for to_mat3 (float): n2 = |q|² summed in order; matrix(s) the rotation
/// matrix for the scale s = 2/|q|² (near_unit_matrix_scale(n2)).
template<>
struct QuatMatrixLanes<float> {
    __m128 v;
    float xx, yy, n2;
    explicit QuatMatrixLanes(const Quat<float>& q) {
        v = _mm_loadu_ps(&q.x);
        const __m128 sq = _mm_mul_ps(v, v);
        xx = _mm_cvtss_f32(sq);
        yy = _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 1));
        const float zz = _mm_cvtss_f32(_mm_movehl_ps(sq, sq));
        const float ww = _mm_cvtss_f32(_mm_shuffle_ps(sq, sq, 3));
        n2 = ((xx + yy) + zz) + ww;
    }
    Mat3<float> matrix(float s) const {
        // Sign masks (lane 0 first in the comments; _mm_set_ps takes lane 3 first).
        const __m128 sign0 = _mm_set_ps(0.0f, 0.0f, 0.0f, -0.0f);     // (−, +, +, +)
        const __m128 sign01 = _mm_set_ps(0.0f, 0.0f, -0.0f, -0.0f);   // (−, −, +, +)
        const __m128 sign012 = _mm_set_ps(0.0f, -0.0f, -0.0f, -0.0f); // (−, −, −, +)
        const __m128 k = _mm_set_ps(-0.0f, -0.0f, -0.0f, 1.0f);       // (1, −0, −0, −0)
        const __m128 sv = _mm_set1_ps(s);
        const __m128 p1 = _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 0, 0, 1)),
                                                _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 2, 1, 1))),
                                     sign0);
        const __m128 q1 = _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 2)),
                                                _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 1, 2, 2))),
                                     sign01);
        const __m128 p2 = _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 1, 0)),
                                                _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 2, 2, 0))),
                                     sign0);
        const __m128 q2 = _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 2)),
                                                _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 1, 0, 2))),
                                     sign012);
        alignas(16) float e[9];
        _mm_store_ps(e, _mm_add_ps(k, _mm_mul_ps(sv, _mm_add_ps(p1, q1))));
        _mm_store_ps(e + 4, _mm_add_ps(k, _mm_mul_ps(sv, _mm_add_ps(p2, q2))));
        e[8] = 1.0f - s * (xx + yy);
        Mat3<float> m;
        std::memcpy(&m, e, sizeof m);
        return m;
    }
};
#endif

#if defined(__AVX2__)
/// The same for double, in AVX2 registers.
template<>
struct QuatMatrixLanes<double> {
    __m256d v;
    double xx, yy, n2;
    explicit QuatMatrixLanes(const Quat<double>& q) {
        v = _mm256_loadu_pd(&q.x);
        const __m256d sq = _mm256_mul_pd(v, v);
        const __m128d lo = _mm256_castpd256_pd128(sq), hi = _mm256_extractf128_pd(sq, 1);
        xx = _mm_cvtsd_f64(lo);
        yy = _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
        const double zz = _mm_cvtsd_f64(hi), ww = _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
        n2 = ((xx + yy) + zz) + ww;
    }
    Mat3<double> matrix(double s) const {
        const __m256d sign0 = _mm256_set_pd(0.0, 0.0, 0.0, -0.0);
        const __m256d sign01 = _mm256_set_pd(0.0, 0.0, -0.0, -0.0);
        const __m256d sign012 = _mm256_set_pd(0.0, -0.0, -0.0, -0.0);
        const __m256d k = _mm256_set_pd(-0.0, -0.0, -0.0, 1.0);
        const __m256d sv = _mm256_set1_pd(s);
        const __m256d p1 =
            _mm256_xor_pd(_mm256_mul_pd(_mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 0, 0, 1)),
                                        _mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 2, 1, 1))),
                          sign0);
        const __m256d q1 =
            _mm256_xor_pd(_mm256_mul_pd(_mm256_permute4x64_pd(v, _MM_SHUFFLE(3, 3, 3, 2)),
                                        _mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 1, 2, 2))),
                          sign01);
        const __m256d p2 =
            _mm256_xor_pd(_mm256_mul_pd(_mm256_permute4x64_pd(v, _MM_SHUFFLE(1, 0, 1, 0)),
                                        _mm256_permute4x64_pd(v, _MM_SHUFFLE(2, 2, 2, 0))),
                          sign0);
        const __m256d q2 =
            _mm256_xor_pd(_mm256_mul_pd(_mm256_permute4x64_pd(v, _MM_SHUFFLE(3, 3, 3, 2)),
                                        _mm256_permute4x64_pd(v, _MM_SHUFFLE(0, 1, 0, 2))),
                          sign012);
        alignas(32) double e[9];
        _mm256_store_pd(e, _mm256_add_pd(k, _mm256_mul_pd(sv, _mm256_add_pd(p1, q1))));
        _mm256_store_pd(e + 4, _mm256_add_pd(k, _mm256_mul_pd(sv, _mm256_add_pd(p2, q2))));
        e[8] = 1.0 - s * (xx + yy);
        Mat3<double> m;
        std::memcpy(&m, e, sizeof m);
        return m;
    }
};
#endif

} // namespace orient::detail
