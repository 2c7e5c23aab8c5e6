// Catmull-Rom curves and Hermite segments: glm as the oracle for its three formulas, the
// Barry–Goldman pyramid and Yuksel's tangent formula in 50 digits as the reference for every α
// and tension, long double finite differences for the derivatives, the exact planar
// self-intersection test over random Yuksel configurations, closed loops, repeated points,
// scale invariance at 1e±150, and the refusals.
#include "support/curve_reference.hpp"

#include <glm/glm.hpp>
#include <glm/gtx/spline.hpp>

#include <algorithm>
#include <array>
#include <cmath>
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

template<class T>
double rel_distance(const Vec3<T>& a, const Vec3<Ref>& b, const Ref& size) {
    return static_cast<double>(stable_norm(cr::cast<Ref>(a) - b) / size);
}

template<class T>
class Curve : public ::testing::Test {};
TYPED_TEST_SUITE(Curve, orient::test::Scalars);

TYPED_TEST(Curve, PassesThroughItsPointsExactly) {
    using T = TypeParam;
    std::mt19937_64 gen(1);
    for (const double alpha : {0.0, 0.5, 1.0, 0.3})
        for (const bool closed : {false, true}) {
            const std::vector<Vec3<T>> pts = random_points<T>(gen, 7);
            const CatmullRomCurve<T> c(pts,
                                       {.alpha = T(alpha), .tension = T(0.25), .closed = closed});
            ASSERT_EQ(c.segment_count(), closed ? 7u : 6u);
            for (std::size_t k = 0; k < pts.size(); ++k)
                EXPECT_EQ(c.position(T(static_cast<int>(k))), pts[k]) << alpha << " " << k;
            if (closed) {
                EXPECT_EQ(c.position(T(7)), pts[0]); // wraps
            } else {
                EXPECT_EQ(c.position(T(6)), pts[6]);
            }
        }
}

// Every α and tension, against the Barry–Goldman pyramid (τ = 0) and Yuksel's tangent form
// (any τ), both in 50 digits: the tangent rewrite in catmull_rom.hpp is the textbook curve.
TYPED_TEST(Curve, MatchesBarryGoldmanAndYukselInFiftyDigits) {
    using T = TypeParam;
    std::mt19937_64 gen(2);
    double worst = 0;
    // Under the sanitizers the first 10 trials: still every α, both tensions, open and closed.
    for (int trial = 0; trial < orient::test::sweep_count(40, 4); ++trial) {
        const double alpha = std::array{0.0, 0.5, 1.0, 0.25, 0.8}[trial % 5];
        const double tension = trial % 2 ? 0.0 : 0.4;
        const bool closed = trial % 3 == 0;
        const std::vector<Vec3<T>> pts = random_points<T>(gen, 6);
        std::vector<Vec3<Ref>> ref_pts;
        for (const auto& p : pts)
            ref_pts.push_back(cr::cast<Ref>(p));
        const CatmullRomCurve<T> c(pts,
                                   {.alpha = T(alpha), .tension = T(tension), .closed = closed});
        const auto ref = cr::reference_segments(ref_pts, Ref(alpha), Ref(tension), closed);
        ASSERT_EQ(ref.size(), c.segment_count());
        for (std::size_t k = 0; k < ref.size(); ++k) {
            const Ref size = stable_norm(ref[k].p1 - ref[k].p0) + stable_norm(ref[k].m0) +
                             stable_norm(ref[k].m1) + stable_norm(ref[k].p0);
            for (int i = 0; i <= 8; ++i) {
                const double s = i / 8.0;
                const T u = T(static_cast<int>(k)) + T(s);
                const double e =
                    rel_distance(c.position(u), ref[k].position(Ref(s)), size) / cr::eps_of<T>();
                worst = std::max(worst, e);
                EXPECT_LE(e, 32.0) << "alpha " << alpha << " seg " << k << " s " << s;
                // At s = 1 (u = k + 1) derivative(u) is the next segment's: use segment k's own.
                const Vec3<T> d = i < 8 ? c.derivative(u) : c.segment(k).derivative(T(1));
                EXPECT_LE(rel_distance(d, ref[k].derivative(Ref(s)), size) / cr::eps_of<T>(), 64.0);
                if (tension == 0.0 && !closed && k > 0 && k + 2 < ref.size()) {
                    // Interior windows have genuine neighbours: the pyramid applies directly.
                    const cr::Window w = cr::make_window(
                        {ref_pts[k - 1], ref_pts[k], ref_pts[k + 1], ref_pts[k + 2]}, Ref(alpha));
                    const Ref t = w.t[1] + (w.t[2] - w.t[1]) * Ref(s);
                    EXPECT_LE(rel_distance(c.position(u), cr::barry_goldman(w, t), size) /
                                  cr::eps_of<T>(),
                              32.0);
                }
            }
        }
    }
    this->RecordProperty("worst_position_error_eps", std::to_string(worst));
}

