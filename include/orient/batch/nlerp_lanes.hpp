// orient/batch/nlerp_lanes.hpp: the batch nlerp of float component arrays with one t (neither 0
// nor 1) in SIMD registers on AVX targets without AVX-512 (8 lanes): the kernel of
// detail::NlerpInteriorElement with its normalisation taken by the vector square root and
// division instructions, n_k / √|n|² as the scalar nlerp divides.
//
// Why: std::sqrt may set errno, so GCC (without -fno-math-errno, which a library cannot impose)
// keeps every square root of a loop scalar and does not vectorise the loop; the other batch
// kernels therefore take 1/√ by orient/batch/inverse_sqrt.hpp's Newton iteration and multiply,
// fourteen multiplications and multiply-adds per element on the two pipes that also carry the
// blend's sixteen. Here the square root and the four quotients run in the divider beside them.
// Measured on this project's machine (Zen 5), float, structure of arrays, cycles per element from
// 64 to 256 elements (in L1), in-process minima of four runs, x86-64-v3 (AVX2, FMA): the element
// loop 2.23–2.32, this kernel 1.81–1.88 (n·(1/√|n|²) by one quotient and four products: 1.61–1.66,
// but up to 2 ulp from the scalar nlerp). Not on AVX-512 targets: there the compiler's 16-lane
// Newton loop measured as fast (1.1–1.6 cycles either way: at 16 lanes the divider bounds), and
// 8 lanes with the divider slower (1.6–2.1).
//
// Values: the blend and its squared norm as the element kernel computes them (orient::dot's order
// for the path, never fused; (1 − t)·a + u·b and |n|² by multiply_add, fused where
// multiply_add_fuses<float>), then each component divided by the correctly rounded √|n|², as
// orient::normalize divides: within 1.5 ulp per component of the scalar nlerp, as the element
// kernel (tests/batch_nlerp_lanes_test.cpp; over 200,000 random pairs per t, 0.006–0.015 % of
// the elements differ by more than 1 ulp, 0.01–0.05 % for the element kernel). Every element is
// computed by the same instructions wherever it lies in the array: the elements after the last
// full vector are copied into one padded vector and computed with it.
#pragma once

#include "always_inline.hpp"
#include "multiply_add.hpp"

#include <cstddef>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace orient::batch::detail {

#if defined(__AVX__) && !defined(__AVX512F__)

/// The lane operations of the nlerp kernel below, AVX: 8 floats.
struct NlerpLanes {
    using V = __m256;
    static constexpr std::size_t width = 8;
    static V load(const float* p) { return _mm256_loadu_ps(p); }
    static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
    static V broadcast(float x) { return _mm256_set1_ps(x); }
    static V add(V a, V b) { return _mm256_add_ps(a, b); }
    static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static V mul_add(V a, V b, V c) {
#if defined(__FMA__)
        if constexpr (multiply_add_fuses<float>) return _mm256_fmadd_ps(a, b, c);
#endif
        return _mm256_add_ps(_mm256_mul_ps(a, b), c);
    }
    static V sqrt(V x) {
        return _mm256_sqrt_ps(x);
    }
    static V div(V a, V b) {
        return _mm256_div_ps(a, b);
    }
    /// t negated in the lanes where d < 0: by the sign bit of d + 0 (+0 for d = −0, as `d < 0`
    /// is false there; for NaN d the lane is meaningless either way).
    static V negate_where_negative(V t, V d) {
        const V sign = _mm256_and_ps(_mm256_add_ps(d, _mm256_setzero_ps()), _mm256_set1_ps(-0.0f));
        return _mm256_xor_ps(t, sign);
    }
};

#endif

/// Whether this target has the lanes of nlerp_interior_lanes.
inline constexpr bool nlerp_lanes_available =
#if defined(__AVX__) && !defined(__AVX512F__)
    true;
#else
    false;
#endif

#if defined(__AVX__) && !defined(__AVX512F__)

/// Elements [i, i + width) of nlerp_interior_lanes.
ORIENT_BATCH_ALWAYS_INLINE void
nlerp_interior_vector(const float* ax, const float* ay, const float* az, const float* aw,
                      const float* bx, const float* by, const float* bz, const float* bw,
                      std::size_t i, NlerpLanes::V t, NlerpLanes::V s, float* ox, float* oy,
                      float* oz, float* ow) {
    using L = NlerpLanes;
    const L::V Ax = L::load(ax + i), Ay = L::load(ay + i), Az = L::load(az + i),
               Aw = L::load(aw + i);
    const L::V Bx = L::load(bx + i), By = L::load(by + i), Bz = L::load(bz + i),
               Bw = L::load(bw + i);
    // orient::dot(a, b), unfused, in its order: the path's sign as the scalar nlerp rounds it.
    const L::V d =
        L::add(L::add(L::add(L::mul(Ax, Bx), L::mul(Ay, By)), L::mul(Az, Bz)), L::mul(Aw, Bw));
    const L::V u = L::negate_where_negative(t, d);
    const L::V nx = L::mul_add(Bx, u, L::mul(Ax, s)), ny = L::mul_add(By, u, L::mul(Ay, s)),
               nz = L::mul_add(Bz, u, L::mul(Az, s)), nw = L::mul_add(Bw, u, L::mul(Aw, s));
    // fused_squared_norm's order.
    const L::V n2 = L::mul_add(nw, nw, L::mul_add(nz, nz, L::mul_add(ny, ny, L::mul(nx, nx))));
    const L::V norm = L::sqrt(n2);
    L::store(ox + i, L::div(nx, norm)), L::store(oy + i, L::div(ny, norm));
    L::store(oz + i, L::div(nz, norm)), L::store(ow + i, L::div(nw, norm));
}

/// o = nlerp(a, b, t), shortest path, over [0, n) of component arrays, for one t that is neither
/// 0 nor 1 (batch::nlerp takes the end points elsewhere). Unit a, b (as the element kernel; a
/// zero blend gives NaN here). Outputs may be the inputs exactly (each vector is read before it is
/// written), or not overlap them.
inline void nlerp_interior_lanes(const float* ax, const float* ay, const float* az, const float* aw,
                                 const float* bx, const float* by, const float* bz, const float* bw,
                                 float t_, std::size_t n, float* ox, float* oy, float* oz,
                                 float* ow) {
    using L = NlerpLanes;
    constexpr std::size_t W = L::width;
    const L::V t = L::broadcast(t_), s = L::broadcast(1.0f - t_);
    std::size_t i = 0;
    for (; i + W <= n; i += W)
        nlerp_interior_vector(ax, ay, az, aw, bx, by, bz, bw, i, t, s, ox, oy, oz, ow);
    if (i == n) return;
    // The last n − i elements in one vector, the spare lanes identities.
    float p[12][W];
    for (auto& row : p)
        for (float& v : row)
            v = 0.0f;
    for (std::size_t k = 0; k < W; ++k)
        p[3][k] = p[7][k] = 1.0f;
    const float* in[8] = {ax, ay, az, aw, bx, by, bz, bw};
    for (int c = 0; c < 8; ++c)
        for (std::size_t k = 0; i + k < n; ++k)
            p[c][k] = in[c][i + k];
    nlerp_interior_vector(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], 0, t, s, p[8], p[9],
                          p[10], p[11]);
    float* out[4] = {ox, oy, oz, ow};
    for (int c = 0; c < 4; ++c)
        for (std::size_t k = 0; i + k < n; ++k)
            out[c][i + k] = p[8 + c][k];
}

#endif

} // namespace orient::batch::detail
