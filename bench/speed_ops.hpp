// bench/speed_ops.hpp: the speed benchmarks, as templates over the scalar, registered by the
// bench/speed_*.cpp files (see bench/speed.cpp for names, libraries and peer conventions).
//
// The benchmarks are spread over several translation units on purpose: GCC stops inlining once a
// unit has grown by --param inline-unit-growth, and in one file with every instantiation the later
// loops (orient's, Eigen's and glm's alike) were timed with calls left in them.
#pragma once

#include "speed_inputs.hpp"

#include <orient/track.hpp>

#include <glm/gtx/euler_angles.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace orient::bench {

template<class T>
inline const char* scalar_name() {
    return std::is_same_v<T, float> ? "float" : "double";
}

template<class Vec>
void keep(Vec& out) {
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
}

/// Registers `<op>/<library>/<scalar>/<n>`; body(state, n) times its loop over n elements.
template<class T, class Body>
void add(const std::string& op, const std::string& library, std::size_t n, double bytes_per_element,
         Body body) {
    const std::string name = op + "/" + library + "/" + scalar_name<T>() + "/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
        body(state, n);
        const auto items = state.iterations() * static_cast<std::int64_t>(n);
        state.SetItemsProcessed(items);
        state.SetBytesProcessed(
            static_cast<std::int64_t>(static_cast<double>(items) * bytes_per_element));
    });
}

/// Times out[i] = f(i) for i < n. The output is written once before timing: Eigen's and glm's
/// types are not initialised by their constructors, so their fresh vectors would otherwise page
/// fault inside the timed loop.
template<class Out, class F>
void time_map(benchmark::State& state, std::size_t n, std::vector<Out>& out, F f) {
    if (n > 0) std::fill(out.begin(), out.end(), f(0));
    for ([[maybe_unused]] auto _ : state) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = f(i);
        keep(out);
    }
}

inline constexpr double slerp_t = 0.3;
inline const batch::parallel two_threads(2);

