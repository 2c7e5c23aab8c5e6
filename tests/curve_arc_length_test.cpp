// Arc length of Catmull-Rom curves, its inverse and the nearest point: lengths against a
// 50-digit composite Gauss–Legendre rule on Yuksel's textbook segments and against the same
// curve in 50 digits, constant-speed motion (1000 equal arc steps, each checked against a
// 50-digit arc), an exact cusp, and nearest points against dense sampling and hand-worked cases.
#include "support/curve_reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace orient;
using orient::test::Ref;
namespace cr = orient::test::curve_reference;

namespace {

template<class T>
std::vector<Vec3<T>> random_points(std::mt19937_64& gen, std::size_t n, double spread = 1.0) {
    std::normal_distribution<double> g;
    std::vector<Vec3<T>> out;
    for (std::size_t i = 0; i < n; ++i)
        out.push_back({T(spread * g(gen)), T(spread * g(gen)), T(spread * g(gen))});
    return out;
}

template<class To, class From>
std::vector<Vec3<To>> cast_all(const std::vector<Vec3<From>>& p) {
    std::vector<Vec3<To>> out;
    for (const auto& v : p)
        out.push_back(cr::cast<To>(v));
    return out;
}

template<class To, class From>
CatmullRomOptions<To> cast_options(const CatmullRomOptions<From>& o) {
    return {.alpha = To(o.alpha), .tension = To(o.tension), .closed = o.closed};
}

template<class T>
class CurveLength : public ::testing::Test {};
TYPED_TEST_SUITE(CurveLength, orient::test::Scalars);

TYPED_TEST(CurveLength, MatchesFiftyDigitReferences) {
    using T = TypeParam;
    using std::abs;
    std::mt19937_64 gen(11);
    double worst = 0;
    for (int trial = 0; trial < orient::test::sweep_count(12); ++trial) {
        const CatmullRomOptions<T> o{.alpha = T(std::array{0.5, 0.0, 1.0, 0.25}[trial % 4]),
                                     .tension = T(trial % 3 == 0 ? 0.3 : 0.0),
                                     .closed = trial % 2 == 1};
        const std::vector<Vec3<T>> p = random_points<T>(gen, 5);
        const CatmullRomCurve<T> c(p, o);
        const CatmullRomCurve<Ref> c_ref(cast_all<Ref>(p), cast_options<Ref>(o));
        const Ref exact = c_ref.length();
        // Independent: composite 5-point Gauss–Legendre over Yuksel's textbook segments.
        const auto segs =
            cr::reference_segments(cast_all<Ref>(p), Ref(o.alpha), Ref(o.tension), o.closed);
        Ref independent(0);
        for (const auto& s : segs)
            independent += cr::composite_length(s, Ref(0), Ref(1), 400);
        EXPECT_LE(static_cast<double>(abs(independent - exact) / exact), 1e-18);
        const double e =
            static_cast<double>(abs(Ref(c.length()) - exact) / exact) / cr::eps_of<T>();
        worst = std::max(worst, e);
        EXPECT_LE(e, 64.0) << "trial " << trial;
        // Partial lengths add up, and each agrees with the reference.
        for (int i = 0; i <= 8; ++i) {
            const double u = double(c.segment_count()) * i / 8;
            const Ref d = c_ref.distance_at_parameter(Ref(u));
            EXPECT_LE(static_cast<double>(abs(Ref(c.distance_at_parameter(T(u))) - d) / exact) /
                          cr::eps_of<T>(),
                      64.0);
        }
    }
    this->RecordProperty("worst_length_error_eps", std::to_string(worst));
}

TYPED_TEST(CurveLength, InverseRoundTrips) {
    using T = TypeParam;
    using std::abs;
    std::mt19937_64 gen(12);
    for (const bool closed : {false, true}) {
        const CatmullRomCurve<T> c(random_points<T>(gen, 5), {.closed = closed});
        const T L = c.length();
        const int steps = orient::test::sweep_count(40, 4); // 10 under the sanitizers
        for (int i = 0; i <= steps; ++i) {
            const T s = i == steps ? L : L * T(i) / T(steps);
            const T u = c.parameter_at_distance(s);
            if (closed && i == steps) {
                EXPECT_EQ(u, T(0)); // s = L wraps to the start
                continue;
            }
            EXPECT_LE(static_cast<double>(abs(c.distance_at_parameter(u) - s) / L) /
                          cr::eps_of<T>(),
                      16.0)
                << i;
        }
        for (int i = 0; i <= 40; ++i) {
            const T u = T(c.segment_count()) * T(i) / T(40);
            const T back = c.parameter_at_distance(c.distance_at_parameter(u));
            if (!(closed && i == 40)) {
                EXPECT_LE(static_cast<double>(abs(back - u)), 1e3 * cr::eps_of<T>());
            }
        }
    }
}

// The constant-speed requirement: 1000 equally spaced distances s_k, u_k = parameter_at_distance
// (s_k). (1) length(0, u_k) = s_k within 1e-12 L. (2) The true arc from u_k to u_{k+1}, by a
// 50-digit composite rule on the textbook segments, is Δs within 1e-9 relative. (3) The chord
// |P(u_{k+1}) − P(u_k)| is at most Δs and at least Δs(1 − (κΔs)²/24) (chord of an arc).
TEST(CurveConstantSpeed, EqualArcStepsAreEqual) {
    std::mt19937_64 gen(13);
    double worst_arc = 0, worst_position = 0;
    for (int trial = 0; trial < orient::test::sweep_count(4); ++trial) {
        const CatmullRomOptions<double> o{.alpha = std::array{0.5, 1.0, 0.0, 0.5}[trial],
                                          .tension = trial == 2 ? 0.2 : 0.0,
                                          .closed = trial == 3};
        const std::vector<Vec3<double>> p = random_points<double>(gen, 6);
        const CatmullRomCurve<double> c(p, o);
        const auto segs =
            cr::reference_segments(cast_all<Ref>(p), Ref(o.alpha), Ref(o.tension), o.closed);
        const double L = c.length();
        double kappa = 0;
        for (double u = 0; u <= double(c.segment_count()); u += 1e-3)
            kappa = std::max(kappa, c.curvature(u));
        const int steps = 1000;
        const double ds = L / steps;
        std::vector<double> u(steps + 1);
        for (int k = 0; k <= steps; ++k) {
            u[k] = o.closed && k == steps ? double(c.segment_count())
                                          : c.parameter_at_distance(L * k / steps);
            const double position_error = std::abs(c.length(0, u[k]) - L * k / steps) / L;
            worst_position = std::max(worst_position, position_error);
            EXPECT_LE(position_error, 1e-12) << k;
        }
        for (int k = 0; k < steps; ++k) {
            // 50-digit arc between u_k and u_{k+1}, split at knots.
            Ref arc(0);
            double a = u[k];
            while (a < u[k + 1]) {
                const double seg = std::min(std::floor(a), double(segs.size() - 1));
                const double b = std::min(u[k + 1], seg + 1);
                arc += cr::composite_length(segs[std::size_t(seg)], Ref(a) - Ref(seg),
                                            Ref(b) - Ref(seg), 16);
                if (b == a) break;
                a = b;
            }
            const double rel = static_cast<double>(abs(arc - Ref(ds)) / Ref(ds));
            worst_arc = std::max(worst_arc, rel);
            EXPECT_LE(rel, 1e-9) << "trial " << trial << " step " << k;
            const double chord = stable_norm(c.position(u[k + 1]) - c.position(u[k]));
            EXPECT_LE(chord, ds * (1 + 1e-9));
            EXPECT_GE(chord, ds * (1 - kappa * kappa * ds * ds / 24 - 1e-9));
        }
    }
    RecordProperty("worst_arc_step_relative_error", std::to_string(worst_arc));
    RecordProperty("worst_position_error_over_L", std::to_string(worst_position));
    std::cout << "constant speed: worst arc step error " << worst_arc
              << " (relative), worst |length(0,u_k) - s_k| / L " << worst_position << "\n";
}

// On a straight line the chord is the arc: unevenly spaced collinear points (spacing ratio ≤ 2,
// so no overshoot), centripetal, whose speed in u varies by a factor of several.
TEST(CurveConstantSpeed, StraightLineChordsEqualSteps) {
    const Vec3<double> dir{0.48, -0.6, 0.64}; // unit
    const std::vector<double> at{0, 1, 2.5, 3, 4.5, 5.5, 7};
    std::vector<Vec3<double>> p;
    for (const double a : at)
        p.push_back(Vec3<double>{1, 2, 3} + a * dir);
    const CatmullRomCurve<double> c(p);
    EXPECT_NEAR(c.length(), 7.0, 1e-14);
    const int steps = 1000;
    double previous = c.parameter_at_distance(0), worst = 0;
    for (int k = 1; k <= steps; ++k) {
        const double uk = c.parameter_at_distance(7.0 * k / steps);
        const double chord = stable_norm(c.position(uk) - c.position(previous));
        worst = std::max(worst, std::abs(chord - 0.007) / 0.007);
        previous = uk;
    }
    EXPECT_LE(worst, 1e-9);
    std::cout << "straight line: worst relative chord step error " << worst << "\n";
    // Speed in u is far from constant, which is why the inverse is needed.
    double slowest = 1e300, fastest = 0;
    for (double u = 0; u <= 6; u += 0.01) {
        slowest = std::min(slowest, stable_norm(c.derivative(u)));
        fastest = std::max(fastest, stable_norm(c.derivative(u)));
    }
    EXPECT_GT(fastest / slowest, 1.5);
}

// An exact cusp at the non-dyadic t = 1/3 (H′(1/3) = 0 when m1 = 4(p1 − p0)): the adaptive rule
// isolates the kink; the reference splits there.
TEST(CurveLengthCusp, ExactCuspIsIsolated) {
    const CatmullRomCurve<double> c({{0, 0, 0}, {1, 0, 0}},
                                    {.start = EndCondition<double>::clamped({0, 3, 0}),
                                     .end = EndCondition<double>::clamped({4, 0, 0})});
    EXPECT_LE(stable_norm(c.derivative(1.0 / 3)), 1e-15);
    const HermiteSegment<Ref> s{{Ref(0), Ref(0), Ref(0)},
                                {Ref(0), Ref(3), Ref(0)},
                                {Ref(1), Ref(0), Ref(0)},
                                {Ref(4), Ref(0), Ref(0)}};
    const Ref third = Ref(1) / Ref(3);
    const Ref exact =
        cr::composite_length(s, Ref(0), third, 200) + cr::composite_length(s, third, Ref(1), 200);
    const double rel = static_cast<double>(abs(Ref(c.length()) - exact) / exact);
    EXPECT_LE(rel, 1e-12);
    std::cout << "cusp: relative length error " << rel << "\n";
    const double u = c.parameter_at_distance(c.length() / 2);
    EXPECT_LE(std::abs(c.distance_at_parameter(u) - c.length() / 2), 1e-12 * c.length());
}

TEST(CurveNearest, AgreesWithDenseSampling) {
    std::mt19937_64 gen(14);
    std::normal_distribution<double> g;
    for (int trial = 0; trial < orient::test::sweep_count(60); ++trial) {
        const auto p = random_points<double>(gen, 5);
        const CatmullRomCurve<double> c(p, {.alpha = std::array{0.5, 0.0, 1.0}[trial % 3],
                                            .tension = trial % 4 == 0 ? 0.5 : 0.0,
                                            .closed = trial % 2 == 1});
        const Vec3<double> q{1.5 * g(gen), 1.5 * g(gen), 1.5 * g(gen)};
        const auto near = c.nearest_point(q);
        const double n = double(c.segment_count());
        double dense = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= 40000; ++i)
            dense = std::min(dense, stable_norm(c.position(n * i / 40000) - q));
        EXPECT_LE(near.distance, dense * (1 + 1e-13)) << trial;
        EXPECT_GE(near.distance, dense - 1e-6) << trial;
        EXPECT_EQ(near.point, c.position(near.u));
        EXPECT_EQ(near.distance, stable_norm(near.point - q));
        EXPECT_GE(near.u, 0.0);
        if (c.closed())
            EXPECT_LT(near.u, n);
        else
            EXPECT_LE(near.u, n);
        // Interior minimum: the offset is perpendicular to the curve.
        const double frac = near.u - std::floor(near.u);
        if (frac > 1e-6 && frac < 1 - 1e-6) {
            const Vec3<double> d = c.derivative(near.u);
            EXPECT_LE(std::abs(dot(near.point - q, d)), 1e-10 * near.distance * stable_norm(d));
        }
    }
}

