// tests/batch_path_test.cpp: orient/batch/path.hpp, a PathAnimation sampled at many times,
// against the animation's own sample and placement element by element (the same bits), for a
// keyframed and two derived orientations, random and sorted times (inside and outside the clip),
// every output form (poses, placements, model matrices, structures of arrays), several threads,
// and bad input; and, independently of the scalar path, the key times giving the curve's points
// and the track's keys.
#include "support/orient_test.hpp"

#include <orient/animation.hpp>
#include <orient/batch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace orient;

template<class T>
bool same_bits(const T& a, const T& b) {
    using std::signbit;
    if constexpr (std::is_floating_point_v<T>)
        return a == b && signbit(a) == signbit(b);
    else
        return a == b; // Boost types: equal values (their signed zeros compare equal)
}

template<class T>
bool same(const Vec3<T>& a, const Vec3<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

template<class T>
bool same(const Quat<T>& a, const Quat<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) && same_bits(a.w, b.w);
}

template<class T>
bool same(const Placement<T>& a, const Placement<T>& b) {
    return same_bits(a.time, b.time) && same_bits(a.clip_time, b.clip_time) &&
           same_bits(a.parameter, b.parameter) && same(a.position, b.position) &&
           same(a.rotation, b.rotation);
}

template<class T>
bool same(const Pose<T>& a, const Pose<T>& b) {
    return same_bits(a.time, b.time) && same_bits(a.clip_time, b.clip_time) &&
           same_bits(a.parameter, b.parameter) && same(a.position, b.position) &&
           same(a.rotation, b.rotation) && same(a.velocity, b.velocity) &&
           same(a.angular_velocity, b.angular_velocity);
}

constexpr std::size_t point_count = 9;

template<class T>
std::vector<Vec3<T>> test_points() {
    orient::test::RandomQuats rq(17);
    std::vector<Vec3<T>> p;
    for (std::size_t k = 0; k < point_count; ++k)
        p.push_back(Vec3<T>{T(2 * double(k)), T(rq.uniform(-2, 2)), T(rq.uniform(-2, 2))});
    return p;
}

template<class T>
std::vector<T> key_times() {
    std::vector<T> t;
    for (std::size_t k = 0; k < point_count; ++k)
        t.push_back(T(0.5 * double(k * k) + double(k))); // uneven intervals
    return t;
}

template<class T>
std::vector<Quat<T>> track_keys() {
    orient::test::RandomQuats rq(18);
    std::vector<Quat<T>> q;
    for (std::size_t k = 0; k < point_count; ++k)
        q.push_back(rq.next<T>());
    return q;
}

/// The animations under test: a keyframed track on the key times, the rotation-minimising frame
/// at constant speed, and a look-at with banking off on the key times.
template<class T>
std::vector<PathAnimation<T>> animations() {
    const CatmullRomCurve<T> curve(test_points<T>());
    const Vec3<T> up{T(0), T(1), T(0)};
    std::vector<PathAnimation<T>> a;
    a.emplace_back(curve, PathTiming<T>::key_times(key_times<T>()),
                   PathOrientation<T>::keyframed(RotationTrack<T>(key_times<T>(), track_keys<T>(),
                                                                  TrackInterpolation::squad)));
    a.emplace_back(curve, PathTiming<T>::constant_speed(T(5)), PathOrientation<T>::follow_path(up));
    a.emplace_back(curve, PathTiming<T>::key_times(key_times<T>()),
                   PathOrientation<T>::look_at(Vec3<T>{T(3), T(6), T(1)}, up));
    return a;
}

/// Wall times inside and outside the clip (and the key times), random or sorted.
template<class T>
std::vector<T> test_times(std::size_t n, bool sorted) {
    std::mt19937_64 rng(19);
    const std::vector<T> keys = key_times<T>();
    std::uniform_real_distribution<double> u(-2.0, double(keys.back()) + 2.0);
    std::vector<T> t;
    for (std::size_t i = 0; i < n; ++i)
        t.push_back(i % 11 == 0 ? keys[i % keys.size()] : T(u(rng)));
    if (sorted) std::sort(t.begin(), t.end());
    return t;
}

template<class T>
class BatchPath : public ::testing::Test {};
TYPED_TEST_SUITE(BatchPath, orient::test::Scalars);