template<class T>
void quaternion_ops(std::size_t n) {
    using Q = Quat<T>;
    const double qb = sizeof(Q), vb = sizeof(Vec3<T>), mb = sizeof(Mat3<T>);
    const T t = T(slerp_t);

    // Hamilton product a ⊗ b.
    add<T>("quat_product", "orient", n, 3 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.a[i] * in.b[i]; });
    });
    add<T>("quat_product", "orient_batch", n, 3 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::multiply<T>(in.a, in.b, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("quat_product", mt ? "orient_soa_mt2" : "orient_soa", n, 3 * qb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::multiply<T>(in.a.view(), in.b.view(), out.view(),
                                          mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("quat_product", "eigen", n, 3 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.a[i] * in.b[i]; });
    });
    add<T>("quat_product", "glm", n, 3 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.a[i] * in.b[i]; });
    });

    // Rotating vectors, one rotation each.
    add<T>("rotate_vec3", "orient", n, qb + 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Vec3<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return rotate(in.a[i], in.v[i]); });
    });
    add<T>("rotate_vec3", "orient_batch", n, qb + 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Vec3<T>> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::rotate<T>(in.a, in.v, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("rotate_vec3", mt ? "orient_soa_mt2" : "orient_soa", n, qb + 2 * vb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   VecColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::rotate<T>(in.a.view(), in.v.view(), out.view(),
                                        mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("rotate_vec3", "eigen", n, qb + 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenVec<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) -> EigenVec<T> { return in.a[i] * in.v[i]; });
    });
    add<T>("rotate_vec3", "glm", n, qb + 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmVec<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.a[i] * in.v[i]; });
    });

    // Rotating many vectors by one rotation.
    add<T>("rotate_vec3_by_one", "orient", n, 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Vec3<T>> out(n);
        const Q q = in.a[0];
        time_map(st, n, out, [&](std::size_t i) { return rotate(q, in.v[i]); });
    });
    add<T>("rotate_vec3_by_one", "orient_batch", n, 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Vec3<T>> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::rotate(in.a[0], std::span<const Vec3<T>>(in.v), std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("rotate_vec3_by_one", mt ? "orient_soa_mt2" : "orient_soa", n, 2 * vb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   const Q q = inputs<OrientInputs, T>(n).a[0];
                   VecColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::rotate<T>(q, in.v.view(), out.view(),
                                        mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("rotate_vec3_by_one", "eigen", n, 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenVec<T>> out(n);
        const EigenQuat<T> q = in.a[0];
        time_map(st, n, out, [&](std::size_t i) -> EigenVec<T> { return q * in.v[i]; });
    });
    add<T>("rotate_vec3_by_one", "glm", n, 2 * vb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmVec<T>> out(n);
        const GlmQuat<T> q = in.a[0];
        time_map(st, n, out, [&](std::size_t i) { return q * in.v[i]; });
    });

    // Quaternion → 3×3 matrix.
    add<T>("quat_to_mat3", "orient", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Mat3<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return to_mat3(in.a[i]); });
    });
    add<T>("quat_to_mat3", "orient_batch", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Mat3<T>> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::to_mat3<T>(in.a, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("quat_to_mat3", mt ? "orient_soa_mt2" : "orient_soa", n, qb + mb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   MatColumns<T> out(n);
                   const auto view = out.view();
                   for ([[maybe_unused]] auto _ : st)
                       batch::to_mat3<T>(in.a.view(), view, mt ? two_threads : batch::parallel()),
                           keep(out.m[0]);
               });
    add<T>("quat_to_mat3", "eigen", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenMat<T>> out(n);
        time_map(st, n, out,
                 [&](std::size_t i) -> EigenMat<T> { return in.a[i].toRotationMatrix(); });
    });
    add<T>("quat_to_mat3", "glm", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmMat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return glm::mat3_cast(in.a[i]); });
    });

    // 3×3 matrix → quaternion.
    add<T>("mat3_to_quat", "orient", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return to_quat(in.m[i]); });
    });
    add<T>("mat3_to_quat", "orient_batch", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::to_quat<T>(std::span<const Mat3<T>>(in.m), std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("mat3_to_quat", mt ? "orient_soa_mt2" : "orient_soa", n, qb + mb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   const auto view = in.m.view();
                   for ([[maybe_unused]] auto _ : st)
                       batch::to_quat<T>(view, out.view(), mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("mat3_to_quat", "eigen", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return EigenQuat<T>(in.m[i]); });
    });
    add<T>("mat3_to_quat", "glm", n, qb + mb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return glm::quat_cast(in.m[i]); });
    });

    // Normalisation of non-unit quaternions.
    add<T>("normalize", "orient", n, 2 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return normalize(in.scaled[i]); });
    });
    add<T>("normalize", "orient_batch", n, 2 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::normalize<T>(in.scaled, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("normalize", mt ? "orient_soa_mt2" : "orient_soa", n, 2 * qb,
               [mt](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::normalize<T>(in.scaled.view(), out.view(),
                                           mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("normalize", "eigen", n, 2 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.scaled[i].normalized(); });
    });
    add<T>("normalize", "glm", n, 2 * qb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return glm::normalize(in.scaled[i]); });
    });

    // slerp (accurate), at t = 0.3.
    add<T>("slerp", "orient", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return slerp(in.a[i], in.b[i], t); });
    });
    add<T>("slerp", "orient_batch", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::slerp<T>(in.a, in.b, t, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("slerp", mt ? "orient_soa_mt2" : "orient_soa", n, 3 * qb,
               [mt, t](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::slerp<T>(in.a.view(), in.b.view(), t, out.view(),
                                       mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("slerp", "eigen", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return in.a[i].slerp(t, in.b[i]); });
    });
    add<T>("slerp", "glm", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return glm::slerp(in.a[i], in.b[i], t); });
    });

    // nlerp, at t = 0.3, shortest path.
    add<T>("nlerp", "orient", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return nlerp(in.a[i], in.b[i], t); });
    });
    add<T>("nlerp", "orient_batch", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::nlerp<T>(in.a, in.b, t, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("nlerp", mt ? "orient_soa_mt2" : "orient_soa", n, 3 * qb,
               [mt, t](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::nlerp<T>(in.a.view(), in.b.view(), t, out.view(),
                                       mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
    add<T>("nlerp", "eigen", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) {
            const T s = in.a[i].dot(in.b[i]) < T(0) ? -t : t;
            EigenQuat<T> r;
            r.coeffs() = in.a[i].coeffs() * (T(1) - t) + in.b[i].coeffs() * s;
            return r.normalized();
        });
    });
    add<T>("nlerp", "glm", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) {
            const T s = glm::dot(in.a[i], in.b[i]) < T(0) ? -t : t;
            return glm::normalize(in.a[i] * (T(1) - t) + in.b[i] * s);
        });
    });

    // Fast slerp (Eberly's polynomial; the peers have none: compare with their slerp).
    add<T>("slerp_fast", "orient", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return slerp_fast(in.a[i], in.b[i], t); });
    });
    add<T>("slerp_fast", "orient_batch", n, 3 * qb, [t](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::slerp_fast<T>(in.a, in.b, t, std::span(out)), keep(out);
    });
    for (const bool mt : {false, true})
        add<T>("slerp_fast", mt ? "orient_soa_mt2" : "orient_soa", n, 3 * qb,
               [mt, t](auto& st, std::size_t n) {
                   auto& in = inputs<SoaInputs, T>(n);
                   QuatColumns<T> out(n);
                   for ([[maybe_unused]] auto _ : st)
                       batch::slerp_fast<T>(in.a.view(), in.b.view(), t, out.view(),
                                            mt ? two_threads : batch::parallel()),
                           keep(out.x);
               });
}

