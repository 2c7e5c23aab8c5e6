// orient/batch/matrix_elements.hpp: arrays of 3×3 matrices to and from their nine element arrays
// (the blocks of orient/batch/blocks.hpp) in SIMD registers: float by SSE (4 matrices at a time)
// or AVX (8), double by AVX2 (4). The same values, moved: no arithmetic.
//
// Why: the compilers do not vectorise the element-by-element copy of a Mat3 block (a group of
// nine interleaved values), so the array-of-structures matrix kernels spent more time copying
// than computing (measured, float, 256 matrices in L1: to_quat 2.2 ns per element against the
// structure-of-arrays kernel's 0.8).
//
// How: row r of matrix e, three values at 9e + 3r, is loaded as one 4-lane vector whose fourth
// lane is the next row's first value; a 4×4 transpose of the row vectors of four matrices gives
// their elements (r, 0), (r, 1) and (r, 2) as three vectors (the fourth, the spare lanes, is not
// formed). The last row of a group is loaded from one value earlier and shifted, so that no load
// reads past the group. Storing runs the other way, in ascending addresses so that each row's
// spare lane is overwritten by the next row's first value; the group's last row is stored as its
// three values only, so that no store writes past the group.
#pragma once

#include "../matrix.hpp"
#include "always_inline.hpp"

#include <cstddef>
#include <type_traits>

#if defined(__SSE2__) || defined(__AVX__)
#include <immintrin.h>
#endif

namespace orient::batch::detail {

/// Matrices per group moved in registers for T on this target; 0 where there is no such form
/// (the element-by-element copy serves).
template<class T>
inline constexpr std::size_t matrix_elements_group =
#if defined(__AVX__)
    std::is_same_v<T, float> ? 8 :
#elif defined(__SSE2__)
    std::is_same_v<T, float> ? 4 :
#endif
#if defined(__AVX2__)
    std::is_same_v<T, double> ? 4
                              :
#endif
                              0;

#if defined(__SSE2__)

/// Rows r of four matrices (v0..v3, each (a(r,0), a(r,1), a(r,2), spare)) into the elements
/// (r, 0), (r, 1), (r, 2) of the four, one vector each.
ORIENT_BATCH_ALWAYS_INLINE void rows_to_elements(__m128 v0, __m128 v1, __m128 v2, __m128 v3,
                                                 __m128& c0, __m128& c1, __m128& c2) {
    const __m128 t0 = _mm_unpacklo_ps(v0, v1), t1 = _mm_unpacklo_ps(v2, v3);
    const __m128 t2 = _mm_unpackhi_ps(v0, v1), t3 = _mm_unpackhi_ps(v2, v3);
    c0 = _mm_movelh_ps(t0, t1), c1 = _mm_movehl_ps(t1, t0), c2 = _mm_movelh_ps(t2, t3);
}

/// The inverse: elements (r, 0), (r, 1), (r, 2) of four matrices into their rows r (the spare
/// lane holds a copy of element (r, 2)).
ORIENT_BATCH_ALWAYS_INLINE void elements_to_rows(__m128 c0, __m128 c1, __m128 c2, __m128& v0,
                                                 __m128& v1, __m128& v2, __m128& v3) {
    const __m128 t0 = _mm_unpacklo_ps(c0, c1), t1 = _mm_unpackhi_ps(c0, c1);
    const __m128 t2 = _mm_unpacklo_ps(c2, c2), t3 = _mm_unpackhi_ps(c2, c2);
    v0 = _mm_movelh_ps(t0, t2), v1 = _mm_movehl_ps(t2, t0);
    v2 = _mm_movelh_ps(t1, t3), v3 = _mm_movehl_ps(t3, t1);
}

/// The three values at p as a vector, read from p − 1 to p + 2 (p − 1 inside the same array) and
/// shifted down one lane: a group's last row, without reading past it.
ORIENT_BATCH_ALWAYS_INLINE __m128 load_last_row(const float* p) {
    const __m128 v = _mm_loadu_ps(p - 1);
    return _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 2, 1));
}

/// The three first lanes of v at p (two values, then one).
ORIENT_BATCH_ALWAYS_INLINE void store_last_row(float* p, __m128 v) {
    _mm_storel_pi(reinterpret_cast<__m64*>(p), v);
    _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
}

#endif

#if defined(__AVX__)

/// rows_to_elements on both 128-bit halves (matrices 0–3 in the low half, 4–7 in the high).
ORIENT_BATCH_ALWAYS_INLINE void rows_to_elements(__m256 v0, __m256 v1, __m256 v2, __m256 v3,
                                                 __m256& c0, __m256& c1, __m256& c2) {
    const __m256 t0 = _mm256_unpacklo_ps(v0, v1), t1 = _mm256_unpacklo_ps(v2, v3);
    const __m256 t2 = _mm256_unpackhi_ps(v0, v1), t3 = _mm256_unpackhi_ps(v2, v3);
    c0 = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0));
    c1 = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
    c2 = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0));
}