// glm as the oracle: orient's glm_* functions are glm's formulas bit for bit, and the curve
// reproduces glm::catmullRom with α = 0, τ = 0 and phantom end points.
TEST(CurveGlm, GlmFormulasBitForBit) {
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> s01(-0.25, 1.25);
    for (int trial = 0; trial < 2000; ++trial) {
        const auto p = random_points<double>(gen, 4, 10.0);
        const auto g = [&](int i) { return glm::dvec3(p[i].x, p[i].y, p[i].z); };
        const double s = s01(gen);
        const auto same = [](const Vec3<double>& a, const glm::dvec3& b) {
            return a.x == b.x && a.y == b.y && a.z == b.z;
        };
        EXPECT_TRUE(same(glm_catmull_rom(p[0], p[1], p[2], p[3], s),
                         glm::catmullRom(g(0), g(1), g(2), g(3), s)));
        EXPECT_TRUE(
            same(glm_hermite(p[0], p[1], p[2], p[3], s), glm::hermite(g(0), g(1), g(2), g(3), s)));
        EXPECT_TRUE(
            same(glm_cubic(p[0], p[1], p[2], p[3], s), glm::cubic(g(0), g(1), g(2), g(3), s)));
        // float too
        const auto f = [&](int i) {
            return Vec3<float>{float(p[i].x), float(p[i].y), float(p[i].z)};
        };
        const auto gf = [&](int i) {
            return glm::vec3(float(p[i].x), float(p[i].y), float(p[i].z));
        };
        const glm::vec3 r = glm::catmullRom(gf(0), gf(1), gf(2), gf(3), float(s));
        const Vec3<float> o = glm_catmull_rom(f(0), f(1), f(2), f(3), float(s));
        EXPECT_TRUE(o.x == r.x && o.y == r.y && o.z == r.z);
    }
}

TEST(CurveGlm, CurveAndHermiteAreGlmsCurves) {
    std::mt19937_64 gen(4);
    for (int trial = 0; trial < 200; ++trial) {
        const auto p = random_points<double>(gen, 6, 3.0);
        const auto g = [&](std::size_t i) { return glm::dvec3(p[i].x, p[i].y, p[i].z); };
        // Points p[1..4] with p[0], p[5] as phantom ends: each segment k is glm::catmullRom over
        // the window p[k .. k+3].
        const std::vector<Vec3<double>> inner(p.begin() + 1, p.end() - 1);
        const CatmullRomCurve<double> c(inner, {.alpha = 0.0,
                                                .start = EndCondition<double>::phantom(p[0]),
                                                .end = EndCondition<double>::phantom(p[5])});
        for (std::size_t k = 0; k < 3; ++k)
            for (int i = 0; i <= 10; ++i) {
                const double s = i / 10.0;
                const glm::dvec3 r = glm::catmullRom(g(k), g(k + 1), g(k + 2), g(k + 3), s);
                const Vec3<double> o = c.position(double(k) + s);
                const double size = glm::length(r) + max_abs(p[k + 2] - p[k + 1]) + 1e-300;
                EXPECT_LE(stable_norm(o - Vec3<double>{r.x, r.y, r.z}), 8 * 2.3e-16 * size);
            }
        // hermite == glm::hermite (argument order p0, m0, p1, m1 both)
        for (int i = 0; i <= 10; ++i) {
            const double s = i / 10.0;
            const glm::dvec3 r = glm::hermite(g(0), g(1), g(2), g(3), s);
            const Vec3<double> o = hermite(p[0], p[1], p[2], p[3], s);
            EXPECT_LE(stable_norm(o - Vec3<double>{r.x, r.y, r.z}),
                      16 * 2.3e-16 *
                          (max_abs(p[0]) + max_abs(p[1]) + max_abs(p[2]) + max_abs(p[3])));
            // glm::cubic(a3, a2, a1, a0) is the Hermite segment with p0 = a0, m0 = a1,
            // p1 = a0 + a1 + a2 + a3, m1 = a1 + 2a2 + 3a3.
            const glm::dvec3 cu = glm::cubic(g(0), g(1), g(2), g(3), s);
            const Vec3<double> h =
                hermite(p[3], p[2], p[3] + p[2] + p[1] + p[0], p[2] + 2.0 * p[1] + 3.0 * p[0], s);
            EXPECT_LE(stable_norm(h - Vec3<double>{cu.x, cu.y, cu.z}),
                      64 * 2.3e-16 *
                          (max_abs(p[0]) + max_abs(p[1]) + max_abs(p[2]) + max_abs(p[3])));
        }
    }
}