template<class T>
void representation_ops(std::size_t n) {
    using Q = Quat<T>;
    const double qb = sizeof(Q), ab = sizeof(AxisAngle<T>), eb = 3 * sizeof(T),
                 mb = sizeof(Mat3<T>);

    // Axis/angle → quaternion and back.
    add<T>("axis_angle_to_quat", "orient", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        time_map(st, n, out, [&](std::size_t i) { return to_quat(in.aa[i]); });
    });
    add<T>("axis_angle_to_quat", "orient_batch", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::to_quat<T>(std::span<const AxisAngle<T>>(in.aa), std::span(out)), keep(out);
    });
    add<T>("axis_angle_to_quat", "eigen", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return EigenQuat<T>(in.aa[i]); });
    });
    add<T>("axis_angle_to_quat", "glm", n, ab + qb, [](auto& st, std::size_t n) {
        auto& g = inputs<GlmInputs, T>(n);
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out,
                 [&](std::size_t i) { return glm::angleAxis(in.aa[i].angle, g.axis[i]); });
    });
    add<T>("quat_to_axis_angle", "orient", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<AxisAngle<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return to_axis_angle(in.a[i]); });
    });
    add<T>("quat_to_axis_angle", "orient_batch", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<AxisAngle<T>> out(n);
        for ([[maybe_unused]] auto _ : st)
            batch::to_axis_angle<T>(in.a, std::span(out)), keep(out);
    });
    add<T>("quat_to_axis_angle", "eigen", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<EigenInputs, T>(n);
        std::vector<Eigen::AngleAxis<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) { return Eigen::AngleAxis<T>(in.a[i]); });
    });
    add<T>("quat_to_axis_angle", "glm", n, ab + qb, [](auto& st, std::size_t n) {
        auto& in = inputs<GlmInputs, T>(n);
        std::vector<std::pair<GlmVec<T>, T>> out(n);
        time_map(st, n, out, [&](std::size_t i) {
            return std::pair<GlmVec<T>, T>(glm::axis(in.a[i]), glm::angle(in.a[i]));
        });
    });

    // Euler angles, Tait–Bryan ZYX (intrinsic; aerospace yaw, pitch, roll) and proper ZXZ.
    for (const bool proper : {false, true}) {
        const EulerSequence s = proper ? seq::ZXZ : seq::ZYX;
        const std::string to = proper ? "euler_zxz_to_quat" : "euler_zyx_to_quat";
        const std::string from = proper ? "quat_to_euler_zxz" : "quat_to_euler_zyx";
        const auto angles = [proper](OrientInputs<T>& in) -> std::vector<std::array<T, 3>>& {
            return proper ? in.zxz : in.zyx;
        };
        add<T>(to, "orient", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            const auto& e = angles(in);
            std::vector<Q> out(n);
            time_map(st, n, out, [&](std::size_t i) { return to_quat(EulerAngles<T>(s, e[i])); });
        });
        add<T>(to, "orient_batch", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            const auto& e = angles(in);
            std::vector<Q> out(n);
            for ([[maybe_unused]] auto _ : st)
                batch::to_quat<T>(e, s, std::span(out)), keep(out);
        });
        add<T>(to, "eigen", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            const auto& e = angles(in);
            std::vector<EigenQuat<T>> out(n);
            using AA = Eigen::AngleAxis<T>;
            const EigenVec<T> second = proper ? EigenVec<T>::UnitX() : EigenVec<T>::UnitY();
            const EigenVec<T> third = proper ? EigenVec<T>::UnitZ() : EigenVec<T>::UnitX();
            time_map(st, n, out, [&](std::size_t i) {
                return EigenQuat<T>(AA(e[i][0], EigenVec<T>::UnitZ()) * AA(e[i][1], second) *
                                    AA(e[i][2], third));
            });
        });
        add<T>(to, "glm", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            const auto& e = angles(in);
            std::vector<GlmQuat<T>> out(n);
            if (proper)
                time_map(st, n, out, [&](std::size_t i) {
                    return glm::quat_cast(glm::eulerAngleZXZ(e[i][0], e[i][1], e[i][2]));
                });
            else // quat(vec3(x, y, z)) is intrinsic ZYX(z, y, x)
                time_map(st, n, out, [&](std::size_t i) {
                    return GlmQuat<T>(GlmVec<T>(e[i][2], e[i][1], e[i][0]));
                });
        });
        add<T>(from, "orient", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            std::vector<std::array<T, 3>> out(n);
            time_map(st, n, out, [&](std::size_t i) { return to_euler(in.a[i], s).angles.angles; });
        });
        add<T>(from, "orient_batch", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            std::vector<std::array<T, 3>> out(n);
            for ([[maybe_unused]] auto _ : st)
                batch::to_euler<T>(in.a, s, std::span(out)), keep(out);
        });
        for (const bool mt : {false, true})
            add<T>(from, mt ? "orient_soa_mt2" : "orient_soa", n, eb + qb,
                   [=](auto& st, std::size_t n) {
                       auto& in = inputs<SoaInputs, T>(n);
                       std::vector<T> e0(n), e1(n), e2(n);
                       const batch::EulerAnglesSoA<T> out(e0, e1, e2);
                       for ([[maybe_unused]] auto _ : st)
                           batch::to_euler<T>(in.a.view(), s, out, {},
                                              default_gimbal_lock_tolerance<T>(),
                                              mt ? two_threads : batch::parallel()),
                               keep(e0);
                   });
        // From rotation matrices: orient through the quaternion (scalar and batch,
        // orient/batch/convert.hpp), Eigen's eulerAngles on the matrix itself.
        const std::string from_matrix = proper ? "mat3_to_euler_zxz" : "mat3_to_euler_zyx";
        add<T>(from_matrix, "orient", n, eb + mb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            std::vector<std::array<T, 3>> out(n);
            time_map(st, n, out, [&](std::size_t i) { return to_euler(in.m[i], s).angles.angles; });
        });
        add<T>(from_matrix, "orient_batch", n, eb + mb, [=](auto& st, std::size_t n) {
            auto& in = inputs<OrientInputs, T>(n);
            std::vector<std::array<T, 3>> out(n);
            for ([[maybe_unused]] auto _ : st)
                batch::to_euler<T>(in.m, s, std::span(out)), keep(out);
        });
        add<T>(from_matrix, "eigen", n, eb + mb, [=](auto& st, std::size_t n) {
            auto& in = inputs<EigenInputs, T>(n);
            std::vector<EigenVec<T>> out(n);
            const int second = proper ? 0 : 1, third = proper ? 2 : 0;
            time_map(st, n, out, [&](std::size_t i) -> EigenVec<T> {
                return in.m[i].eulerAngles(2, second, third);
            });
        });
        add<T>(from, "eigen", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<EigenInputs, T>(n);
            std::vector<EigenVec<T>> out(n);
            const int second = proper ? 0 : 1, third = proper ? 2 : 0;
            time_map(st, n, out, [&](std::size_t i) -> EigenVec<T> {
                return in.a[i].toRotationMatrix().eulerAngles(2, second, third);
            });
        });
        add<T>(from, "glm", n, eb + qb, [=](auto& st, std::size_t n) {
            auto& in = inputs<GlmInputs, T>(n);
            std::vector<GlmVec<T>> out(n);
            if (proper)
                time_map(st, n, out, [&](std::size_t i) {
                    GlmVec<T> r;
                    glm::extractEulerAngleZXZ(glm::mat4_cast(in.a[i]), r.x, r.y, r.z);
                    return r;
                });
            else
                time_map(st, n, out, [&](std::size_t i) { return glm::eulerAngles(in.a[i]); });
        });
    }
}

