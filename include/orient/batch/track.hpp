// orient/batch/track.hpp: a RotationTrack (orient/track/rotation_track.hpp) sampled at many
// times: rotations, or rotations with their angular velocities, into arrays of orient's types or
// a structure of arrays.
//
// Element i is track.rotation_at(times[i]) (or track.evaluate(times[i])) bit for bit: the same
// code per element. Each chunk (each thread) keeps one TrackCursor, so times that stay in one
// interval, as sorted times mostly do, skip the interval search; the result does not depend on
// the order of the times. Conventions as the track's: the time unit of its keys, quaternions in
// the track's hemisphere-aligned sign, angular velocity in the world frame in rad per time unit.
// Bad input: a time the track refuses (NaN; with OutOfRange::extend, an infinite time or one so
// far outside the keys that the curve overflows) throws invalid_input naming the element
// (`batch::sample: times[i] = …: …`); elements before it are written, the others are not (with
// several threads, other chunks' elements may be). Every
// array of a call has the same length (invalid_input otherwise); outputs must not overlap
// `times`.
#pragma once

#include "../track/rotation_track.hpp"
#include "loop.hpp"
#include "soa.hpp"

#include <span>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// Calls write(i, sample) for i in [0, times.size()) as `policy` splits it, one cursor per chunk;
/// `derivatives` selects evaluate (with ω) or rotation_at.
template<Scalar T, class Write>
inline void sample_track(const RotationTrack<T>& track, std::span<const T> times, bool derivatives,
                         const parallel& policy, const Write& write) {
    const T* pt = times.data();
    run(
        policy, times.size(),
        [&](std::size_t begin, std::size_t end) {
            TrackCursor cursor;
            std::size_t i = begin;
            try {
                for (; i < end; ++i) {
                    if (derivatives)
                        write(i, track.evaluate(pt[i], cursor));
                    else
                        write(i, TrackSample<T>{track.rotation_at(pt[i], cursor), {}, {}});
                }
            } catch (const invalid_input& e) {
                throw invalid_input(orient::detail::describe("batch::sample: times[", i,
                                                             "] = ", pt[i], ": ", e.what()));
            }
        },
        costly_elements_per_thread);
}

} // namespace detail

/// out[i] = track.rotation_at(times[i]). Throws invalid_input for a bad time (file comment) or
/// arrays of different lengths.
template<Scalar T>
inline void sample(const RotationTrack<T>& track, std::type_identity_t<std::span<const T>> times,
                   std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), out.size());
    Quat<T>* po = out.data();
    detail::sample_track(track, times, false, policy,
                         [po](std::size_t i, const TrackSample<T>& s) { po[i] = s.rotation; });
}

/// The same into a structure of arrays.
template<Scalar T>
inline void sample(const RotationTrack<T>& track, std::type_identity_t<std::span<const T>> times,
                   const QuatSoA<T>& out, const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), out.size());
    T *ox = out.x.data(), *oy = out.y.data(), *oz = out.z.data(), *ow = out.w.data();
    detail::sample_track(track, times, false, policy, [=](std::size_t i, const TrackSample<T>& s) {
        ox[i] = s.rotation.x, oy[i] = s.rotation.y, oz[i] = s.rotation.z, ow[i] = s.rotation.w;
    });
}

/// rotations[i], angular_velocities[i] = track.evaluate(times[i]).rotation, .angular_velocity
/// (world frame, rad per time unit). Throws as sample above.
template<Scalar T>
inline void sample(const RotationTrack<T>& track, std::type_identity_t<std::span<const T>> times,
                   std::span<Quat<T>> rotations, std::span<Vec3<T>> angular_velocities,
                   const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), rotations.size());
    detail::check_sizes("sample", times.size(), angular_velocities.size());
    Quat<T>* pr = rotations.data();
    Vec3<T>* pw = angular_velocities.data();
    detail::sample_track(track, times, true, policy, [=](std::size_t i, const TrackSample<T>& s) {
        pr[i] = s.rotation, pw[i] = s.angular_velocity;
    });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
