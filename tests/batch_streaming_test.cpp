// Non-temporal output stores of the batch kernels (orient/batch/streaming_stores.hpp): when a call
// streams (the policy's `output`, and the automatic choice by size and in-place), copy_streaming
// itself (every destination offset and length, the bytes around left alone), and every streamed
// kernel writing the same bytes as with ordinary stores: both layouts, float and double, lengths
// around the sub-block and chunk sizes, misaligned destinations, in place, several threads, and
// one call large enough to stream by default.
//
// The comparisons are bit for bit: this program is built without FMA contraction (the project's
// -ffp-contract=off, no -march), where a kernel rounds every element alike wherever the sub-block
// edges fall.
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <new>
#include <span>
#include <string>
#include <vector>

namespace {

using orient::Mat3;
using orient::Quat;
using orient::Vec3;
namespace batch = orient::batch;
using batch::stores;

const batch::parallel cached = batch::parallel().with_output(stores::cached);
const batch::parallel streamed = batch::parallel().with_output(stores::non_temporal);

TEST(BatchStreamingTest, PolicyDecidesWhetherACallStreams) {
    using batch::detail::streams_output;
    const std::size_t threshold = batch::detail::streaming_threshold_bytes();
    EXPECT_GE(threshold, std::size_t(4) << 20);
    EXPECT_LE(threshold, std::size_t(32) << 20);
    EXPECT_EQ(batch::parallel().output, stores::automatic);
    EXPECT_EQ(batch::parallel(3).with_output(stores::cached).threads, 3u);

    const bool has = batch::detail::has_streaming_stores;
#if defined(__x86_64__) || defined(__SSE2__)
    EXPECT_TRUE(has);
#endif
    // cached never streams; non_temporal always does where the target has the stores, even in
    // place and for small outputs.
    EXPECT_FALSE(streams_output(cached, threshold * 4, false));
    EXPECT_EQ(streams_output(streamed, 16, true), has);
    EXPECT_EQ(streams_output(streamed, 16, false, false), has);
    // automatic: from the threshold on, not in place, for the kernels that stream by default.
    const batch::parallel automatic;
    EXPECT_FALSE(streams_output(automatic, threshold - 1, false));
    EXPECT_EQ(streams_output(automatic, threshold, false), has);
    EXPECT_FALSE(streams_output(automatic, threshold, true));
    EXPECT_FALSE(streams_output(automatic, threshold * 4, false, false));
}

TEST(BatchStreamingTest, WritesInPlaceComparesFirstArrays) {
    std::vector<float> a(8), b(8), c(8);
    EXPECT_TRUE(batch::detail::writes_in_place(a.data(), b.data(), a.data()));
    EXPECT_FALSE(batch::detail::writes_in_place(c.data(), a.data(), b.data()));
    EXPECT_FALSE(batch::detail::writes_in_place(a.data() + 1, a.data()));
}

TEST(BatchStreamingTest, CopyStreamingCopiesExactlyTheBytes) {
    std::vector<unsigned char> src(400), dst(480);
    for (std::size_t i = 0; i < src.size(); ++i)
        src[i] = static_cast<unsigned char>(i * 7 + 3);
    // Every offset of the destination within 16 bytes (the non-temporal stores' alignment) and
    // every length up to 300 bytes: lengths shorter than the head, head and tail alone, whole
    // 64-byte groups and 16-byte rests.
    for (std::size_t offset = 0; offset < 32; ++offset)
        for (std::size_t bytes = 0; bytes <= 300; ++bytes) {
            std::fill(dst.begin(), dst.end(), 0xA5);
            batch::detail::copy_streaming(dst.data() + 64 + offset, src.data() + 1, bytes);
            batch::detail::streaming_fence();
            ASSERT_EQ(std::memcmp(dst.data() + 64 + offset, src.data() + 1, bytes), 0)
                << "offset " << offset << ", " << bytes << " bytes";
            for (std::size_t i = 0; i < 64 + offset; ++i)
                ASSERT_EQ(dst[i], 0xA5) << "byte before, offset " << offset << ", " << bytes;
            for (std::size_t i = 64 + offset + bytes; i < dst.size(); ++i)
                ASSERT_EQ(dst[i], 0xA5) << "byte after, offset " << offset << ", " << bytes;
        }
}

/// Inputs of every streamed kernel for n elements, in both layouts.
template<class T>
struct Inputs {
    std::vector<Quat<T>> a, b;
    std::vector<Vec3<T>> v;
    std::vector<Mat3<T>> m;
    std::vector<T> t;
    std::vector<T> ax, ay, az, aw, bx, by, bz, bw, vx, vy, vz;
    std::array<std::vector<T>, 9> mc;
    Quat<T> one; // the one rotation of the one-by-many forms