// Derivatives against central differences of a long double curve, compared in long double.
TEST(CurveDerivatives, MatchFiniteDifferencesInLongDouble) {
    using L = long double;
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> frac(0.05, 0.95);
    for (int trial = 0; trial < 60; ++trial) {
        const double alpha = std::array{0.0, 0.5, 1.0, 0.7}[trial % 4];
        const auto pd = random_points<double>(gen, 6);
        std::vector<Vec3<L>> pl;
        for (const auto& p : pd)
            pl.push_back(cr::cast<L>(p));
        CatmullRomOptions<double> od{
            .alpha = alpha, .tension = trial % 3 ? 0.0 : 0.3, .closed = trial % 2 == 1};
        CatmullRomOptions<L> ol{.alpha = L(alpha), .tension = L(od.tension), .closed = od.closed};
        if (!od.closed && trial % 5 == 2) {
            od.start = EndCondition<double>::natural();
            ol.start = EndCondition<L>::natural();
        }
        if (!od.closed && trial % 5 == 3) {
            od.end = EndCondition<double>::clamped({1.0, -2.0, 0.5});
            ol.end = EndCondition<L>::clamped({1.0L, -2.0L, 0.5L});
        }
        const CatmullRomCurve<double> c(pd, od);
        const CatmullRomCurve<L> cl(pl, ol);
        for (std::size_t k = 0; k < c.segment_count(); ++k) {
            const L u = L(k) + L(frac(gen));
            const L h1 = 1e-6L, h2 = 1e-4L;
            const Vec3<L> fd1 = (cl.position(u + h1) - cl.position(u - h1)) / (2 * h1);
            const Vec3<L> fd2 =
                (cl.position(u + h2) - L(2) * cl.position(u) + cl.position(u - h2)) / (h2 * h2);
            const Vec3<double> d1 = c.derivative(double(u)), d2 = c.second_derivative(double(u));
            const L scale1 = stable_norm(fd1) + stable_norm(cl.segment(k).p1 - cl.segment(k).p0);
            const L scale2 = stable_norm(fd2) + scale1;
            EXPECT_LE(stable_norm(cr::cast<L>(d1) - fd1) / scale1, 1e-10L) << trial << " " << k;
            EXPECT_LE(stable_norm(cr::cast<L>(d2) - fd2) / scale2, 1e-8L) << trial << " " << k;
            // Curvature from the finite-difference derivatives.
            const L kfd = stable_norm(cross(fd1, fd2)) /
                          (stable_norm(fd1) * stable_norm(fd1) * stable_norm(fd1));
            EXPECT_LE(std::abs(L(c.curvature(double(u))) - kfd), 1e-7L * (kfd + 1 / scale1));
        }
    }
}