TEST(CurveNearest, HandWorkedCases) {
    // The x axis from 0 to 3 (collinear, equally spaced, uniform: constant speed, u = x).
    const CatmullRomCurve<double> line({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {.alpha = 0});
    const auto a = line.nearest_point({1.5, 1, 0});
    EXPECT_NEAR(a.u, 1.5, 1e-15);
    EXPECT_NEAR(a.distance, 1.0, 1e-15);
    const auto b = line.nearest_point({-2, 0, 1}); // beyond the start: the end point
    EXPECT_EQ(b.u, 0.0);
    EXPECT_DOUBLE_EQ(b.distance, std::sqrt(5.0));
    const auto e = line.nearest_point({7, 0, 0});
    EXPECT_EQ(e.u, 3.0);
    EXPECT_EQ(e.distance, 4.0);
    // A query on a curved curve finds itself.
    std::mt19937_64 gen(15);
    const CatmullRomCurve<double> c(random_points<double>(gen, 6));
    for (const double u : {0.3, 1.7, 2.5, 4.9}) {
        const auto hit = c.nearest_point(c.position(u));
        EXPECT_LE(hit.distance, 1e-14 * (max_abs(c.position(u)) + 1)) << u;
        EXPECT_NEAR(hit.u, u, 1e-7);
    }
}

} // namespace
