// orient/batch/axis_angle.hpp: arrays of unit quaternions ⇄ arrays of axis/angle pairs and of
// rotation vectors.
//
// Conventions and preconditions as orient/convert/axis_angle.hpp (right-hand rule, radians, w ≥ 0
// out, angle in [0, π] out, identity → axis (1, 0, 0)). Each element is the scalar conversion, so
// results equal it bit for bit; they need sin, cos and atan2 per element, which the compiler does
// not vectorise without -ffast-math, so these loops run at the speed of the scalar functions (the
// batch form saves the call overhead and parallelises). Every array of a call has the same
// length (invalid_input otherwise).
#pragma once

#include "../convert/axis_angle.hpp"
#include "loop.hpp"
#include "soa.hpp"

namespace orient::batch {
namespace detail {

/// out[i] = convert(in[i]) over the policy's threads.
template<class In, class Out, class Convert>
inline void convert_each(std::string_view call, std::span<const In> in, std::span<Out> out,
                         const parallel& policy, Convert convert) {
    check_sizes(call, in.size(), out.size());
    const In* pi = in.data();
    Out* po = out.data();
    run(
        policy, in.size(),
        [=](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                po[i] = convert(pi[i]);
        },
        detail::costly_elements_per_thread);
}

} // namespace detail

/// out[i] = to_quat(aa[i]) (w ≥ 0). Precondition: unit axes.
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const AxisAngle<T>>> aa, std::span<Quat<T>> out,
                    const parallel& policy = parallel()) {
    detail::convert_each<AxisAngle<T>, Quat<T>>(
        "to_quat", aa, out, policy, [](const AxisAngle<T>& a) { return orient::to_quat(a); });
}

/// out[i] = to_axis_angle(q[i]): unit axis, angle in [0, π].
template<Scalar T>
inline void to_axis_angle(std::type_identity_t<std::span<const Quat<T>>> q,
                          std::span<AxisAngle<T>> out, const parallel& policy = parallel()) {
    detail::convert_each<Quat<T>, AxisAngle<T>>(
        "to_axis_angle", q, out, policy, [](const Quat<T>& a) { return orient::to_axis_angle(a); });
}

/// out[i] = to_quat(rv[i]) (w ≥ 0).
template<Scalar T>
inline void to_quat(std::type_identity_t<std::span<const RotationVector<T>>> rv,
                    std::span<Quat<T>> out, const parallel& policy = parallel()) {
    detail::convert_each<RotationVector<T>, Quat<T>>(
        "to_quat", rv, out, policy, [](const RotationVector<T>& r) { return orient::to_quat(r); });
}

/// out[i] = to_rotation_vector(q[i]), |out[i]| ≤ π.
template<Scalar T>
inline void to_rotation_vector(std::type_identity_t<std::span<const Quat<T>>> q,
                               std::span<RotationVector<T>> out,
                               const parallel& policy = parallel()) {
    detail::convert_each<Quat<T>, RotationVector<T>>(
        "to_rotation_vector", q, out, policy,
        [](const Quat<T>& a) { return orient::to_rotation_vector(a); });
}

} // namespace orient::batch