/// Sampling a 100-key rotation track at n random times in [0, 99].
template<class T>
void track_ops(std::size_t n) {
    using Q = Quat<T>;
    const double bytes = sizeof(T) + sizeof(Q);
    const auto keys = [] {
        auto& in = inputs<OrientInputs, T>(100);
        std::vector<T> times(100);
        for (std::size_t k = 0; k < 100; ++k)
            times[k] = T(k);
        return std::pair(times, std::vector<Q>(in.a.begin(), in.a.begin() + 100));
    };
    for (const auto& [mode, name] :
         {std::pair(TrackInterpolation::linear, "track_linear"),
          std::pair(TrackInterpolation::squad, "track_squad"),
          std::pair(TrackInterpolation::cubic_spline, "track_cubic_spline")})
        add<T>(name, "orient", n, bytes, [=, mode = mode](auto& st, std::size_t n) {
            const auto keyed = keys();
            const auto& times = keyed.first;
            const auto& k = keyed.second;
            const RotationTrack<T> track(times, k, mode);
            auto& in = inputs<OrientInputs, T>(n);
            std::vector<Q> out(n);
            time_map(st, n, out, [&](std::size_t i) { return track.rotation_at(in.times[i]); });
        });
    // batch::sample (orient/batch/track.hpp): the same samples, one cursor per chunk.
    add<T>("track_linear", "orient_batch", n, bytes, [=](auto& st, std::size_t n) {
        const auto keyed = keys();
        const RotationTrack<T> track(keyed.first, keyed.second, TrackInterpolation::linear);
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<Q> out(n);
        const std::span<const T> times(in.times.data(), n);
        for ([[maybe_unused]] auto _ : st)
            batch::sample<T>(track, times, std::span(out)), keep(out);
    });
    // The peers' linear track as a user writes it: binary search, then their slerp.
    add<T>("track_linear", "eigen", n, bytes, [=](auto& st, std::size_t n) {
        auto keyed = keys();
        const auto& times = keyed.first;
        auto& k = keyed.second;
        std::vector<EigenQuat<T>> ek;
        for (std::size_t j = 1; j < k.size(); ++j) // hemisphere-aligned, as orient's track
            if (dot(k[j - 1], k[j]) < T(0)) k[j] = -k[j];
        for (const Q& q : k)
            ek.push_back(to_eigen(q));
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<EigenQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) {
            const T t = in.times[i];
            const std::size_t j = std::min<std::size_t>(
                98, static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                             times.begin()) -
                        1);
            return ek[j].slerp((t - times[j]) / (times[j + 1] - times[j]), ek[j + 1]);
        });
    });
    add<T>("track_linear", "glm", n, bytes, [=](auto& st, std::size_t n) {
        const auto keyed = keys();
        const auto& times = keyed.first;
        const auto& k = keyed.second;
        std::vector<GlmQuat<T>> gk;
        for (const Q& q : k)
            gk.push_back(to_glm(q));
        auto& in = inputs<OrientInputs, T>(n);
        std::vector<GlmQuat<T>> out(n);
        time_map(st, n, out, [&](std::size_t i) {
            const T t = in.times[i];
            const std::size_t j = std::min<std::size_t>(
                98, static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                             times.begin()) -
                        1);
            return glm::slerp(gk[j], gk[j + 1], (t - times[j]) / (times[j + 1] - times[j]));
        });
    });
}

