// tests/batch_track_test.cpp: orient/batch/track.hpp, a RotationTrack sampled at many times,
// against the track's own rotation_at and evaluate element by element (the same bits), for
// every interpolation mode, random and sorted times (inside, at and outside the keys), the
// structure-of-arrays output, several threads, and bad input.
#include "support/orient_test.hpp"

#include <orient/batch.hpp>
#include <orient/track.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using orient::Quat;
using orient::RotationTrack;
using orient::TrackInterpolation;
using orient::Vec3;
namespace batch = orient::batch;

template<class T>
bool same_bits(const T& a, const T& b) {
    using std::signbit;
    if constexpr (std::is_floating_point_v<T>)
        return a == b && signbit(a) == signbit(b);
    else
        return a == b; // Boost types: equal values (their signed zeros compare equal)
}

template<class T>
void expect_same(const Quat<T>& a, const Quat<T>& b, std::size_t i) {
    EXPECT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z) &&
                same_bits(a.w, b.w))
        << "element " << i << ": " << a << " vs " << b;
}

template<class T>
RotationTrack<T> test_track(TrackInterpolation mode, orient::OutOfRange range) {
    orient::test::RandomQuats rq(5);
    std::vector<T> times;
    std::vector<Quat<T>> keys;
    T t(0);
    for (int k = 0; k < 12; ++k) {
        times.push_back(t);
        keys.push_back(rq.next<T>());
        t += T(0.25) + T(rq.uniform(0, 2)); // uneven intervals
    }
    orient::TrackOptions<T> options;
    options.out_of_range = range;
    return RotationTrack<T>(times, keys, mode, options);
}

/// Times inside, at and outside the keys, in random order; `sorted` sorts them.
template<class T>
std::vector<T> test_times(const RotationTrack<T>& track, std::size_t n, bool sorted) {
    std::mt19937_64 rng(9);
    const auto keys = track.times();
    const T lo = keys.front(), hi = keys.back();
    std::uniform_real_distribution<double> u(double(lo) - 1, double(hi) + 1);
    std::vector<T> t;
    for (std::size_t i = 0; i < n; ++i)
        t.push_back(i % 7 == 0 ? keys[i % keys.size()] : T(u(rng)));
    if (sorted) std::sort(t.begin(), t.end());
    return t;
}

template<class T>
class BatchTrack : public ::testing::Test {};
TYPED_TEST_SUITE(BatchTrack, orient::test::Scalars);

TYPED_TEST(BatchTrack, EqualsTheTrackElementByElementInEveryMode) {
    using T = TypeParam;
    const std::size_t n =
        std::size_t(orient::test::sweep_count(std::is_floating_point_v<T> ? 3000 : 120));
    for (const TrackInterpolation mode :
         {TrackInterpolation::step, TrackInterpolation::linear, TrackInterpolation::squad,
          TrackInterpolation::cubic_spline})
        for (const orient::OutOfRange range :
             {orient::OutOfRange::clamp, orient::OutOfRange::extend})
            for (const bool sorted : {false, true}) {
                const RotationTrack<T> track = test_track<T>(mode, range);
                const std::vector<T> times = test_times(track, n, sorted);
                std::vector<Quat<T>> r(n), r3(n), rv(n);
                std::vector<Vec3<T>> w(n);
                batch::sample<T>(track, times, std::span(r));
                batch::sample<T>(track, times, std::span(r3), batch::parallel(3, 1));
                batch::sample<T>(track, times, std::span(rv), std::span(w));
                std::vector<T> x(n), y(n), z(n), ww(n);
                batch::sample<T>(track, times, batch::QuatSoA<T>(x, y, z, ww));
                for (std::size_t i = 0; i < n; ++i) {
                    const orient::TrackSample<T> s = track.evaluate(times[i]);
                    expect_same(r[i], track.rotation_at(times[i]), i);
                    expect_same(r3[i], r[i], i);
                    expect_same(rv[i], s.rotation, i);
                    EXPECT_TRUE(same_bits(w[i].x, s.angular_velocity.x) &&
                                same_bits(w[i].y, s.angular_velocity.y) &&
                                same_bits(w[i].z, s.angular_velocity.z))
                        << "element " << i;
                    expect_same(Quat<T>::from_xyzw(x[i], y[i], z[i], ww[i]), r[i], i);
                }
            }
}

// The keys themselves come back exactly (an independent check of the values, not only of the
// equality with the scalar path).
TYPED_TEST(BatchTrack, KeyTimesGiveTheKeys) {
    using T = TypeParam;
    const RotationTrack<T> track =
        test_track<T>(TrackInterpolation::linear, orient::OutOfRange::clamp);
    const std::vector<T> times(track.times().begin(), track.times().end());
    std::vector<Quat<T>> r(times.size());
    batch::sample<T>(track, times, std::span(r));
    for (std::size_t i = 0; i < times.size(); ++i)
        EXPECT_LE(orient::test::error_in_eps(r[i], track.keys()[i]), 1.0) << "key " << i;
}

TEST(BatchTrackArguments, BadTimesAndLengthsThrowNamingTheElement) {
    const RotationTrack<double> track =
        test_track<double>(TrackInterpolation::squad, orient::OutOfRange::extend);
    std::vector<double> times(10, 1.0);
    times[5] = std::numeric_limits<double>::quiet_NaN();
    std::vector<Quat<double>> out(10);
    try {
        batch::sample<double>(track, times, std::span(out));
        ADD_FAILURE() << "no throw";
    } catch (const orient::invalid_input& e) {
        EXPECT_NE(std::string(e.what()).find("times[5]"), std::string::npos) << e.what();
    }
    times[5] = std::numeric_limits<double>::infinity();
    EXPECT_THROW(batch::sample<double>(track, times, std::span(out)), orient::invalid_input);
    std::vector<Quat<double>> short_out(9);
    EXPECT_THROW(batch::sample<double>(track, std::vector<double>(10, 1.0), std::span(short_out)),
                 orient::invalid_input);
}

} // namespace