ORIENT_BATCH_ALWAYS_INLINE void elements_to_rows(__m256 c0, __m256 c1, __m256 c2, __m256& v0,
                                                 __m256& v1, __m256& v2, __m256& v3) {
    const __m256 t0 = _mm256_unpacklo_ps(c0, c1), t1 = _mm256_unpackhi_ps(c0, c1);
    const __m256 t2 = _mm256_unpacklo_ps(c2, c2), t3 = _mm256_unpackhi_ps(c2, c2);
    v0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    v1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    v2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    v3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}

/// Row vectors of matrices e (low half) and e + 4 (high half) from their first values lo, hi.
ORIENT_BATCH_ALWAYS_INLINE __m256 load_row_pair(const float* lo, const float* hi) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
}

#endif

#if defined(__AVX2__)

/// rows_to_elements for double: four matrices' rows r (each (a(r,0), a(r,1), a(r,2), spare)).
ORIENT_BATCH_ALWAYS_INLINE void rows_to_elements(__m256d v0, __m256d v1, __m256d v2, __m256d v3,
                                                 __m256d& c0, __m256d& c1, __m256d& c2) {
    const __m256d t0 = _mm256_unpacklo_pd(v0, v1), t1 = _mm256_unpackhi_pd(v0, v1);
    const __m256d t2 = _mm256_unpacklo_pd(v2, v3), t3 = _mm256_unpackhi_pd(v2, v3);
    c0 = _mm256_permute2f128_pd(t0, t2, 0x20);
    c1 = _mm256_permute2f128_pd(t1, t3, 0x20);
    c2 = _mm256_permute2f128_pd(t0, t2, 0x31);
}

ORIENT_BATCH_ALWAYS_INLINE void elements_to_rows(__m256d c0, __m256d c1, __m256d c2, __m256d& v0,
                                                 __m256d& v1, __m256d& v2, __m256d& v3) {
    const __m256d t0 = _mm256_unpacklo_pd(c0, c1), t1 = _mm256_unpackhi_pd(c0, c1);
    const __m256d t2 = _mm256_unpacklo_pd(c2, c2), t3 = _mm256_unpackhi_pd(c2, c2);
    v0 = _mm256_permute2f128_pd(t0, t2, 0x20);
    v1 = _mm256_permute2f128_pd(t1, t3, 0x20);
    v2 = _mm256_permute2f128_pd(t0, t2, 0x31);
    v3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

ORIENT_BATCH_ALWAYS_INLINE __m256d load_last_row(const double* p) {
    return _mm256_permute4x64_pd(_mm256_loadu_pd(p - 1), _MM_SHUFFLE(3, 3, 2, 1));
}

ORIENT_BATCH_ALWAYS_INLINE void store_last_row(double* p, __m256d v) {
    _mm_storeu_pd(p, _mm256_castpd256_pd128(v));
    _mm_store_sd(p + 2, _mm256_extractf128_pd(v, 1));
}

#endif

/// Elements of a[0, n) into m[k][0, n) (m[3r + c] holding element (r, c)), for the whole groups
/// of matrix_elements_group<T> matrices at the front; returns how many matrices it moved (a
/// multiple of the group; 0 where T has no register form). m[k] aligned to the vector size.
template<class T>
ORIENT_BATCH_ALWAYS_INLINE std::size_t load_matrix_elements(const Mat3<T>* a, std::size_t n,
                                                            T* const* m) {
    constexpr std::size_t g = matrix_elements_group<T>;
    if constexpr (g == 0) {
        (void)a, (void)n, (void)m;
        return 0;
    } else {
        static_assert(sizeof(Mat3<T>) == 9 * sizeof(T), "Mat3<T> is nine values, no padding");
        const T* p = reinterpret_cast<const T*>(a);
        std::size_t e = 0;
        for (; e + g <= n; e += g, p += 9 * g) {
#if defined(__AVX__)
            if constexpr (std::is_same_v<T, float>) {
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r) {
                    const float* q = p + 3 * r;
                    const __m256 v0 = load_row_pair(q, q + 36), v1 = load_row_pair(q + 9, q + 45),
                                 v2 = load_row_pair(q + 18, q + 54);
                    const __m256 v3 =
                        r < 2 ? load_row_pair(q + 27, q + 63)
                              : _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(q + 27)),
                                                     load_last_row(q + 63), 1);
                    __m256 c0, c1, c2;
                    rows_to_elements(v0, v1, v2, v3, c0, c1, c2);
                    _mm256_store_ps(m[3 * r] + e, c0);
                    _mm256_store_ps(m[3 * r + 1] + e, c1);
                    _mm256_store_ps(m[3 * r + 2] + e, c2);
                }
            }
#elif defined(__SSE2__)
            if constexpr (std::is_same_v<T, float>) {
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r) {
                    const float* q = p + 3 * r;
                    const __m128 v3 = r < 2 ? _mm_loadu_ps(q + 27) : load_last_row(q + 27);
                    __m128 c0, c1, c2;
                    rows_to_elements(_mm_loadu_ps(q), _mm_loadu_ps(q + 9), _mm_loadu_ps(q + 18), v3,
                                     c0, c1, c2);
                    _mm_store_ps(m[3 * r] + e, c0);
                    _mm_store_ps(m[3 * r + 1] + e, c1);
                    _mm_store_ps(m[3 * r + 2] + e, c2);
                }
            }
