// tests/support/orient_test.hpp: what orient's tests share: the scalar types every generic test
// instantiates, a 50-digit reference type, and comparison of rotations as rotations.
#pragma once

#include <orient/orient.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <gtest/gtest.h>

#include <random>

namespace orient::test {

using quad = boost::multiprecision::cpp_bin_float_quad;
/// The reference precision: 50 decimal digits, expression templates off (orient needs et_off).
using Ref = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<50>,
                                          boost::multiprecision::et_off>;

/// True in the AddressSanitizer build (CI's Debug build), where 50-digit references run ~30×
/// slower: long sweeps use `sweep_count` to keep CI's time bounded (the same code is tested).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif
#else
inline constexpr bool sanitized = false;
#endif

/// n in the optimised build; n/divisor (at least 1) under the sanitizers. Sweeps that pay for a
/// 50-digit reference per case (about a millisecond each under the sanitizers) pass a larger
/// divisor: there the sanitizers check memory and undefined behaviour, and the optimised build
/// measures the accuracy over the full sweep.
constexpr int sweep_count(int n, int divisor = 8) {
    return sanitized ? (n / divisor > 0 ? n / divisor : 1) : n;
}

/// The four scalars every generic test runs on.
using Scalars = ::testing::Types<float, double, long double, quad>;

template<class To, class From>
Quat<To> quat_cast(const Quat<From>& q) {
    return Quat<To>::from_xyzw(To(q.x), To(q.y), To(q.z), To(q.w));
}

/// The backward-error bound of a conversion in units of ε: 4 for float, double and long double,
/// whose sin, cos and atan2 are accurate to an ulp. Boost's elementary functions for
/// cpp_bin_float_quad are not (measured here: atan2 up to 6.4 ulp, sin up to 9.5 ulp), so the
/// bound for Boost types is 16.
template<class T>
constexpr double conversion_bound() {
    return std::is_floating_point_v<T> ? 4.0 : 16.0;
}

/// Geodesic angle between two rotations, computed in 50 digits after exact widening, in units of
/// T's epsilon. Inputs are normalised in 50 digits first, so this measures the rotations they
/// stand for, not their norms.
template<class T>
double error_in_eps(const Quat<T>& a, const Quat<T>& b) {
    const Quat<Ref> ra = normalize(quat_cast<Ref>(a)), rb = normalize(quat_cast<Ref>(b));
    return static_cast<double>(angle_between(ra, rb) / Ref(epsilon<T>()));
}

/// Uniformly distributed random unit quaternions (normalised 4D Gaussian), seeded: independent of
/// orient's own random_rotation.
class RandomQuats {
public:
    explicit RandomQuats(std::uint64_t seed) : gen_(seed) {}
    template<class T = double>
    Quat<T> next() {
        std::normal_distribution<double> n;
        for (;;) {
            const double x = n(gen_), y = n(gen_), z = n(gen_), w = n(gen_);
            const double s = std::sqrt(x * x + y * y + z * z + w * w);
            if (s > 1e-3)
                return normalize(Quat<T>::from_xyzw(T(x / s), T(y / s), T(z / s), T(w / s)));
        }
    }
    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(gen_);
    }
    std::mt19937_64& engine() { return gen_; }

private:
    std::mt19937_64 gen_;
};

/// Largest |a_i − b_i| over the three components.
template<class T>
T max_abs_diff(const Vec3<T>& a, const Vec3<T>& b) {
    return max_abs(a - b);
}

/// Largest |a(r, c) − b(r, c)| over the nine entries.
template<class T>
T max_abs_diff(const Mat3<T>& a, const Mat3<T>& b) {
    using std::abs;
    T d(0);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (abs(a(r, c) - b(r, c)) > d) d = abs(a(r, c) - b(r, c));
    return d;
}

/// Largest |a(r, c) − b(r, c)| over the sixteen entries.
template<class T>
T max_abs_diff(const Mat4<T>& a, const Mat4<T>& b) {
    using std::abs;
    T d(0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (abs(a(r, c) - b(r, c)) > d) d = abs(a(r, c) - b(r, c));
    return d;
}

/// Largest |a_i − b_i| over the four components (no q ≡ −q: compares representatives).
template<class T>
T max_abs_diff(const Quat<T>& a, const Quat<T>& b) {
    return max_abs(a - b);
}

} // namespace orient::test

/// Asserts that two quaternions are the same rotation within `eps_units` of T's epsilon.
#define EXPECT_SAME_ROTATION(a, b, eps_units)                                                      \
    EXPECT_LE(::orient::test::error_in_eps((a), (b)), (eps_units)) << (a) << " vs " << (b)
