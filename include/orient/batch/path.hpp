// orient/batch/path.hpp: a PathAnimation (orient/animation/path_animation.hpp) sampled at many
// wall times: whole poses, placements (position and rotation), or the placements' 4×4 model
// matrices, into arrays of orient's types.
//
// Element i is anim.sample(times[i]), anim.placement(times[i]) or to_mat4 of the latter, bit for
// bit: the same code per element. A chunk (batch::parallel's unit of work) whose times are in
// non-decreasing order samples through one PathCursor, so times that stay in one key interval skip
// the interval searches; other chunks sample without one (a cursor left by a random previous time
// is a hint that mostly misses, and its test a branch that mispredicts: measured 10-18 % slower
// than no cursor on random times). Either way the result is the same and does not depend on the
// order of the times. Conventions as the animation's: wall time in, world positions, body → world
// rotations, velocities per wall time unit (Pose), matrices with the rotation in the upper-left 3×3
// and the position in column 3. Bad input: a non-finite time throws invalid_input naming the
// element (`batch::sample: times[i] = …: …`); elements before it are written, the others are not
// (with several threads, other chunks' elements may be). Every array of a call has the same length
// (invalid_input otherwise); outputs must not overlap `times`. Threads: path sampling costs tens to
// hundreds of ns per element, so the automatic minimum per thread is
// detail::costly_elements_per_thread (4096 elements).
#pragma once

#include "../animation/path_animation.hpp"
#include "loop.hpp"
#include "soa.hpp"
#include "track.hpp" // detail::sample_times

#include <span>

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {

/// out[i] = anim.sample(times[i]): the whole pose (position, rotation, velocity, angular
/// velocity). Throws invalid_input for a non-finite time (file comment) or arrays of different
/// lengths.
template<Scalar T>
inline void sample(const PathAnimation<T>& anim, std::type_identity_t<std::span<const T>> times,
                   std::span<Pose<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), out.size());
    Pose<T>* po = out.data();
    detail::sample_times<PathCursor>(
        times, policy,
        [&](const T& t, PathCursor* c) { return c ? anim.sample(t, *c) : anim.sample(t); },
        [po](std::size_t i, const Pose<T>& p) { po[i] = p; });
}

/// out[i] = anim.placement(times[i]): position and rotation without the rates (for a derived
/// orientation a third of sample's work). Throws as sample above.
template<Scalar T>
inline void sample(const PathAnimation<T>& anim, std::type_identity_t<std::span<const T>> times,
                   std::span<Placement<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), out.size());
    Placement<T>* po = out.data();
    detail::sample_times<PathCursor>(
        times, policy,
        [&](const T& t, PathCursor* c) { return c ? anim.placement(t, *c) : anim.placement(t); },
        [po](std::size_t i, const Placement<T>& p) { po[i] = p; });
}

/// out[i] = to_mat4(anim.placement(times[i])): the body's model matrix (body → world) at each
/// time, for instance buffers. Throws as sample above.
template<Scalar T>
inline void sample(const PathAnimation<T>& anim, std::type_identity_t<std::span<const T>> times,
                   std::span<Mat4<T>> out, const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), out.size());
    Mat4<T>* po = out.data();
    detail::sample_times<PathCursor>(
        times, policy,
        [&](const T& t, PathCursor* c) { return c ? anim.placement(t, *c) : anim.placement(t); },
        [po](std::size_t i, const Placement<T>& p) { po[i] = to_mat4(p); });
}

/// positions[i], rotations[i] = anim.placement(times[i]).position, .rotation, into structures of
/// arrays. Throws as sample above.
template<Scalar T>
inline void sample(const PathAnimation<T>& anim, std::type_identity_t<std::span<const T>> times,
                   const Vec3SoA<T>& positions, const QuatSoA<T>& rotations,
                   const parallel& policy = parallel()) {
    detail::check_sizes("sample", times.size(), positions.size());
    detail::check_sizes("sample", times.size(), rotations.size());
    T *px = positions.x.data(), *py = positions.y.data(), *pz = positions.z.data();
    T *qx = rotations.x.data(), *qy = rotations.y.data(), *qz = rotations.z.data(),
      *qw = rotations.w.data();
    detail::sample_times<PathCursor>(
        times, policy,
        [&](const T& t, PathCursor* c) { return c ? anim.placement(t, *c) : anim.placement(t); },
        [=](std::size_t i, const Placement<T>& p) {
            px[i] = p.position.x, py[i] = p.position.y, pz[i] = p.position.z;
            qx[i] = p.rotation.x, qy[i] = p.rotation.y, qz[i] = p.rotation.z, qw[i] = p.rotation.w;
        });
}

} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