    explicit Inputs(std::size_t n) {
        orient::test::RandomQuats rng(0x5eed + n);
        one = rng.next<T>();
        for (std::size_t i = 0; i < n; ++i) {
            a.push_back(rng.next<T>());
            // Every 7th pair more than a quarter turn apart the short way (the path's sign), and
            // every 11th element scaled (normalize's and to_mat3's non-unit input).
            Quat<T> q = rng.next<T>();
            if (i % 7 == 0 && dot(a.back(), q) > T(0)) q = -q;
            b.push_back(i % 11 == 0 ? q * T(1.5) : q);
            v.push_back(
                Vec3<T>{T(rng.uniform(-3, 3)), T(rng.uniform(-3, 3)), T(rng.uniform(-3, 3))});
            m.push_back(to_mat3(a.back()));
            t.push_back(T(rng.uniform(-0.25, 1.25)));
        }
        for (std::size_t i = 0; i < n; ++i) {
            ax.push_back(a[i].x), ay.push_back(a[i].y), az.push_back(a[i].z), aw.push_back(a[i].w);
            bx.push_back(b[i].x), by.push_back(b[i].y), bz.push_back(b[i].z), bw.push_back(b[i].w);
            vx.push_back(v[i].x), vy.push_back(v[i].y), vz.push_back(v[i].z);
            for (std::size_t k = 0; k < 9; ++k)
                mc[k].push_back(m[i](static_cast<int>(k / 3), static_cast<int>(k % 3)));
        }
    }
    batch::QuatSoA<const T> soa_a() const { return {ax, ay, az, aw}; }
    batch::QuatSoA<const T> soa_b() const { return {bx, by, bz, bw}; }
    batch::Vec3SoA<const T> soa_v() const { return {vx, vy, vz}; }
    batch::Mat3SoA<const T> soa_m() const {
        std::array<std::span<const T>, 9> s;
        for (std::size_t k = 0; k < 9; ++k)
            s[k] = mc[k];
        return batch::Mat3SoA<const T>(s);
    }
};

/// Output storage of `components` arrays of n elements, every array starting `shift` scalars
/// into its bytes (so that the destination is not 16-byte aligned for most shifts), with guard
/// bytes after it. The bytes are allocated as unsigned char, so the elements the kernels write
/// there are created implicitly (C++20), as in the kernels' own stack buffers.
template<class T>
struct Outputs {
    std::vector<std::vector<unsigned char>> storage;
    std::size_t n, shift;
    Outputs(std::size_t components, std::size_t n_, std::size_t shift_)
        : storage(components, std::vector<unsigned char>((n_ * 9 + shift_ + 16) * sizeof(T), 0xA5)),
          n(n_), shift(shift_) {}
    template<class E = T>
    E* at(std::size_t k) {
        return std::launder(reinterpret_cast<E*>(storage[k].data() + shift * sizeof(T)));
    }
    template<class E>
    std::span<E> aos() {
        return {at<E>(0), n};
    }
    batch::QuatSoA<T> quats() { return {{at(0), n}, {at(1), n}, {at(2), n}, {at(3), n}}; }
    batch::Vec3SoA<T> vecs() { return {{at(0), n}, {at(1), n}, {at(2), n}}; }
    batch::Mat3SoA<T> mats() {
        std::array<std::span<T>, 9> s;
        for (std::size_t k = 0; k < 9; ++k)
            s[k] = {at(k), n};
        return batch::Mat3SoA<T>(s);
    }
};

/// The kernels that can stream, each as: run it with `policy` into out (fresh Outputs).
template<class T>
using Kernel = std::function<void(const Inputs<T>&, Outputs<T>&, const batch::parallel&)>;

template<class T>
std::vector<std::pair<const char*, std::pair<std::size_t, Kernel<T>>>> kernels() {
    using I = const Inputs<T>&;
    using O = Outputs<T>&;
    using P = const batch::parallel&;
    const T t = T(0.3);
    // Name, then (scalars per element in the first output array's layout: 1 for SoA, the
    // element's for AoS; components), kernel.
    return {
        {"multiply",
         {4, [](I in, O o, P p) { batch::multiply<T>(in.a, in.b, o.template aos<Quat<T>>(), p); }}},
        {"multiply one left",
         {4,
          [](I in, O o, P p) { batch::multiply<T>(in.one, in.b, o.template aos<Quat<T>>(), p); }}},
        {"multiply one right",
         {4,
          [](I in, O o, P p) { batch::multiply<T>(in.a, in.one, o.template aos<Quat<T>>(), p); }}},
        {"multiply SoA",
         {0, [](I in, O o, P p) { batch::multiply<T>(in.soa_a(), in.soa_b(), o.quats(), p); }}},
        {"multiply one SoA",
         {0, [](I in, O o, P p) { batch::multiply<T>(in.one, in.soa_b(), o.quats(), p); }}},
        {"rotate",
         {3, [](I in, O o, P p) { batch::rotate<T>(in.a, in.v, o.template aos<Vec3<T>>(), p); }}},
        {"rotate by one",
         {3, [](I in, O o, P p) { batch::rotate<T>(in.one, in.v, o.template aos<Vec3<T>>(), p); }}},
        {"rotate SoA",
         {0, [](I in, O o, P p) { batch::rotate<T>(in.soa_a(), in.soa_v(), o.vecs(), p); }}},
        {"rotate by one SoA",
         {0, [](I in, O o, P p) { batch::rotate<T>(in.one, in.soa_v(), o.vecs(), p); }}},
        {"to_mat3",
         {9, [](I in, O o, P p) { batch::to_mat3<T>(in.b, o.template aos<Mat3<T>>(), p); }}},
        {"to_mat3 SoA", {0, [](I in, O o, P p) { batch::to_mat3<T>(in.soa_b(), o.mats(), p); }}},
        {"to_quat",
         {4,
          [](I in, O o, P p) {
              batch::to_quat<T>(std::span<const Mat3<T>>(in.m), o.template aos<Quat<T>>(), p);
          }}},
        {"to_quat SoA", {0, [](I in, O o, P p) { batch::to_quat<T>(in.soa_m(), o.quats(), p); }}},
        {"normalize",
         {4, [](I in, O o, P p) { batch::normalize<T>(in.b, o.template aos<Quat<T>>(), p); }}},
        {"normalize SoA",
         {0, [](I in, O o, P p) { batch::normalize<T>(in.soa_b(), o.quats(), p); }}},
        {"nlerp",
         {4,
          [t](I in, O o, P p) { batch::nlerp<T>(in.a, in.b, t, o.template aos<Quat<T>>(), p); }}},
        {"nlerp per pair",
         {4,
          [](I in, O o, P p) {
              batch::nlerp<T>(in.a, in.b, std::span<const T>(in.t), o.template aos<Quat<T>>(), p);
          }}},
        {"nlerp SoA",
         {0, [t](I in, O o, P p) { batch::nlerp<T>(in.soa_a(), in.soa_b(), t, o.quats(), p); }}},
        {"slerp_fast",
         {4, [t](I in, O o,
                 P p) { batch::slerp_fast<T>(in.a, in.b, t, o.template aos<Quat<T>>(), p); }}},
        {"slerp_fast per pair",
         {4,
          [](I in, O o, P p) {
              batch::slerp_fast<T>(in.a, in.b, std::span<const T>(in.t), o.template aos<Quat<T>>(),
                                   p);
          }}},
        {"slerp_fast SoA",
         {0,
          [t](I in, O o, P p) { batch::slerp_fast<T>(in.soa_a(), in.soa_b(), t, o.quats(), p); }}},
        {"slerp",
         {4,
          [t](I in, O o, P p) { batch::slerp<T>(in.a, in.b, t, o.template aos<Quat<T>>(), p); }}},
        {"slerp SoA",
         {0, [t](I in, O o, P p) { batch::slerp<T>(in.soa_a(), in.soa_b(), t, o.quats(), p); }}},
        {"slerp SoA per pair",
         {0,
          [](I in, O o, P p) {
              batch::slerp<T>(in.soa_a(), in.soa_b(), std::span<const T>(in.t), o.quats(), p);
          }}},
        {"slerp_fast SoA per pair",
         {0,
          [](I in, O o, P p) {
              batch::slerp_fast<T>(in.soa_a(), in.soa_b(), std::span<const T>(in.t), o.quats(), p);
          }}},
    };
}

/// Number of output component arrays of a kernel (AoS: one).
std::size_t components_of(const char* name) {
    const std::string s(name);
    if (s.find("SoA") == std::string::npos) return 1;
    if (s.rfind("rotate", 0) == 0) return 3;
    if (s.rfind("to_mat3", 0) == 0) return 9;
    return 4;
}

template<class T>
void expect_streamed_equals_cached() {
    // Lengths: empty, shorter than a sub-block (64 float / 32 double elements), around one and
    // two sub-blocks and a chunk edge (64), and a longer one with a remainder.
    for (const std::size_t n : {0u, 1u, 5u, 31u, 32u, 33u, 63u, 64u, 65u, 129u, 1000u}) {
        const Inputs<T> in(n);
        for (const auto& [name, spec] : kernels<T>()) {
            const auto& [scalars, kernel] = spec;
            const std::size_t components = components_of(name);
            const std::size_t per = scalars == 0 ? 1 : scalars;
            for (const std::size_t shift : {std::size_t(0), std::size_t(1), std::size_t(3)}) {
                Outputs<T> reference(components, n, shift), out(components, n, shift);
                kernel(in, reference, cached);
                kernel(in, out, streamed);
                for (std::size_t k = 0; k < components; ++k)
                    ASSERT_EQ(out.storage[k], reference.storage[k])
                        << name << ", n " << n << ", shift " << shift << ", array " << k << " ("
                        << per * n << " scalars)";
            }
        }
    }
}

TEST(BatchStreamingTest, StreamedKernelsWriteTheSameBytesFloat) {
    expect_streamed_equals_cached<float>();
}
TEST(BatchStreamingTest, StreamedKernelsWriteTheSameBytesDouble) {
    expect_streamed_equals_cached<double>();
}

TEST(BatchStreamingTest, StreamedInPlaceAndOnThreadsEqualsCached) {
    const std::size_t n = 5000;
    const Inputs<float> in(n);
    std::vector<Quat<float>> reference(n);
    batch::multiply<float>(in.a, in.b, std::span(reference), cached);

    // In place: out = a, forced to stream (automatic never streams in place).
    std::vector<Quat<float>> a = in.a;
    batch::multiply<float>(a, in.b, std::span(a), streamed);
    EXPECT_EQ(std::memcmp(a.data(), reference.data(), n * sizeof(Quat<float>)), 0);

    // Three threads, chunks of at least 64 elements: each chunk streams its own part and fences.
    std::vector<Quat<float>> threaded(n);
    batch::multiply<float>(in.a, in.b, std::span(threaded),
                           batch::parallel(3, 64).with_output(stores::non_temporal));
    EXPECT_EQ(std::memcmp(threaded.data(), reference.data(), n * sizeof(Quat<float>)), 0);

    std::vector<Quat<float>> normalized(n), normalized_reference(n);
    batch::normalize<float>(in.b, std::span(normalized_reference), cached);
    std::vector<Quat<float>> b = in.b;
    batch::normalize<float>(b, std::span(b), streamed);
    EXPECT_EQ(std::memcmp(b.data(), normalized_reference.data(), n * sizeof(Quat<float>)), 0);
}

TEST(BatchStreamingTest, LargeCallStreamsByDefaultAndMatchesTheScalarProduct) {
    if (orient::test::sanitized) GTEST_SKIP() << "tens of MB under the sanitizers";
    // Just over the threshold, so that stores::automatic streams.
    const std::size_t n = batch::detail::streaming_threshold_bytes() / sizeof(Quat<float>) + 77;
    ASSERT_TRUE(!batch::detail::has_streaming_stores ||
                batch::detail::streams_output(batch::parallel(), n * sizeof(Quat<float>), false));
    orient::test::RandomQuats rng(99);
    std::vector<Quat<float>> a(n), b(n), out(n);
    for (std::size_t i = 0; i < n; i += 4096)
        a[i] = rng.next<float>(), b[i] = rng.next<float>();
    for (std::size_t i = 0; i < n; ++i)
        if (i % 4096 != 0) a[i] = a[i - i % 4096], b[i] = b[i - i % 4096];
    batch::multiply<float>(a, b, std::span(out));
    for (std::size_t i = 0; i < n; i += i + 1 < n && i + 997 >= n ? n - 1 - i : 997) {
        const Quat<float> expected = a[i] * b[i]; // the scalar product the kernel applies
        ASSERT_EQ(std::memcmp(&out[i], &expected, sizeof(Quat<float>)), 0) << i;
    }
}

} // namespace