/// STREAM copy (c = a) and triad (a = b + s·c) over arrays of N quaternions' bytes: the memory
/// bandwidth the batch kernels are compared with at N = 4,000,000.
template<class T>
void stream_ops(std::size_t n) {
    const std::size_t count = 4 * n; // scalars in N quaternions
    const double qb = sizeof(Quat<T>);
    add<T>("stream_copy", "stream", n, 2 * qb, [count](auto& st, std::size_t) {
        std::vector<T> a(count, T(1)), c(count);
        for ([[maybe_unused]] auto _ : st) {
            std::copy(a.begin(), a.end(), c.begin());
            keep(c);
        }
    });
    add<T>("stream_triad", "stream", n, 3 * qb, [count](auto& st, std::size_t) {
        std::vector<T> a(count), b(count, T(1)), c(count, T(2));
        const T s = T(3);
        for ([[maybe_unused]] auto _ : st) {
            T* pa = a.data();
            const T *pb = b.data(), *pc = c.data();
            for (std::size_t i = 0; i < count; ++i)
                pa[i] = pb[i] + s * pc[i];
            keep(a);
        }
    });
#if defined(__SSE2__)
    // The same copy and triad with non-temporal stores (SSE2 movnt*, 16 bytes each; the arrays
    // are 16-byte aligned, operator new's alignment): no read of the destination's lines first.
    // The ceiling of the kernels that stream their output (orient/batch/streaming_stores.hpp);
    // bench_table.py reports it beside STREAM, which stays the goal's reference.
    add<T>("stream_copy_nt", "stream", n, 2 * qb, [count](auto& st, std::size_t) {
        std::vector<T> a(count, T(1)), c(count);
        for ([[maybe_unused]] auto _ : st) {
            const auto* pa = reinterpret_cast<const __m128i*>(a.data());
            auto* pc = reinterpret_cast<__m128i*>(c.data());
            for (std::size_t i = 0; i < count * sizeof(T) / 16; ++i)
                _mm_stream_si128(pc + i, _mm_loadu_si128(pa + i));
            _mm_sfence();
            keep(c);
        }
    });
    add<T>("stream_triad_nt", "stream", n, 3 * qb, [count](auto& st, std::size_t) {
        std::vector<T> a(count), b(count, T(1)), c(count, T(2));
        for ([[maybe_unused]] auto _ : st) {
            T* pa = a.data();
            const T *pb = b.data(), *pc = c.data();
            if constexpr (std::is_same_v<T, float>) {
                const __m128 s = _mm_set1_ps(3.0f);
                for (std::size_t i = 0; i < count; i += 4)
                    _mm_stream_ps(pa + i, _mm_add_ps(_mm_loadu_ps(pb + i),
                                                     _mm_mul_ps(s, _mm_loadu_ps(pc + i))));
            } else {
                const __m128d s = _mm_set1_pd(3.0);
                for (std::size_t i = 0; i < count; i += 2)
                    _mm_stream_pd(pa + i, _mm_add_pd(_mm_loadu_pd(pb + i),
                                                     _mm_mul_pd(s, _mm_loadu_pd(pc + i))));
            }
            _mm_sfence();
            keep(a);
        }
    });
#endif
}

/// Clock calibration: 100,000 dependent integer additions per iteration, one cycle each on every
/// x86-64 core, so items per second is the core clock in Hz.
inline void clock_calibration() {
#if defined(__x86_64__)
    benchmark::RegisterBenchmark("clock_add_chain/cpu/int64/100000", [](benchmark::State& st) {
        for ([[maybe_unused]] auto _ : st) {
            std::uint64_t x = 0;
            for (int i = 0; i < 1000; ++i)
                asm volatile(".rept 100\n\tadd $1, %0\n\t.endr" : "+r"(x));
            benchmark::DoNotOptimize(x);
        }
        st.SetItemsProcessed(st.iterations() * 100000);
    });
#endif
}

} // namespace orient::bench
