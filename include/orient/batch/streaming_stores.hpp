// orient/batch/streaming_stores.hpp: how the memory-bound batch kernels write arrays larger than
// the cache: with non-temporal (streaming) stores, which go to memory without first reading the
// destination's cache lines.
//
// Why: an ordinary store to a line that is not in the cache reads the line first (read for
// ownership), so a kernel that reads two arrays and writes one moves four arrays' worth of
// bytes, and one that reads one and writes one moves three. Measured on the benchmark machine
// (an AMD EPYC virtual machine, 64 MB arrays of float): a copy loop 50 GB/s counted, the same loop
// with streaming stores 62 GB/s; the triad a[i] = b[i] + s·c[i] 48 against 67 GB/s. Streaming
// stores also leave the cache to the inputs. They are the wrong choice for an output that is read
// again soon and fits in the cache, which is why they are only the default above a size (detail::
// streaming_threshold_bytes) and the caller can choose (batch::parallel::output).
//
// How: with streaming on, a chunk of a call is computed in sub-blocks of streaming_block
// elements into buffers on the stack (in L1) and each buffer is copied out with 16-byte
// non-temporal stores (SSE2 `movntdq`; the bytes of a destination before its first 16-byte
// boundary and after its last, with ordinary stores), then the chunk ends
// with `sfence`, so that its stores are visible to any thread that sees the chunk finished. The
// values written are the kernel's, bit for bit, either way, except where the compiler contracts
// multiply-adds into FMA: then, as with threads (batch::parallel), the sub-block edges decide
// which elements the vector loop computes and which its scalar remainder, and the two may round
// an element differently by an ulp. Other architectures have no such store here:
// stores::non_temporal is stores::cached there.
#pragma once

#include "always_inline.hpp"
#include "dispatch.hpp"
#include "loop.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <tuple>
#include <type_traits>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define ORIENT_BATCH_STREAMING_STORES 1
#else
#define ORIENT_BATCH_STREAMING_STORES 0
#endif

#if __has_include(<unistd.h>)
#include <unistd.h>
#endif

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch::detail {

/// Whether this target has the non-temporal stores the kernels use (x86 with SSE2).
inline constexpr bool has_streaming_stores = ORIENT_BATCH_STREAMING_STORES != 0;

/// Elements per sub-block of a streamed chunk whose outputs are Out...: four 64-byte cache lines
/// of each component array (64 float or 32 double elements; for arrays of structures, as many
/// elements as for their components' arrays). Chosen by measurement (two interleaved runs of the
/// speed benchmark's memory-bound kernels at N = 4,000,000, float, ns per element against ordinary
/// stores, with sub-blocks of 16 / 64 / 128 elements): rotate-by-many SoA 1.11 → 0.94 / 0.71 /
/// 0.84, product AoS 2.12 → 1.19 / 1.10 / 1.69, nlerp AoS 2.36 → 2.52 / 1.68 / 2.38. Small
/// sub-blocks pay the kernel's loop set-up too often; long runs of non-temporal stores stall the
/// core instead of overlapping with the next sub-block's loads.
template<class... Out>
inline constexpr std::size_t streaming_block = 256 / std::max({alignof(Out)...});

/// The output size, in bytes, from which stores::automatic streams: the last-level cache as the
/// C library reports it (sysconf(_SC_LEVEL3_CACHE_SIZE), else the L2 size), capped at 32 MiB and
/// at least 4 MiB; 16 MiB where the size is not reported. The cap because a virtual machine may
/// report the host's whole cache (this benchmark machine: 532 MB, of which one core sees a
/// fraction), and an output of 32 MiB or more is past the cache share of one core on current
/// x86 parts. Read once per program.
inline std::size_t streaming_threshold_bytes() {
    static const std::size_t threshold = [] {
        constexpr std::size_t mib = std::size_t(1) << 20;
        long size = 0;
#if defined(_SC_LEVEL3_CACHE_SIZE)
        size = sysconf(_SC_LEVEL3_CACHE_SIZE);
#endif
#if defined(_SC_LEVEL2_CACHE_SIZE)
        if (size <= 0) size = sysconf(_SC_LEVEL2_CACHE_SIZE);
#endif
        if (size <= 0) return 16 * mib;
        const auto reported = static_cast<std::size_t>(size);
        return reported < 4 * mib ? 4 * mib : reported > 32 * mib ? 32 * mib : reported;
    }();
    return threshold;
}

/// Whether a call that writes `output_bytes` in total streams them: stores::non_temporal does
/// where the target has the stores; stores::automatic does when the kernel streams by default
/// (`kernel_streams`), the output is at least streaming_threshold_bytes and it is not written in
/// place (an output that is one of the inputs is in the cache already when it is written, where
/// streaming gains nothing). Every kernel streams by default but those measured slower streamed
/// (on the benchmark machine, N = 4,000,000): the structure-of-arrays quaternion → matrix (nine
/// output arrays), and in double the structure-of-arrays matrix → quaternion and fast slerp,
/// which are nearly compute-bound there. Each says so where it calls this.
inline bool streams_output(const parallel& policy, std::size_t output_bytes, bool in_place,
                           bool kernel_streams = true) {
    if (!has_streaming_stores) return false;
    switch (policy.output) {
    case stores::cached:
        return false;
    case stores::non_temporal:
        return true;
    case stores::automatic:
        break;
    }
    // The threshold is at least 4 MiB: smaller outputs (the calls whose fixed cost matters) are
    // decided without reading it.
    constexpr std::size_t least_threshold = std::size_t(4) << 20;
    return kernel_streams && !in_place && output_bytes >= least_threshold &&
           output_bytes >= streaming_threshold_bytes();
}

/// Whether an output array starts where one of the inputs does (the kernels' in-place case: an
/// output either is an input exactly or overlaps none; for structure-of-arrays views, pass the
/// first component arrays).
template<class... In>
inline bool writes_in_place(const void* out, const In*... in) {
    return ((out == static_cast<const void*>(in)) || ...);
}

/// Copies `bytes` bytes from src to dst, the 16-byte-aligned part of dst with non-temporal
/// stores and the rest (a head before dst's first 16-byte boundary, a tail after its last) with
/// ordinary ones. src and dst do not overlap.
inline void copy_streaming(void* dst, const void* src, std::size_t bytes) {
#if ORIENT_BATCH_STREAMING_STORES
    auto* d = static_cast<unsigned char*>(dst);
    const auto* s = static_cast<const unsigned char*>(src);
    std::size_t head = (std::size_t(16) - reinterpret_cast<std::uintptr_t>(d) % 16) % 16;
    if (head > bytes) head = bytes;
    std::memcpy(d, s, head);
    d += head, s += head, bytes -= head;
    for (; bytes >= 64; d += 64, s += 64, bytes -= 64) {
        const __m128i v0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
        const __m128i v1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 16));
        const __m128i v2 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 32));
        const __m128i v3 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 48));
        _mm_stream_si128(reinterpret_cast<__m128i*>(d), v0);
        _mm_stream_si128(reinterpret_cast<__m128i*>(d + 16), v1);
        _mm_stream_si128(reinterpret_cast<__m128i*>(d + 32), v2);
        _mm_stream_si128(reinterpret_cast<__m128i*>(d + 48), v3);
    }
    for (; bytes >= 16; d += 16, s += 16, bytes -= 16)
        _mm_stream_si128(reinterpret_cast<__m128i*>(d),
                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(s)));
    std::memcpy(d, s, bytes);
