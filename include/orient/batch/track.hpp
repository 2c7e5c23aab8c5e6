// orient/batch/track.hpp: a RotationTrack (orient/track/rotation_track.hpp) sampled at many
// times: rotations, or rotations with their angular velocities, into arrays of orient's types or
// a structure of arrays.
//
// Element i is track.rotation_at(times[i]) (or track.evaluate(times[i])) bit for bit: the same
// code per element. A chunk (batch::parallel's unit of work) whose times are in non-decreasing
// order samples through one TrackCursor, so times that stay in one interval skip the interval
// search; other chunks sample without one (a cursor left by a random previous time is a hint that
// mostly misses, and its test a branch that mispredicts). Either way the result is the same and
// does not depend on the order of the times. Conventions as the track's: the time unit of its keys,
// quaternions in the track's hemisphere-aligned sign, angular velocity in the world frame in rad
// per time unit. Bad input: a time the track refuses (NaN; with OutOfRange::extend, an infinite
// time or one so far outside the keys that the curve overflows) throws invalid_input naming the
// element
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

/// Whether [first, last) is in non-decreasing order (no t[i + 1] < t[i]; a NaN compares false, so
/// it does not break the order: the samplers only use the answer to choose a cursor, which
/// leaves the results unchanged either way). One pass without an early exit, which vectorises.
template<class T>
inline bool in_order(const T* first, const T* last) {
    bool descends = false;
    for (const T* p = first; p + 1 < last; ++p)
        descends |= p[1] < p[0];
    return !descends;
}

/// The loop of the samplers at many times (here and batch/path.hpp): for i in [0, times.size())
/// as `policy` splits it, write(i, at(times[i], c)) with c a Cursor of the chunk when the chunk's
/// times are in order and nullptr otherwise (file comment); a refusal's message gets the
/// element's index and time.
template<class Cursor, Scalar T, class At, class Write>
inline void sample_times(std::span<const T> times, const parallel& policy, const At& at,
                         const Write& write) {
    const T* pt = times.data();
    run(
        policy, times.size(),
        [&](std::size_t begin, std::size_t end) {
            Cursor cursor;
            Cursor* const c = in_order(pt + begin, pt + end) ? &cursor : nullptr;
            std::size_t i = begin;
            try {
                for (; i < end; ++i)
                    write(i, at(pt[i], c));
            } catch (const invalid_input& e) {
                throw invalid_input(orient::detail::describe("batch::sample: times[", i,
                                                             "] = ", pt[i], ": ", e.what()));
            }
        },
        costly_elements_per_thread);
}

/// sample_times over a track: `derivatives` selects evaluate (with ω) or rotation_at.
template<Scalar T, class Write>
inline void sample_track(const RotationTrack<T>& track, std::span<const T> times, bool derivatives,
                         const parallel& policy, const Write& write) {
    sample_times<TrackCursor>(
        times, policy,
        [&](const T& t, TrackCursor* c) {
            if (derivatives) return c ? track.evaluate(t, *c) : track.evaluate(t);
            return TrackSample<T>{c ? track.rotation_at(t, *c) : track.rotation_at(t), {}, {}};
        },
        write);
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