#endif
#if defined(__AVX2__)
            if constexpr (std::is_same_v<T, double>) {
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r) {
                    const double* q = p + 3 * r;
                    const __m256d v3 = r < 2 ? _mm256_loadu_pd(q + 27) : load_last_row(q + 27);
                    __m256d c0, c1, c2;
                    rows_to_elements(_mm256_loadu_pd(q), _mm256_loadu_pd(q + 9),
                                     _mm256_loadu_pd(q + 18), v3, c0, c1, c2);
                    _mm256_store_pd(m[3 * r] + e, c0);
                    _mm256_store_pd(m[3 * r + 1] + e, c1);
                    _mm256_store_pd(m[3 * r + 2] + e, c2);
                }
            }
#endif
        }
        return e;
    }
}

/// The inverse of load_matrix_elements: m[k][0, n) into the matrices a[0, n), for the whole
/// groups at the front; returns how many matrices it wrote. Writes nothing outside a[0, that).
template<class T>
ORIENT_BATCH_ALWAYS_INLINE std::size_t store_matrix_elements(const T* const* m, std::size_t n,
                                                             Mat3<T>* a) {
    constexpr std::size_t g = matrix_elements_group<T>;
    if constexpr (g == 0) {
        (void)a, (void)n, (void)m;
        return 0;
    } else {
        static_assert(sizeof(Mat3<T>) == 9 * sizeof(T), "Mat3<T> is nine values, no padding");
        T* p = reinterpret_cast<T*>(a);
        std::size_t e = 0;
        for (; e + g <= n; e += g, p += 9 * g) {
#if defined(__AVX__)
            if constexpr (std::is_same_v<T, float>) {
                __m256 v[3][4];
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r)
                    elements_to_rows(_mm256_load_ps(m[3 * r] + e), _mm256_load_ps(m[3 * r + 1] + e),
                                     _mm256_load_ps(m[3 * r + 2] + e), v[r][0], v[r][1], v[r][2],
                                     v[r][3]);
                // Matrix j (j < 4: low halves of v[·][j]; j ≥ 4: high halves of v[·][j − 4]), rows
                // in order: ascending addresses.
                ORIENT_BATCH_UNROLLED
                for (int j = 0; j < 8; ++j) {
                    float* q = p + 9 * j;
                    ORIENT_BATCH_UNROLLED
                    for (int r = 0; r < 3; ++r) {
                        const __m128 row = j < 4 ? _mm256_castps256_ps128(v[r][j])
                                                 : _mm256_extractf128_ps(v[r][j - 4], 1);
                        if (j == 7 && r == 2)
                            store_last_row(q + 6, row);
                        else
                            _mm_storeu_ps(q + 3 * r, row);
                    }
                }
            }
#elif defined(__SSE2__)
            if constexpr (std::is_same_v<T, float>) {
                __m128 v[3][4];
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r)
                    elements_to_rows(_mm_load_ps(m[3 * r] + e), _mm_load_ps(m[3 * r + 1] + e),
                                     _mm_load_ps(m[3 * r + 2] + e), v[r][0], v[r][1], v[r][2],
                                     v[r][3]);
                ORIENT_BATCH_UNROLLED
                for (int j = 0; j < 4; ++j)
                    ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r) {
                    if (j == 3 && r == 2)
                        store_last_row(p + 9 * j + 6, v[r][j]);
                    else
                        _mm_storeu_ps(p + 9 * j + 3 * r, v[r][j]);
                }
            }
#endif
#if defined(__AVX2__)
            if constexpr (std::is_same_v<T, double>) {
                __m256d v[3][4];
                ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r)
                    elements_to_rows(_mm256_load_pd(m[3 * r] + e), _mm256_load_pd(m[3 * r + 1] + e),
                                     _mm256_load_pd(m[3 * r + 2] + e), v[r][0], v[r][1], v[r][2],
                                     v[r][3]);
                ORIENT_BATCH_UNROLLED
                for (int j = 0; j < 4; ++j)
                    ORIENT_BATCH_UNROLLED
                for (int r = 0; r < 3; ++r) {
                    if (j == 3 && r == 2)
                        store_last_row(p + 9 * j + 6, v[r][j]);
                    else
                        _mm256_storeu_pd(p + 9 * j + 3 * r, v[r][j]);
                }
            }
#endif
        }
        return e;
    }
}

} // namespace orient::batch::detail