#else
    std::memcpy(dst, src, bytes);
#endif
}

/// Orders the non-temporal stores before every later store (`sfence`), so that a thread that
/// sees a chunk finished sees its output.
inline void streaming_fence() {
#if ORIENT_BATCH_STREAMING_STORES
    _mm_sfence();
#endif
}

/// streaming_block elements of Out, uninitialised, on the stack (Out is trivially copyable: the
/// storage's bytes are its objects, C++20 implicit object creation).
template<class Out, std::size_t Count>
struct StreamingBuffer {
    static_assert(std::is_trivially_copyable_v<Out>);
    alignas(64) unsigned char bytes[sizeof(Out) * Count];
    Out* data() { return std::launder(reinterpret_cast<Out*>(bytes)); }
};

/// One chunk [begin, end) of run_writing's streamed form (see there): out of line, so that the
/// ordinary form, which the small and in-cache calls take, compiles as it would alone; flattened
/// (every call in it inlined), so that the kernel is inlined into the loop over the sub-blocks:
/// with the kernels' two loops (orient/batch/loop.hpp, for_each_index) GCC called it out of line
/// once per sub-block, and the array-of-structures nlerp at N = 4,000,000 took 9.5–10.4 ms
/// against 6.2–6.5 (flattened 5.6–5.8; fast slerp 8.4 → 7.4, normalize 4.2 → 4.0; float, -O3,
/// -march=native).
template<class Kernel, class... Out>
[[gnu::noinline, gnu::flatten]] void run_streamed_chunk(std::size_t begin, std::size_t end,
                                                        const Kernel& kernel, Out*... out) {
    constexpr std::size_t block = streaming_block<Out...>;
    std::tuple<StreamingBuffer<Out, block>...> buffers;
    for (std::size_t first = begin; first < end; first += block) {
        const std::size_t count = end - first < block ? end - first : block;
        std::apply(
            [&](auto&... b) {
                call_kernel<scalar_of<std::tuple_element_t<0, std::tuple<Out...>>>>(
                    kernel, first, count, b.data()...);
                (copy_streaming(out + first, b.data(), count * sizeof(Out)), ...);
            },
            buffers);
    }
    streaming_fence();
}

/// Runs a kernel that writes output arrays out... (one pointer per array: the array-of-structures
/// output, or each component array of a structure-of-arrays one) over [0, n) as `policy` says
/// (detail::run, with the kernel's own automatic minimum per thread): kernel(first, count,
/// dst...) computes elements [first, first + count) and writes element first + e of output k at
/// dst_k[e]. With `streaming` (streams_output), dst are stack buffers of at most streaming_block
/// elements, copied out by copy_streaming (run_streamed_chunk); otherwise they are out + first and
/// a chunk is one call. Each call goes through call_kernel (orient/batch/dispatch.hpp: compiled
/// for AVX2 where the build lacks it and the processor has it).
template<class Kernel, class... Out>
inline void run_writing(const parallel& policy, std::size_t n, std::size_t automatic_per_thread,
                        bool streaming, const Kernel& kernel, Out*... out) {
    constexpr bool can_stream = (std::is_trivially_copyable_v<Out> && ...) && has_streaming_stores;
    run(
        policy, n,
        [&](std::size_t begin, std::size_t end) {
            if constexpr (can_stream) {
                if (streaming) [[unlikely]] {
                    run_streamed_chunk(begin, end, kernel, out...);
                    return;
                }
            }
            call_kernel<scalar_of<std::tuple_element_t<0, std::tuple<Out...>>>>(
                kernel, begin, end - begin, (out + begin)...);
        },
        automatic_per_thread);
}

} // namespace orient::batch::detail

ORIENT_BATCH_DIAGNOSTICS_END