TYPED_TEST(BatchPath, EqualsTheAnimationElementByElement) {
    using T = TypeParam;
    const std::size_t n =
        std::size_t(orient::test::sweep_count(std::is_floating_point_v<T> ? 1500 : 60));
    for (const PathAnimation<T>& anim : animations<T>())
        for (const bool sorted : {false, true}) {
            const std::vector<T> times = test_times<T>(n, sorted);
            std::vector<Pose<T>> poses(n), poses3(n);
            std::vector<Placement<T>> places(n), places3(n);
            std::vector<Mat4<T>> mats(n);
            std::vector<T> px(n), py(n), pz(n), qx(n), qy(n), qz(n), qw(n);
            batch::sample<T>(anim, times, std::span(poses));
            batch::sample<T>(anim, times, std::span(poses3), batch::parallel(3, 1));
            batch::sample<T>(anim, times, std::span(places));
            batch::sample<T>(anim, times, std::span(places3), batch::parallel(3, 1));
            batch::sample<T>(anim, times, std::span(mats), batch::parallel(2, 1));
            batch::sample<T>(anim, times, batch::Vec3SoA<T>(px, py, pz),
                             batch::QuatSoA<T>(qx, qy, qz, qw));
            for (std::size_t i = 0; i < n; ++i) {
                const Pose<T> pose = anim.sample(times[i]);
                const Placement<T> place = anim.placement(times[i]);
                ASSERT_TRUE(same(poses[i], pose)) << "element " << i;
                ASSERT_TRUE(same(poses3[i], pose)) << "element " << i;
                ASSERT_TRUE(same(places[i], place)) << "element " << i;
                ASSERT_TRUE(same(places3[i], place)) << "element " << i;
                ASSERT_TRUE(mats[i] == to_mat4(place)) << "element " << i;
                ASSERT_TRUE(same(Vec3<T>{px[i], py[i], pz[i]}, place.position)) << i;
                ASSERT_TRUE(same(Quat<T>::from_xyzw(qx[i], qy[i], qz[i], qw[i]), place.rotation))
                    << "element " << i;
            }
        }
}

// At the key times (from 0, at rate 1) the keyframed animation is at the curve's points and
// turned by the track's keys, bit for bit (position(k) is P_k exactly, the track hits its keys):
// values known without the scalar path.
TYPED_TEST(BatchPath, KeyTimesGiveThePointsAndKeys) {
    using T = TypeParam;
    const PathAnimation<T> anim = animations<T>().front();
    const std::vector<T> times = key_times<T>();
    const std::vector<Vec3<T>> points = test_points<T>();
    std::vector<Placement<T>> out(times.size());
    batch::sample<T>(anim, times, std::span(out));
    for (std::size_t k = 0; k < times.size(); ++k) {
        EXPECT_EQ(out[k].parameter, T(static_cast<double>(k))) << "key " << k;
        EXPECT_TRUE(out[k].position == points[k]) << "point " << k;
        EXPECT_TRUE(same(out[k].rotation, anim.orientation().track()->keys()[k])) << "key " << k;
        EXPECT_LE(orient::test::error_in_eps(out[k].rotation, track_keys<T>()[k]), 1.0);
    }
}

TEST(BatchPathArguments, BadTimesAndLengthsThrowNamingTheElement) {
    const PathAnimation<double> anim = animations<double>()[1];
    std::vector<double> times(10, 1.0);
    times[5] = std::numeric_limits<double>::quiet_NaN();
    std::vector<Placement<double>> out(10);
    std::vector<Pose<double>> poses(10);
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        times[5] = bad;
        try {
            batch::sample<double>(anim, times, std::span(out));
            ADD_FAILURE() << "no throw";
        } catch (const invalid_input& e) {
            EXPECT_NE(std::string(e.what()).find("times[5]"), std::string::npos) << e.what();
        }
        EXPECT_THROW(batch::sample<double>(anim, times, std::span(poses)), invalid_input);
    }
    std::vector<Mat4<double>> short_out(9);
    EXPECT_THROW(batch::sample<double>(anim, std::vector<double>(10, 1.0), std::span(short_out)),
                 invalid_input);
    std::vector<double> x(10), y(10), z(10), w(10), s(9);
    EXPECT_THROW(batch::sample<double>(anim, std::vector<double>(10, 1.0),
                                       batch::Vec3SoA<double>(x, y, z),
                                       batch::QuatSoA<double>(x, y, z, s)),
                 invalid_input);
}

} // namespace
