// orient/track/slerp_piece.hpp: slerp between two fixed keys with everything that does not depend
// on the blend parameter computed once: the half arc and the two unit tangents of slerp's accurate
// formula (interpolate.hpp), or, for float, the midpoint and cosine of Eberly's polynomial.
//
// Contract: SlerpPiece(a, e).at(t) returns exactly the bits of slerp(a, e, t, SlerpPath::as_given)
// (no extra turns) for every t, so a track that precomputes its intervals samples the same curve,
// with the same accuracy, as one that calls slerp per sample; only the per-sample work is smaller
// (one sin/cos pair and a division for double, long double and quad; the two weight polynomials
// for float). Cases slerp handles outside its common path (e = ±a, differences whose squares would
// underflow, float keys whose double dot product is negative) are flagged at construction and
// handed to slerp itself at sampling time. tests/track_sampling_test.cpp asserts the bit equality
// over random keys and the hard cases (t at 0, ½ and 1, outside [0, 1], equal, nearly equal,
// opposite and nearly opposite keys).
#pragma once

#include "../interpolate.hpp"

#include <type_traits>

namespace orient::detail {

/// slerp(a, e, t, as_given) with the t-independent part precomputed (file comment). Precondition:
/// unit a and e (any signs: the path is as given); t finite, as for slerp.
template<Scalar T>
class SlerpPiece {
public:
    SlerpPiece() = default;
    SlerpPiece(const Quat<T>& a, const Quat<T>& e) : a_(a), e_(e) {
        using std::sqrt;
        if constexpr (std::is_same_v<T, float>) {
            FloatData& d = d_;
            d.wa = Quat<double>::from_xyzw(a.x, a.y, a.z, a.w);
            d.we = Quat<double>::from_xyzw(e.x, e.y, e.z, e.w);
            // slerp's test for its polynomial (the part that does not involve t).
            d.polynomial = dot(d.wa, d.we) >= 0;
            if (!d.polynomial) return;
            // As detail::slerp_polynomial, the same operations in the same order.
            const Quat<double> sum = d.wa + d.we;
            const double len = sqrt(dot(sum, sum));
            d.mid = sum / len;
            d.y = len / 2.0 - 1.0;
        } else {
            using std::atan;
            GenericData& d = d_;
            // As detail::slerp_to_end with extra_turns = 0, the same operations in the same order.
            const Quat<T> diff = e - a, sum = e + a;
            const T d2 = dot(diff, diff), s2 = dot(sum, sum);
            if (!squared_norm_is_safe(d2) || !squared_norm_is_safe(s2)) return;
            const bool use_diff = d2 <= s2;
            const T small_half = atan(sqrt(use_diff ? d2 / s2 : s2 / d2));
            const T half = use_diff ? small_half : half_pi<T>() - small_half;
            d.arc = T(2) * half + pi<T>() * T(0);
            const Quat<T>& x = use_diff ? diff : sum;
            d.u = orthogonal_part_unit(x, a);
            d.v = use_diff ? orthogonal_part_unit(x, e) : -orthogonal_part_unit(x, e);
            const T nu2 = dot(d.u, d.u), nv2 = dot(d.v, d.v);
            d.from_a = squared_norm_is_safe(nu2);
            d.from_e = squared_norm_is_safe(nv2);
            if (d.from_a) d.u_norm = sqrt(nu2);
            if (d.from_e) d.v_norm = sqrt(nv2);
        }
    }

    /// slerp(a, e, t, SlerpPath::as_given), bit for bit: a at t = 0, e at t = 1.
    Quat<T> at(const T& t) const {
        if (t == T(0)) return a_;
        if (t == T(1)) return e_;
        if constexpr (std::is_same_v<T, float>) {
            const FloatData& d = d_;
            const double td = t;
            if (!(d.polynomial && td > 0 && td < 1)) return slerp(a_, e_, t, SlerpPath::as_given);
            Quat<double> r;
            if (td <= 0.5) {
                const double s = 2.0 * td;
                const std::array<double, 2> w = slerp_weight_pair(1.0 - s, s, d.y);
                r = d.wa * w[0] + d.mid * w[1];
            } else {
                const double s = 2.0 * td - 1.0;
                const std::array<double, 2> w = slerp_weight_pair(1.0 - s, s, d.y);
                r = d.mid * w[0] + d.we * w[1];
            }
            return Quat<float>::from_xyzw(float(r.x), float(r.y), float(r.z), float(r.w));
        } else {
            using std::cos;
            using std::sin;
            const GenericData& d = d_;
            if (t <= T(0.5)) {
                if (!d.from_a) return slerp(a_, e_, t, SlerpPath::as_given);
                const T phi = t * d.arc;
                return a_ * cos(phi) + d.u * (sin(phi) / d.u_norm);
            }
            if (!d.from_e) return slerp(a_, e_, t, SlerpPath::as_given);
            const T phi = (t - T(1)) * d.arc;
            return e_ * cos(phi) + d.v * (sin(phi) / d.v_norm);
        }
    }

    const Quat<T>& start() const { return a_; }
    const Quat<T>& end() const { return e_; }

private:
    // double, long double, quad: slerp_to_end's arc Ω and tangents at a and e (not normalised:
    // slerp divides the sine by their norms), each used only when its squared norm was safe.
    struct GenericData {
        T arc{0};
        Quat<T> u{}, v{};
        T u_norm{1}, v_norm{1};
        bool from_a = false, from_e = false;
    };
    // float: the keys in double, and slerp_polynomial's midpoint and y = cos(half arc) − 1.
    struct FloatData {
        Quat<double> wa{}, we{}, mid{};
        double y = 0;
        bool polynomial = false;
    };
    Quat<T> a_{}, e_{};
    std::conditional_t<std::is_same_v<T, float>, FloatData, GenericData> d_{};
};

} // namespace orient::detail
