// orient/scalar.hpp: what orient needs of a scalar type, and its constants.
//
// orient is generic over the scalar T: float, double, long double and Boost.Multiprecision types
// (cpp_bin_float_quad, or any `number<..., et_off>`) all work. Every math call inside orient goes
// through argument-dependent lookup (`using std::sin; sin(x)`), so a user's own type works when
// it provides sqrt, sin, cos, atan2, exp, log, abs and std::numeric_limits.
//
// Expression-template number types (Boost's default `et_on`) are not supported: use `et_off`
// (cpp_bin_float_quad is already et_off).
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

/// ORIENT_COLD marks the rare path of a function (huge, tiny, degenerate or invalid input, a
/// throw): kept out of line and laid out away from the common code (GCC, clang), so that the
/// common path stays small enough to be inlined into the caller's loop.
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_COLD [[gnu::cold, gnu::noinline]]
#else
#define ORIENT_COLD
#endif

namespace orient {

/// A scalar orient can compute with: a floating-point-like type with numeric_limits.
template<class T>
concept Scalar = std::numeric_limits<T>::is_specialized && !std::numeric_limits<T>::is_integer &&
                 requires(T a, T b) {
    { a + b } -> std::convertible_to<T>;
    { a* b } -> std::convertible_to<T>;
    { a / b } -> std::convertible_to<T>;
    { a < b } -> std::convertible_to<bool>;
};

/// Machine epsilon of T (the gap between 1 and the next larger T).
template<Scalar T>
inline T epsilon() {
    return std::numeric_limits<T>::epsilon();
}

/// π in full precision of T. Built-in types round a long double literal; other types (quad,
/// 50-digit Boost types) add three long double parts, π = hi + mid + lo to about 190 bits, so π is
/// correctly rounded for any type up to that precision (4·atan(1) would be off by a few ulps).
template<Scalar T>
inline T pi() {
    constexpr long double hi = 0xc.90fdaa22168c235p-2L;
    if constexpr (std::is_floating_point_v<T>) {
        return static_cast<T>(hi);
    } else {
        constexpr long double mid = -0xe.ce675d1fc8f8cbbp-68L, lo = -0xb.7ed8fbbacc19c6p-133L;
        static const T value = T(hi) + (T(mid) + T(lo));
        return value;
    }
}

/// π/2 in full precision of T.
template<Scalar T>
inline T half_pi() {
    return pi<T>() / T(2);
}

/// 2π in full precision of T.
template<Scalar T>
inline T two_pi() {
    return pi<T>() * T(2);
}

/// Degrees to radians: `deg(90.0) == π/2`. The C++ API takes radians everywhere; this is the
/// explicit helper for angles written in degrees.
template<Scalar T>
inline T deg(T degrees) {
    return degrees * (pi<T>() / T(180));
}

/// Radians to degrees.
template<Scalar T>
inline T to_degrees(T radians) {
    return radians * (T(180) / pi<T>());
}

/// True when x is neither NaN nor ±∞ (works for any Scalar through ADL-free comparisons).
template<Scalar T>
inline bool is_finite(const T& x) {
    // x - x is NaN for ±∞ and NaN, 0 otherwise; NaN compares unequal to itself.
    const T d = x - x;
    return d == d;
}

/// Wraps an angle into (−π, π] (the remainder modulo 2π as rounded in T). Exact for angles
/// already in range; any finite angle, however large, lands in range (fmod is exact, where
/// a − 2π·floor(a/2π) loses every digit beyond about 1e7 in float). NaN or ±∞ give NaN.
template<Scalar T>
inline T wrap_angle(T a) {
    using std::fmod;
    const T p = pi<T>();
    if (a > -p && a <= p) return a;
    const T tp = two_pi<T>();
    a = fmod(a, tp); // exactly a − n·2π, |a| < 2π, the sign of a
    if (a <= -p) a += tp;
    if (a > p) a -= tp;
    // a − 2π for a just above π can round to −π exactly; −π is +π's alias.
    if (a <= -p) a = p;
    return a;
}

namespace detail {
/// 2^k, exactly, for a built-in floating-point type (k within its normal range), usable in a
/// constant expression.
template<class T>
constexpr T power_of_two(int k) {
    T r(1), b = k < 0 ? T(0.5) : T(2);
    for (int n = k < 0 ? -k : k; n > 0; n >>= 1) {
        if (n & 1) r *= b;
        if (n > 1) b *= b;
    }
    return r;
}

/// The range [lo, hi] of the largest absolute component m of a vector (at most four components)
/// whose squares can be summed directly with neither overflow nor a loss of accuracy to
/// underflow: lo ≥ sqrt(min)/ε, hi ≤ sqrt(max)/4. Built-in types use the powers of two
/// lo = 2^⌈(min_exponent − 1)/2⌉ / ε and hi = 2^(⌊(max_exponent − 1)/2⌋ − 2), constants with no
/// run-time initialisation; other types compute the bounds once.
template<Scalar T>
struct SafeSquares {
    static T lo() {
        if constexpr (std::is_floating_point_v<T>) {
            using L = std::numeric_limits<T>;
            constexpr int e = -((1 - L::min_exponent) / 2) + (L::digits - 1);
            constexpr T v = power_of_two<T>(e);
            return v;
        } else {
            using std::sqrt;
            static const T v =
                sqrt(std::numeric_limits<T>::min()) / std::numeric_limits<T>::epsilon();
            return v;
        }
    }
    static T hi() {
        if constexpr (std::is_floating_point_v<T>) {
            using L = std::numeric_limits<T>;
            constexpr T v = power_of_two<T>((L::max_exponent - 1) / 2 - 2);
            return v;
        } else {
            using std::sqrt;
            static const T v = sqrt(std::numeric_limits<T>::max()) / T(4);
            return v;
        }
    }
};

/// True when a vector whose largest absolute component is m can be squared and summed directly
/// (at most four terms): lo ≤ m ≤ hi of SafeSquares. Outside that range norms rescale first.
template<Scalar T>
inline bool squares_are_safe(const T& m) {
    return m >= SafeSquares<T>::lo() && m <= SafeSquares<T>::hi();
}

/// True when n2, the directly summed squares of a vector of at most four components, lies in
/// [4·lo², hi²]: then its largest component m (m² ≤ n2 ≤ 4m²) is in [lo, hi], so n2 is accurate
/// and its square root is the norm. False for NaN and ±∞ (overflowed squares). This is the check
/// the norms make, after the squares they need anyway.
template<Scalar T>
inline bool squared_norm_is_safe(const T& n2) {
    const T lo = SafeSquares<T>::lo(), hi = SafeSquares<T>::hi();
    return n2 >= T(4) * (lo * lo) && n2 <= hi * hi;
}

/// The unsigned integer of T's width (float, double): for decisions on a number's bits.
template<class T>
using BitsOf = std::conditional_t<std::is_same_v<T, float>, std::uint32_t, std::uint64_t>;

/// squared_norm_is_safe(n2), for a branch in scalar code. For float and double it is decided on
/// n2's bits: the same answer for every n2, signed zeros, infinities and NaNs included (the bits
/// of non-negative floating-point numbers order as their values; −0, negative numbers and NaNs
/// fall outside the range as unsigned integers), in one integer comparison where
/// squared_norm_is_safe makes two in the floating-point unit, which bounds the speed of such
/// code (nlerp, measured: float 3.04 → 2.73 ns per element). Other types: squared_norm_is_safe.
/// Vectorised loops keep squared_norm_is_safe, whose comparisons vectorise.
template<Scalar T>
inline bool squared_norm_is_safe_for_branch(const T& n2) {
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
        using Bits = BitsOf<T>;
        const T lo = SafeSquares<T>::lo(), hi = SafeSquares<T>::hi();
        const Bits first = std::bit_cast<Bits>(T(4) * (lo * lo)),
                   last = std::bit_cast<Bits>(hi * hi);
        return Bits(std::bit_cast<Bits>(n2) - first) <= Bits(last - first);
    } else {
        return squared_norm_is_safe(n2);
    }
}

} // namespace detail

/// Square of x.
template<Scalar T>
inline T square(const T& x) {
    return x * x;
}

namespace literals {
/// `90.0_deg` is π/2 in double. Only for double; use `deg<T>(x)` for other scalars.
constexpr double operator""_deg(long double degrees) {
    return static_cast<double>(degrees * 3.141592653589793238462643383279502884197L / 180.0L);
}
constexpr double operator""_deg(unsigned long long degrees) {
    return static_cast<double>(static_cast<long double>(degrees) *
                               3.141592653589793238462643383279502884197L / 180.0L);
}
} // namespace literals

} // namespace orient
