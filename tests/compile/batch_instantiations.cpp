// Compiled, not run, by the test batch_headers_warning_free_<compiler> (tests/CMakeLists.txt):
// every batch kernel of orient/batch.hpp instantiated for float and double, so that a build of
// the headers with optimisation (where clang reports loops it was asked to vectorise and could
// not, and GCC its -O2-only warnings) is seen to be free of warnings with -Werror.
#include <orient/batch.hpp>

namespace orient {

template<class T>
void instantiate_batch_kernels(std::span<const Quat<T>> a, std::span<const Quat<T>> b,
                               std::span<Quat<T>> o, std::span<const Vec3<T>> v,
                               std::span<Vec3<T>> vo, std::span<Mat3<T>> m, std::span<const T> t,
                               batch::QuatSoA<const T> sa, batch::QuatSoA<const T> sb,
                               batch::QuatSoA<T> so, batch::Vec3SoA<const T> sv,
                               batch::Vec3SoA<T> svo, batch::Mat3SoA<T> sm,
                               std::span<std::array<T, 3>> e, std::span<AxisAngle<T>> aa,
                               const RotationTrack<T>& track, const batch::parallel& p) {
    batch::multiply<T>(a, b, o, p);
    batch::multiply<T>(a[0], b, o, p);
    batch::multiply<T>(a, b[0], o, p);
    batch::multiply<T>(sa, sb, so, p);
    batch::multiply<T>(a[0], sb, so, p);
    batch::rotate<T>(a, v, vo, p);
    batch::rotate<T>(a[0], v, vo, p);
    batch::rotate<T>(sa, sv, svo, p);
    batch::rotate<T>(a[0], sv, svo, p);
    batch::to_mat3<T>(a, m, p);
    batch::to_mat3<T>(sa, sm, p);
    batch::to_quat<T>(std::span<const Mat3<T>>(m), o, p);
    batch::to_quat<T>(batch::Mat3SoA<const T>(sm), so, p);
    batch::normalize<T>(a, o, p);
    batch::normalize<T>(sa, so, p);
    batch::nlerp<T>(a, b, T(0.3), o, p);
    batch::nlerp<T>(a, b, t, o, p);
    batch::nlerp<T>(sa, sb, T(0.3), so, p);
    batch::slerp_fast<T>(a, b, T(0.3), o, p);
    batch::slerp_fast<T>(sa, sb, T(0.3), so, p);
    batch::slerp<T>(a, b, T(0.3), o, p);
    batch::slerp<T>(a, b, t, o, p);
    batch::slerp<T>(sa, sb, T(0.3), so, p);
    batch::slerp_fast<T>(a, b, t, o, p);
    batch::slerp<T>(sa, sb, t, so, p);
    batch::slerp_fast<T>(sa, sb, t, so, p);
    batch::to_euler<T>(a, seq::zyx, e, {}, default_gimbal_lock_tolerance<T>(), p);
    batch::to_quat<T>(std::span<const std::array<T, 3>>(e), seq::zxz, o, p);
    batch::to_axis_angle<T>(a, aa, p);
    batch::to_quat<T>(std::span<const AxisAngle<T>>(aa), o, p);
    batch::sample<T>(track, t, o, p);
}

template void instantiate_batch_kernels<float>(
    std::span<const Quat<float>>, std::span<const Quat<float>>, std::span<Quat<float>>,
    std::span<const Vec3<float>>, std::span<Vec3<float>>, std::span<Mat3<float>>,
    std::span<const float>, batch::QuatSoA<const float>, batch::QuatSoA<const float>,
    batch::QuatSoA<float>, batch::Vec3SoA<const float>, batch::Vec3SoA<float>,
    batch::Mat3SoA<float>, std::span<std::array<float, 3>>, std::span<AxisAngle<float>>,
    const RotationTrack<float>&, const batch::parallel&);
template void instantiate_batch_kernels<double>(
    std::span<const Quat<double>>, std::span<const Quat<double>>, std::span<Quat<double>>,
    std::span<const Vec3<double>>, std::span<Vec3<double>>, std::span<Mat3<double>>,
    std::span<const double>, batch::QuatSoA<const double>, batch::QuatSoA<const double>,
    batch::QuatSoA<double>, batch::Vec3SoA<const double>, batch::Vec3SoA<double>,
    batch::Mat3SoA<double>, std::span<std::array<double, 3>>, std::span<AxisAngle<double>>,
    const RotationTrack<double>&, const batch::parallel&);

template<class T>
void instantiate_batch_convert(std::span<const Mat3<T>> m3, std::span<const Mat4<T>> m4,
                               std::span<const AxisAngle<T>> aa,
                               std::span<const RotationVector<T>> rv,
                               std::span<const std::array<T, 3>> e, std::span<Quat<T>> q,
                               std::span<Mat3<T>> om3, std::span<Mat4<T>> om4,
                               std::span<AxisAngle<T>> oaa, std::span<RotationVector<T>> orv,
                               std::span<std::array<T, 3>> oe, std::span<bool> locked,
                               const batch::parallel& p) {
    batch::to_quat<T>(m4, q, p);
    batch::to_mat3<T>(m4, om3, p);
    batch::to_mat3<T>(aa, om3, p);
    batch::to_mat3<T>(rv, om3, p);
    batch::to_mat3<T>(e, seq::zyx, om3, p);
    batch::to_mat4<T>(std::span<const Quat<T>>(q), om4, p);
    batch::to_mat4<T>(m3, om4, p);
    batch::to_mat4<T>(aa, om4, p);
    batch::to_mat4<T>(rv, om4, p);
    batch::to_mat4<T>(e, seq::ZXZ, om4, p);
    batch::to_axis_angle<T>(m3, oaa, p);
    batch::to_axis_angle<T>(m4, oaa, p);
    batch::to_axis_angle<T>(rv, oaa, p);
    batch::to_axis_angle<T>(e, seq::XYZ, oaa, p);
    batch::to_rotation_vector<T>(m3, orv, p);
    batch::to_rotation_vector<T>(m4, orv, p);
    batch::to_rotation_vector<T>(aa, orv, p);
    batch::to_rotation_vector<T>(e, seq::yxy, orv, p);
    const T tol = default_gimbal_lock_tolerance<T>();
    batch::to_euler<T>(m3, seq::ZYX, oe, locked, tol, p);
    batch::to_euler<T>(m4, seq::ZYX, oe, locked, tol, p);
    batch::to_euler<T>(aa, seq::ZYX, oe, locked, tol, p);
    batch::to_euler<T>(rv, seq::ZYX, oe, locked, tol, p);
    batch::to_euler<T>(e, seq::ZYX, seq::zxz, oe, locked, tol, p);
}

template<class T>
void instantiate_batch_convert_soa(batch::Mat3SoA<T> m, batch::EulerAnglesSoA<T> e,
                                   std::span<bool> locked, const batch::parallel& p) {
    const T tol = default_gimbal_lock_tolerance<T>();
    batch::to_euler<T>(batch::Mat3SoA<const T>(m), seq::ZYX, e, locked, tol, p);
    batch::to_mat3<T>(batch::EulerAnglesSoA<const T>(e), seq::xzx, m, p);
    batch::to_euler<T>(batch::EulerAnglesSoA<const T>(e), seq::xzx, seq::YXZ, e, locked, tol, p);
}
template void instantiate_batch_convert_soa<float>(batch::Mat3SoA<float>,
                                                   batch::EulerAnglesSoA<float>, std::span<bool>,
                                                   const batch::parallel&);
template void instantiate_batch_convert_soa<double>(batch::Mat3SoA<double>,
                                                    batch::EulerAnglesSoA<double>, std::span<bool>,
                                                    const batch::parallel&);

#define ORIENT_INSTANTIATE_BATCH_CONVERT(T)                                                        \
    template void instantiate_batch_convert<T>(                                                    \
        std::span<const Mat3<T>>, std::span<const Mat4<T>>, std::span<const AxisAngle<T>>,         \
        std::span<const RotationVector<T>>, std::span<const std::array<T, 3>>, std::span<Quat<T>>, \
        std::span<Mat3<T>>, std::span<Mat4<T>>, std::span<AxisAngle<T>>,                           \
        std::span<RotationVector<T>>, std::span<std::array<T, 3>>, std::span<bool>,                \
        const batch::parallel&);
ORIENT_INSTANTIATE_BATCH_CONVERT(float)
ORIENT_INSTANTIATE_BATCH_CONVERT(double)
#undef ORIENT_INSTANTIATE_BATCH_CONVERT

template<class T>
void instantiate_batch_path(const PathAnimation<T>& anim, std::span<const T> t,
                            std::span<Pose<T>> poses, std::span<Placement<T>> placements,
                            std::span<Mat4<T>> matrices, batch::Vec3SoA<T> positions,
                            batch::QuatSoA<T> rotations, const batch::parallel& p) {
    batch::sample<T>(anim, t, poses, p);
    batch::sample<T>(anim, t, placements, p);
    batch::sample<T>(anim, t, matrices, p);
    batch::sample<T>(anim, t, positions, rotations, p);
}

template void instantiate_batch_path<float>(const PathAnimation<float>&, std::span<const float>,
                                            std::span<Pose<float>>, std::span<Placement<float>>,
                                            std::span<Mat4<float>>, batch::Vec3SoA<float>,
                                            batch::QuatSoA<float>, const batch::parallel&);
template void instantiate_batch_path<double>(const PathAnimation<double>&, std::span<const double>,
                                             std::span<Pose<double>>, std::span<Placement<double>>,
                                             std::span<Mat4<double>>, batch::Vec3SoA<double>,
                                             batch::QuatSoA<double>, const batch::parallel&);

} // namespace orient
