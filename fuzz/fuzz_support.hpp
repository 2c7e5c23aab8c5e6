// fuzz/fuzz_support.hpp: what every fuzz target shares: reading numbers from the fuzzer's bytes
// and checking properties. A violated property prints what failed and traps (__builtin_trap), so
// libFuzzer records the input as a crash; an exception other than the documented ones escapes
// LLVMFuzzerTestOneInput and aborts, which libFuzzer records too.
#pragma once

#include <orient/convert.hpp>

#include <fuzzer/FuzzedDataProvider.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string_view>

namespace orient::fuzz {

/// What a failing check prints besides its own message: the values under test. Set for a scope
/// with `Context` over a named callable that outlives it (nothing runs unless a check fails).
struct Context {
    template<class F>
    explicit Context(const F& f)
        : previous(current()), object(&f),
          print([](const void* o) { (*static_cast<const F*>(o))(); }) {
        current() = this;
    }
    ~Context() { current() = previous; }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    static Context*& current() {
        static Context* c = nullptr;
        return c;
    }
    Context* previous;
    const void* object;
    void (*print)(const void*);
};

[[noreturn]] inline void fail(const char* file, int line, const char* what) {
    std::fprintf(stderr, "property violated at %s:%d: %s\n", file, line, what);
    for (Context* c = Context::current(); c; c = c->previous)
        c->print(c->object);
    __builtin_trap();
}

/// Prints `what`, the values of the current Context, and traps when `ok` is false.
#define ORIENT_FUZZ_CHECK(ok, what)                                                                \
    do {                                                                                           \
        if (!(ok)) ::orient::fuzz::fail(__FILE__, __LINE__, what);                                 \
    } while (0)

/// Prints a named value in full precision (hex float and decimal).
inline void print_value(const char* name, long double x) {
    std::fprintf(stderr, "  %s = %La (%.21Lg)\n", name, x, x);
}
template<class T>
void print_quat(const char* name, const Quat<T>& q) {
    std::fprintf(stderr, "  %s (x, y, z | w):\n", name);
    print_value("x", q.x), print_value("y", q.y), print_value("z", q.z), print_value("w", q.w);
}

/// A message that says something: non-empty (every documented error carries one).
inline void check_message(const std::exception& e) {
    ORIENT_FUZZ_CHECK(e.what() != nullptr && std::strlen(e.what()) > 0, "error without message");
}

/// Any bit pattern of T (NaN, infinities, subnormals, −0 included).
template<class T>
T any_bits(FuzzedDataProvider& in) {
    if constexpr (std::is_same_v<T, float>) {
        return std::bit_cast<float>(in.ConsumeIntegral<std::uint32_t>());
    } else if constexpr (std::is_same_v<T, double>) {
        return std::bit_cast<double>(in.ConsumeIntegral<std::uint64_t>());
    } else {
        // long double (x87 80-bit): 10 meaningful bytes; the padding is left zero.
        unsigned char bytes[sizeof(long double)] = {};
        const std::uint64_t mantissa = in.ConsumeIntegral<std::uint64_t>();
        const std::uint16_t exponent = in.ConsumeIntegral<std::uint16_t>();
        std::memcpy(bytes, &mantissa, 8);
        std::memcpy(bytes + 8, &exponent, 2);
        long double x;
        std::memcpy(&x, bytes, sizeof x);
        return x;
    }
}

/// A number of T: a raw bit pattern, a special value, or a value of moderate size, as the
/// fuzzer's bytes choose (so that structured inputs are reached as often as garbage).
template<class T>
T any_number(FuzzedDataProvider& in) {
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
    case 0:
        return any_bits<T>(in);
    case 1: {
        constexpr T specials[] = {T(0),
                                  -T(0),
                                  T(1),
                                  -T(1),
                                  T(0.5),
                                  std::numeric_limits<T>::epsilon(),
                                  std::numeric_limits<T>::min(),
                                  std::numeric_limits<T>::denorm_min(),
                                  std::numeric_limits<T>::max(),
                                  -std::numeric_limits<T>::max(),
                                  std::numeric_limits<T>::infinity(),
                                  -std::numeric_limits<T>::infinity(),
                                  std::numeric_limits<T>::quiet_NaN(),
                                  T(3.14159265358979323846264338327950288L),
                                  T(1.57079632679489661923132169163975144L),
                                  T(6.28318530717958647692528676655900577L)};
        return specials[in.ConsumeIntegralInRange<std::size_t>(0, std::size(specials) - 1)];
    }
    case 2:
        return in.ConsumeFloatingPointInRange<T>(T(-1), T(1));
    case 3:
        return in.ConsumeFloatingPointInRange<T>(T(-10), T(10));
    case 4:
        return in.ConsumeFloatingPointInRange<T>(T(-1e6), T(1e6));
    default:
        return in.ConsumeFloatingPoint<T>();
    }
}

/// A finite, non-zero quaternion of any scale (the input of normalising entry points).
template<class T>
Quat<T> nonzero_quat(FuzzedDataProvider& in) {
    Quat<T> q = Quat<T>::from_xyzw(any_number<T>(in), any_number<T>(in), any_number<T>(in),
                                   any_number<T>(in));
    for (T* c : {&q.x, &q.y, &q.z, &q.w})
        if (!std::isfinite(*c)) *c = T(0.25);
    if (!(max_abs(q) > T(0))) q.w = T(1);
    return q;
}

/// A unit quaternion (normalised from nonzero_quat).
template<class T>
Quat<T> unit_quat(FuzzedDataProvider& in) {
    return normalize(nonzero_quat<T>(in));
}

/// Whether q is finite and of norm 1 within `ulps`·ε.
template<class T>
bool is_unit_within(const Quat<T>& q, T ulps) {
    return is_finite(q) && std::abs(norm(q) - T(1)) <= ulps * std::numeric_limits<T>::epsilon();
}

/// Whether m is finite, orthonormal (max |RᵀR − I| entry) and of determinant 1 within ulps·ε.
template<class T>
bool is_rotation_within(const Mat3<T>& m, T ulps) {
    if (!is_finite(m)) return false;
    const T tol = ulps * std::numeric_limits<T>::epsilon();
    const Mat3<T> g = transpose(m) * m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (std::abs(g(r, c) - (r == c ? T(1) : T(0))) > tol) return false;
    return std::abs(determinant(m) - T(1)) <= tol;
}

/// The rotation angle between a and b (radians, q ≡ −q), computed in long double.
template<class T>
long double rotation_distance(const Quat<T>& a, const Quat<T>& b) {
    const Quat<long double> x = Quat<long double>::from_xyzw(a.x, a.y, a.z, a.w);
    const Quat<long double> y = Quat<long double>::from_xyzw(b.x, b.y, b.z, b.w);
    return angle_between(normalize(x), normalize(y));
}

} // namespace orient::fuzz
