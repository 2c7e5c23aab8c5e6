// orient/detail/quat_lanes.hpp: a quaternion of float or double as one SIMD value of four lanes
// (x, y, z, w), for scalar functions whose work is the same on every component (nlerp's blend,
// its squared norm and its division).
//
// Each lane rounds as the scalar expression on that component does, and the horizontal sums are
// ((x + y) + z) + w (ordered_sum: orient::dot's order) or (x + z) + (y + w) (pairwise_sum:
// orient::detail::pairwise_dot's) in every form: so the lanes give the same bits as the scalar
// code they replace, which is what targets without them run.
// - float: SSE (every x86-64 target).
// - double: AVX where the target has it, else SSE2's two halves.
// quat_lanes_available<T> is false for other types and targets (the callers' scalar code runs).
#pragma once

#include "../quaternion.hpp"

#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace orient::detail {

/// Whether QuatLanes<T> exists for T on this target.
template<class T>
inline constexpr bool quat_lanes_available =
#if defined(__SSE2__)
    std::is_same_v<T, float> || std::is_same_v<T, double>;
#else
    false;
#endif

#if defined(__SSE2__)

template<class T>
struct QuatLanes;

// The loads and stores take the four components as one array from &q.x.
static_assert(sizeof(Quat<float>) == 4 * sizeof(float) && std::is_standard_layout_v<Quat<float>>);
static_assert(sizeof(Quat<double>) == 4 * sizeof(double) &&
              std::is_standard_layout_v<Quat<double>>);

/// Four floats in one SSE register.
template<>
struct QuatLanes<float> {
    __m128 v;
    static QuatLanes load(const Quat<float>& q) { return {_mm_loadu_ps(&q.x)}; }
    static QuatLanes broadcast(float s) { return {_mm_set1_ps(s)}; }
    /// √s in every lane (the instruction: std::sqrt's value, without its errno check).
    static QuatLanes broadcast_sqrt(float s) { return {_mm_sqrt_ps(_mm_set1_ps(s))}; }
    Quat<float> store() const {
        Quat<float> q;
        _mm_storeu_ps(&q.x, v);
        return q;
    }
    friend QuatLanes operator*(QuatLanes a, QuatLanes b) { return {_mm_mul_ps(a.v, b.v)}; }
    friend QuatLanes operator+(QuatLanes a, QuatLanes b) { return {_mm_add_ps(a.v, b.v)}; }
    friend QuatLanes operator/(QuatLanes a, QuatLanes b) { return {_mm_div_ps(a.v, b.v)}; }
    /// ((x + y) + z) + w: orient::dot's order.
    float ordered_sum() const {
        const float x = _mm_cvtss_f32(v), y = _mm_cvtss_f32(_mm_shuffle_ps(v, v, 1));
        const float z = _mm_cvtss_f32(_mm_movehl_ps(v, v)),
                    w = _mm_cvtss_f32(_mm_shuffle_ps(v, v, 3));
        return ((x + y) + z) + w;
    }
    /// (x + z) + (y + w).
    float pairwise_sum() const {
        const __m128 s = _mm_add_ps(v, _mm_movehl_ps(v, v)); // (x + z, y + w, ..)
        return _mm_cvtss_f32(_mm_add_ss(s, _mm_shuffle_ps(s, s, 1)));
    }
};

/// ((x + y) + z) + w of the halves (x, y) and (z, w).
inline double ordered_sum_of_halves(__m128d xy, __m128d zw) {
    return ((_mm_cvtsd_f64(xy) + _mm_cvtsd_f64(_mm_unpackhi_pd(xy, xy))) + _mm_cvtsd_f64(zw)) +
           _mm_cvtsd_f64(_mm_unpackhi_pd(zw, zw));
}
/// (x + z) + (y + w) of the halves (x, y) and (z, w).
inline double pairwise_sum_of_halves(__m128d xy, __m128d zw) {
    const __m128d s = _mm_add_pd(xy, zw);
    return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

/// Four doubles: one AVX register, or two SSE2 halves (x, y) and (z, w).
template<>
struct QuatLanes<double> {
#if defined(__AVX__)
    __m256d v;
    static QuatLanes load(const Quat<double>& q) {
        return {_mm256_loadu_pd(&q.x)};
    }
    static QuatLanes broadcast(double s) {
        return {_mm256_set1_pd(s)};
    }
    static QuatLanes broadcast_sqrt(double s) {
        return {_mm256_sqrt_pd(_mm256_set1_pd(s))};
    }
    Quat<double> store() const {
        Quat<double> q;
        _mm256_storeu_pd(&q.x, v);
        return q;
    }
    friend QuatLanes operator*(QuatLanes a, QuatLanes b) {
        return {_mm256_mul_pd(a.v, b.v)};
    }
    friend QuatLanes operator+(QuatLanes a, QuatLanes b) {
        return {_mm256_add_pd(a.v, b.v)};
    }
    friend QuatLanes operator/(QuatLanes a, QuatLanes b) {
        return {_mm256_div_pd(a.v, b.v)};
    }
    /// ((x + y) + z) + w: orient::dot's order.
    double ordered_sum() const {
        return ordered_sum_of_halves(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    }
    /// (x + z) + (y + w).
    double pairwise_sum() const {
        return pairwise_sum_of_halves(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
    }
#else
    __m128d xy, zw;
    static QuatLanes load(const Quat<double>& q) {
        return {_mm_loadu_pd(&q.x), _mm_loadu_pd(&q.z)};
    }
    static QuatLanes broadcast(double s) {
        return {_mm_set1_pd(s), _mm_set1_pd(s)};
    }
    static QuatLanes broadcast_sqrt(double s) {
        const __m128d r = _mm_sqrt_pd(_mm_set1_pd(s));
        return {r, r};
    }
    Quat<double> store() const {
        Quat<double> q;
        _mm_storeu_pd(&q.x, xy);
        _mm_storeu_pd(&q.z, zw);
        return q;
    }
    friend QuatLanes operator*(QuatLanes a, QuatLanes b) {
        return {_mm_mul_pd(a.xy, b.xy), _mm_mul_pd(a.zw, b.zw)};
    }
    friend QuatLanes operator+(QuatLanes a, QuatLanes b) {
        return {_mm_add_pd(a.xy, b.xy), _mm_add_pd(a.zw, b.zw)};
    }
    friend QuatLanes operator/(QuatLanes a, QuatLanes b) {
        return {_mm_div_pd(a.xy, b.xy), _mm_div_pd(a.zw, b.zw)};
    }
    /// ((x + y) + z) + w: orient::dot's order.
    double ordered_sum() const {
        return ordered_sum_of_halves(xy, zw);
    }
    /// (x + z) + (y + w).
    double pairwise_sum() const {
        return pairwise_sum_of_halves(xy, zw);
    }
#endif
};

#endif // __SSE2__

} // namespace orient::detail