TEST(CurveDerivatives, HandWorkedCurvature) {
    // Hermite p0 = 0, m0 = x̂, p1 = (1, 1, 0), m1 = ŷ: at t = 0, P′ = (1, 0, 0) and
    // P″ = 6(p1 − p0) − 4m0 − 2m1 = (2, 4, 0), so κ = |1·4 − 0·2| / 1³ = 4.
    const CatmullRomCurve<double> c({{0, 0, 0}, {1, 1, 0}},
                                    {.start = EndCondition<double>::clamped({1, 0, 0}),
                                     .end = EndCondition<double>::clamped({0, 1, 0})});
    EXPECT_EQ(c.derivative(0.0), (Vec3<double>{1, 0, 0}));
    EXPECT_EQ(c.second_derivative(0.0), (Vec3<double>{2, 4, 0}));
    EXPECT_DOUBLE_EQ(c.curvature(0.0), 4.0);
    // Collinear equally spaced points, uniform: the straight line at constant speed, κ = 0.
    const CatmullRomCurve<double> line({{0, 0, 0}, {1, 2, 3}, {2, 4, 6}, {3, 6, 9}}, {.alpha = 0});
    for (double u = 0; u <= 3; u += 0.125) {
        EXPECT_EQ(line.curvature(u), 0.0);
        EXPECT_NEAR(stable_norm(line.derivative(u)), std::sqrt(14.0), 1e-14);
    }
    // A repeated point: the resting segment has κ = 0; the cusp-like start of the next one
    // (zero velocity, non-zero acceleration) has κ = +∞. Never NaN.
    const CatmullRomCurve<double> rest({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    EXPECT_EQ(rest.curvature(1.5), 0.0);
    EXPECT_EQ(rest.curvature(2.0), std::numeric_limits<double>::infinity());
}

TEST(CurveEndConditions, EachEndConditionDoesWhatItSays) {
    const std::vector<Vec3<double>> p{{0, 0, 0}, {1, 0.5, 0}, {2, -0.5, 1}, {3, 0, 0}};
    // natural: zero second derivative at the ends.
    const CatmullRomCurve<double> nat(p, {.tension = 0.2,
                                          .start = EndCondition<double>::natural(),
                                          .end = EndCondition<double>::natural()});
    EXPECT_LE(max_abs(nat.second_derivative(0.0)), 1e-14);
    EXPECT_LE(max_abs(nat.second_derivative(3.0)), 1e-14);
    // reflect: end tangent (1 − τ)(P1 − P0).
    const CatmullRomCurve<double> ref(p, {.tension = 0.2});
    EXPECT_LE(max_abs(ref.derivative(0.0) - 0.8 * (p[1] - p[0])), 1e-15);
    EXPECT_LE(max_abs(ref.derivative(3.0) - 0.8 * (p[3] - p[2])), 1e-15);
    // reflect equals phantom(2P0 − P1).
    const CatmullRomCurve<double> ph(p, {.tension = 0.2,
                                         .start = EndCondition<double>::phantom(2.0 * p[0] - p[1]),
                                         .end = EndCondition<double>::phantom(2.0 * p[3] - p[2])});
    for (double u = 0; u <= 3; u += 0.25)
        EXPECT_LE(max_abs(ph.position(u) - ref.position(u)), 1e-15);
    // clamped: exact velocity, not scaled by the tension.
    const CatmullRomCurve<double> cl(p, {.tension = 0.5,
                                         .start = EndCondition<double>::clamped({0, 0, 7}),
                                         .end = EndCondition<double>::clamped({-1, 2, 3})});
    EXPECT_EQ(cl.segment(0).m0, (Vec3<double>{0, 0, 7}));
    EXPECT_EQ(cl.segment(2).m1, (Vec3<double>{-1, 2, 3}));
    // Two points, both natural: the straight segment at constant speed.
    const CatmullRomCurve<double> two(
        {{0, 0, 0}, {2, 0, 0}},
        {.start = EndCondition<double>::natural(), .end = EndCondition<double>::natural()});
    EXPECT_EQ(two.position(0.25), (Vec3<double>{0.5, 0, 0}));
    // Tension 1: zero tangents at every point.
    const CatmullRomCurve<double> taut(p, {.tension = 1});
    for (double u = 0; u <= 3; u += 1)
        EXPECT_EQ(max_abs(taut.derivative(u)), 0.0);
}

// Yuksel et al. 2011: a centripetal segment never self-intersects (nor has a cusp, the limit of
// a shrinking loop); a uniform one can. Exact planar loop test over random configurations in
// their setting (P1 = (0, 0), P2 = (1, 0), P0 and P3 anywhere, at scales 10^±2).
TEST(CurveYuksel, CentripetalSegmentsNeverLoopUniformOnesCan) {
    std::mt19937_64 gen(6);
    std::uniform_real_distribution<double> box(-4, 4), decade(-2, 2);
    int loops[3] = {0, 0, 0};
    const double alphas[3] = {0.0, 0.5, 1.0};
    const int configs = 20000;
    for (int trial = 0; trial < configs; ++trial) {
        const double s0 = std::pow(10.0, decade(gen)), s3 = std::pow(10.0, decade(gen));
        const Vec3<double> p0{s0 * box(gen), s0 * box(gen), 0},
            p3{1 + s3 * box(gen), s3 * box(gen), 0};
        for (int a = 0; a < 3; ++a) {
            const CatmullRomCurve<double> c({{0, 0, 0}, {1, 0, 0}},
                                            {.alpha = alphas[a],
                                             .start = EndCondition<double>::phantom(p0),
                                             .end = EndCondition<double>::phantom(p3)});
            if (cr::planar_self_intersection(c.segment(0))) ++loops[a];
        }
    }
    EXPECT_EQ(loops[1], 0) << "centripetal loops";
    EXPECT_GT(loops[0], configs / 100) << "uniform should loop sometimes";
    RecordProperty("uniform_loops", loops[0]);
    RecordProperty("chordal_loops", loops[2]);
    // One uniform loop, shown: P0 = (−6, 2), P3 = (6, 2). The segment from (0, 0) to (1, 0)
    // has tangents (P2 − P0)/2 = (3.5, −1) and (P3 − P1)/2 = (3, 1), far longer than its chord:
    // it crosses itself at s = 1/3 and s = 2/3. The centripetal segment through the same points
    // does not.
    const EndCondition<double> e0 = EndCondition<double>::phantom({-6, 2, 0}),
                               e3 = EndCondition<double>::phantom({6, 2, 0});
    const CatmullRomCurve<double> uniform({{0, 0, 0}, {1, 0, 0}},
                                          {.alpha = 0, .start = e0, .end = e3});
    const auto hit = cr::planar_self_intersection(uniform.segment(0));
    ASSERT_TRUE(hit.has_value());
    EXPECT_LE(stable_norm(uniform.position(hit->first) - uniform.position(hit->second)), 1e-12);
    EXPECT_NEAR(hit->first, 1.0 / 3, 1e-12);
    EXPECT_NEAR(hit->second, 2.0 / 3, 1e-12);
    const CatmullRomCurve<double> centripetal({{0, 0, 0}, {1, 0, 0}},
                                              {.alpha = 0.5, .start = e0, .end = e3});
    EXPECT_FALSE(cr::planar_self_intersection(centripetal.segment(0)).has_value());
}

TEST(CurveClosed, SeamIsLikeAnyOtherKnot) {
    std::mt19937_64 gen(7);
    for (const double alpha : {0.0, 0.5, 1.0}) {
        const auto p = random_points<double>(gen, 5);
        const CatmullRomCurve<double> c(p, {.alpha = alpha, .tension = 0.1, .closed = true});
        const std::size_t n = c.segment_count();
        ASSERT_EQ(n, 5u);
        // Continuous at the seam, and C¹ in the knot parameter (G¹ in u; C¹ in u for α = 0).
        EXPECT_EQ(c.segment(n - 1).p1, c.segment(0).p0);
        const Vec3<double> v_end = c.segment(n - 1).m1 / c.knot_interval(n - 1);
        const Vec3<double> v_start = c.segment(0).m0 / c.knot_interval(0);
        EXPECT_LE(max_abs(v_end - v_start), 1e-14 * max_abs(v_start));
        EXPECT_LE(max_abs(c.position(5.0 - 1e-9) - c.position(1e-9)), 1e-8);
        EXPECT_EQ(c.position(5.0), c.position(0.0));
        EXPECT_LE(max_abs(c.position(-0.3) - c.position(4.7)), 1e-15);
        // Rotating the point list moves the seam and nothing else.
        std::vector<Vec3<double>> rotated(p.begin() + 2, p.end());
        rotated.insert(rotated.end(), p.begin(), p.begin() + 2);
        const CatmullRomCurve<double> r(rotated, c.options());
        for (double u = 0; u < 5; u += 0.1)
            EXPECT_LE(max_abs(r.position(u) - c.position(u + 2)), 1e-14);
        EXPECT_NEAR(r.length(), c.length(), 1e-14 * c.length());
    }
}

TEST(CurveDegenerate, RepeatedPointsGiveNoNaN) {
    const std::vector<Vec3<double>> p{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0},
                                      {1, 0, 0}, {1, 2, 0}, {1, 2, 0}};
    for (const double alpha : {0.0, 0.25, 0.5, 1.0})
        for (const double tension : {0.0, 0.5})
            for (const bool closed : {false, true}) {
                const CatmullRomCurve<double> c(
                    p, {.alpha = alpha, .tension = tension, .closed = closed});
                for (double u = 0; u <= double(c.segment_count()); u += 1.0 / 16) {
                    ASSERT_TRUE(is_finite(c.position(u)));
                    ASSERT_TRUE(is_finite(c.derivative(u)));
                    ASSERT_TRUE(is_finite(c.second_derivative(u)));
                    ASSERT_FALSE(std::isnan(c.curvature(u)));
                    ASSERT_TRUE(std::isfinite(c.distance_at_parameter(u)));
                }
                ASSERT_TRUE(std::isfinite(c.length()));
                EXPECT_GT(c.length(), 0.0);
                for (int i = 0; i <= 20; ++i)
                    ASSERT_TRUE(std::isfinite(c.parameter_at_distance(c.length() * i / 20)));
                const auto near = c.nearest_point({0.5, 0.5, 0});
                ASSERT_TRUE(std::isfinite(near.distance));
                if (alpha > 0) {
                    // The zero-length segments rest at their point.
                    for (const double u : {0.0, 0.3, 0.7, 1.0})
                        EXPECT_EQ(c.position(u), p[0]);
                    EXPECT_EQ(c.position(3.5), p[3]);
                    EXPECT_EQ(max_abs(c.derivative(3.5)), 0.0);
                    EXPECT_EQ(c.length(0, 1), 0.0);
                    // The smallest u at each distance: the rest at u ∈ [2, 4] maps to u = 2.
                    EXPECT_EQ(c.parameter_at_distance(c.distance_at_parameter(3.5)), 2.0);
                }
            }
    // All points equal: a point, length 0.
    const CatmullRomCurve<double> dot3({{2, 3, 4}, {2, 3, 4}, {2, 3, 4}});
    EXPECT_EQ(dot3.length(), 0.0);
    EXPECT_EQ(dot3.parameter_at_distance(0.0), 0.0);
    EXPECT_EQ(dot3.position(1.5), (Vec3<double>{2, 3, 4}));
    EXPECT_EQ(dot3.nearest_point({2, 3, 5}).distance, 1.0);
    EXPECT_EQ(dot3.curvature(0.5), 0.0);
}

// Scale invariance in double: 1e-150 and 1e150 give the same shape, length, inverse and nearest
// point (up to rounding), with no overflow or underflow.
TEST(CurveScale, TinyAndHugeScalesGiveTheSameShape) {
    std::mt19937_64 gen(8);
    for (const double alpha : {0.0, 0.5, 1.0, 0.3}) {
        const auto p = random_points<double>(gen, 6);
        const CatmullRomCurve<double> unit(p, {.alpha = alpha, .tension = 0.2});
        for (const double scale : {1e-150, 1e150, 1e-300, 1e300}) {
            std::vector<Vec3<double>> q;
            for (const auto& v : p)
                q.push_back(v * scale);
            const CatmullRomCurve<double> c(q, {.alpha = alpha, .tension = 0.2});
            const double size = max_abs(p[0]) + unit.length();
            for (double u = 0; u <= 5; u += 0.1) {
                EXPECT_LE(max_abs(c.position(u) / scale - unit.position(u)), 1e-14 * size)
                    << alpha << " " << scale << " " << u;
                EXPECT_LE(max_abs(c.derivative(u) / scale - unit.derivative(u)), 1e-13 * size);
                EXPECT_NEAR(c.curvature(u) * scale, unit.curvature(u), 1e-12 * unit.curvature(u));
            }
            EXPECT_NEAR(c.length() / scale, unit.length(), 1e-14 * unit.length());
            for (int i = 0; i <= 10; ++i) {
                const double s = unit.length() * i / 10;
                EXPECT_NEAR(c.parameter_at_distance(s * scale), unit.parameter_at_distance(s),
                            1e-12);
            }
            const Vec3<double> target{0.3, -0.2, 0.5};
            EXPECT_NEAR(c.nearest_point(target * scale).u, unit.nearest_point(target).u, 1e-9);
        }
    }
}

TEST(CurveEdits, NewCurveForEveryEdit) {
    const std::vector<Vec3<double>> p{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
    const CatmullRomCurve<double> c(p);
    const double before = c.length();
    const CatmullRomCurve<double> moved = c.with_point(2, {2, 5, 0});
    EXPECT_EQ(c.length(), before); // the original is untouched
    std::vector<Vec3<double>> q = p;
    q[2] = {2, 5, 0};
    const CatmullRomCurve<double> fresh(q);
    EXPECT_EQ(moved.length(), fresh.length());
    EXPECT_EQ(moved.position(1.7), fresh.position(1.7));
    EXPECT_EQ(moved.parameter_at_distance(3.0), fresh.parameter_at_distance(3.0));
    EXPECT_GT(moved.length(), before + 1);
    EXPECT_THROW((void)c.with_point(4, {0, 0, 0}), invalid_input);
}

TEST(CurveInput, RefusalsNameTheProblem) {
    using V = Vec3<double>;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<V> ok{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    const auto message = [](auto&& make) {
        try {
            make();
        } catch (const invalid_input& e) {
            return std::string(e.what());
        }
        return std::string("no throw");
    };
    EXPECT_NE(message([] {
                  CatmullRomCurve<double>(std::vector<V>{{0, 0, 0}});
              }).find("1 point"),
              std::string::npos);
    EXPECT_THROW(CatmullRomCurve<double>(std::vector<V>{}), invalid_input);
    EXPECT_NE(message([&] {
                  CatmullRomCurve<double>({{0, 0, 0}, {nan, 0, 0}});
              }).find("point 1"),
              std::string::npos);
    EXPECT_THROW(CatmullRomCurve<double>({{0, 0, 0}, {0, inf, 0}}), invalid_input);
    EXPECT_NE(message([&] { CatmullRomCurve<double>(ok, {.alpha = 1.5}); }).find("alpha = 1.5"),
              std::string::npos);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.alpha = -0.1}), invalid_input);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.alpha = nan}), invalid_input);
    EXPECT_NE(message([&] { CatmullRomCurve<double>(ok, {.tension = -0.5}); }).find("tension"),
              std::string::npos);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.tension = nan}), invalid_input);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.tension = 1.01}), invalid_input);
    EXPECT_THROW(
        CatmullRomCurve<double>(ok, {.closed = true, .start = EndCondition<double>::natural()}),
        invalid_input);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.start = EndCondition<double>::phantom({nan, 0, 0})}),
                 invalid_input);
    EXPECT_THROW(CatmullRomCurve<double>(ok, {.end = EndCondition<double>::clamped({0, inf, 0})}),
                 invalid_input);
    EXPECT_NE(message([] {
                  CatmullRomCurve<double>({{-1e308, 0, 0}, {1e308, 0, 0}});
              }).find("overflows"),
              std::string::npos);
    const CatmullRomCurve<double> c(ok);
    EXPECT_THROW((void)c.position(nan), invalid_input);
    EXPECT_THROW((void)c.derivative(inf), invalid_input);
    EXPECT_THROW((void)c.length(0.0, nan), invalid_input);
    EXPECT_THROW((void)c.parameter_at_distance(nan), invalid_input);
    EXPECT_THROW((void)c.parameter_at_distance(-inf), invalid_input);
    EXPECT_THROW((void)c.nearest_point({0, nan, 0}), invalid_input);
    EXPECT_THROW((void)c.segment(2), invalid_input);
    EXPECT_THROW((void)c.knot_interval(5), invalid_input);
    // Documented clamps: open curves clamp u and s.
    EXPECT_EQ(c.position(-3.0), ok[0]);
    EXPECT_EQ(c.position(9.0), ok[2]);
    EXPECT_EQ(c.parameter_at_distance(-1.0), 0.0);
    EXPECT_EQ(c.parameter_at_distance(c.length() * 2), 2.0);
    EXPECT_EQ(c.length(-5.0, 7.0), c.length());
}

} // namespace
