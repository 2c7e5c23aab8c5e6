// orient/batch/loop.hpp: how orient's batch kernels loop: the vectorisation hint and the
// execution policy (single thread, or the span split in chunks over a pool of worker threads).
//
// Every batch kernel is a loop over element indices with no branch in its body
// (detail::for_each_index), so the compiler vectorises it at -O2 as at -O3 (SSE2 on any x86-64,
// AVX2/AVX-512 with -march=native); the library itself needs no particular -march and no OpenMP.
#pragma once

#include "always_inline.hpp"
#include "thread_pool.hpp"

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>

/// Placed before a kernel loop: tells the compiler that iterations are independent, so it need not
/// version the loop for aliasing between the many spans (more than GCC checks at run time).
/// Precondition of every batch kernel, stated there: an output span either is one of the inputs
/// exactly (in place, element i read before element i is written) or does not overlap any input.
/// Around the batch headers' code: clang reports a loop it was asked to vectorise and could not
/// (-Wpass-failed, on by default) at -O2 and up, and for some kernels it cannot (those over
/// Quat<T> elements, which it keeps scalar where GCC vectorises them). The loop is correct either
/// way and a user cannot act on the warning, so the batch headers turn it off for their own code
/// (push and pop: the user's code keeps it).
#if defined(__clang__)
#define ORIENT_BATCH_DIAGNOSTICS_BEGIN                                                             \
    _Pragma("clang diagnostic push") _Pragma("clang diagnostic ignored \"-Wpass-failed\"")
#define ORIENT_BATCH_DIAGNOSTICS_END _Pragma("clang diagnostic pop")
#else
#define ORIENT_BATCH_DIAGNOSTICS_BEGIN
#define ORIENT_BATCH_DIAGNOSTICS_END
#endif

/// Placed before for_each_index's block loop: that loop is not unrolled (see there why).
#if defined(__clang__)
#define ORIENT_BATCH_NO_UNROLL _Pragma("clang loop unroll(disable)")
#elif defined(__GNUC__)
#define ORIENT_BATCH_NO_UNROLL _Pragma("GCC unroll 1")
#else
#define ORIENT_BATCH_NO_UNROLL
#endif

#if defined(__clang__)
#define ORIENT_BATCH_INDEPENDENT _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define ORIENT_BATCH_INDEPENDENT _Pragma("GCC ivdep")
#else
#define ORIENT_BATCH_INDEPENDENT
#endif

/// Placed after a kernel loop body's parameter list (`[&](std::size_t i) ORIENT_BATCH_LOOP_BODY
/// {…}`): the lambda is inlined into for_each_index's loops, as a loop that calls it per element
/// would not vectorise (GCC at -O2 leaves a lambda of some tens of operations out of line).
#if defined(__GNUC__) || defined(__clang__)
#define ORIENT_BATCH_LOOP_BODY __attribute__((always_inline))
#else
#define ORIENT_BATCH_LOOP_BODY
#endif

ORIENT_BATCH_DIAGNOSTICS_BEGIN

namespace orient::batch {
namespace detail {

/// Indices per block of for_each_index: a multiple of the lane count of float and double in
/// every x86 vector width up to 512 bits (and of NEON's).
inline constexpr std::size_t index_block = 16;

/// body(i) for every i in [0, n), in order, as the loops of a batch kernel: blocks of
/// index_block indices, each a loop of that constant trip count, then the n mod index_block
/// others in one loop; both loops carry ORIENT_BATCH_INDEPENDENT (the kernels' precondition).
/// Why the blocks: at -O2 GCC 12 vectorises with its "very cheap" cost model, which takes a loop
/// only when the vector loop does all of its iterations, that is when the trip count is known to
/// be a multiple of the lane count. A loop over n elements therefore stayed scalar at -O2 (CMake's
/// RelWithDebInfo, Debian's default flags) while -O3 vectorised it. Measured on this project's
/// machine (Zen 5), array-of-structures calls on 2048 elements, x86-64-v3, GCC 12, TSC ticks
/// (2.1 GHz) per element at -O2 before → after (-O3 in parentheses), float: matrix →
/// quaternion 27.7 → 3.6 (3.6), quaternion → matrix 13.8 → 2.7 (2.7), normalize 10.1 → 2.0
/// (1.9), fast slerp 24.0 → 4.2 (4.0), quaternion → Euler 53.8 → 8.2 (8.2), product 2.1 → 1.2
/// (1.2); the rest in docs/speed.md. One loop to
/// n − n mod index_block vectorised at -O2 only where GCC still knew the bound's low bits: not
/// in the fast slerp (11.2 against 4.0) nor in the AVX-512 nlerp. The block loop is not unrolled
/// (ORIENT_BATCH_NO_UNROLL): at -O3 GCC unrolled the sixteen iterations of the short bodies (the
/// copies into blocks, orient/batch/blocks.hpp) before vectorising and left them scalar
/// (normalize 1.9 → 7.6). At -O3, and with clang (which vectorises either form at -O2), the
/// blocks measured within a few percent of the plain loop, but for the structure-of-arrays
/// matrix → quaternion at N = 4,000,000 (15–25 % slower; docs/speed.md). The last
/// n mod index_block elements run scalar at -O2 and vectorised at -O3; the values are the same
/// either way up to FMA contraction, as between the vector and scalar iterations of any loop.
template<class Body>
ORIENT_BATCH_ALWAYS_INLINE void for_each_index(std::size_t n, const Body& body) {
    std::size_t i = 0;
    for (; n - i >= index_block; i += index_block) {
        ORIENT_BATCH_INDEPENDENT
        ORIENT_BATCH_NO_UNROLL
        for (std::size_t k = 0; k < index_block; ++k)
            body(i + k);
    }
    ORIENT_BATCH_INDEPENDENT
    for (; i < n; ++i)
        body(i);
}

/// for_each_index for a body that returns a flag (a bool, or an integer 0 or 1 of type Flag):
/// whether any call returned a non-zero one. One loop to n − n mod index_block and one for the
/// rest, not blocks: in blocks the vector loop folds its or-ed flags into one scalar at the end
/// of every block (measured 12–18 % slower at -O3 for normalize). At -O2 GCC vectorises this
/// first loop where it knows the bound's low bits are zero (the normalize, Euler and axis-angle
/// kernels). Flag: an integer type of the kernel's element width where the flag is computed in
/// vector lanes (FlagOf in orient/batch/normalize.hpp), so that the flags take the lanes of the
/// other values.
template<class Flag, class Body>
ORIENT_BATCH_ALWAYS_INLINE bool any_index(std::size_t n, const Body& body) {
    const std::size_t full = n & ~(index_block - 1);
    Flag any = 0;
    ORIENT_BATCH_INDEPENDENT
    for (std::size_t i = 0; i < full; ++i)
        any |= Flag(body(i));
    ORIENT_BATCH_INDEPENDENT
    for (std::size_t i = full; i < n; ++i)
        any |= Flag(body(i));
    return any != 0;
}

} // namespace detail

/// How the memory-bound batch kernels (products, rotations, quaternion ⇄ matrix, normalize,
/// nlerp and slerp) write their output arrays (orient/batch/streaming_stores.hpp). The values
/// written are the same either way (up to FMA contraction, as for threads: see batch::parallel);
/// only where they end up differs. Set on the policy:
/// `batch::parallel().with_output(batch::stores::cached)`.
enum class stores {
    /// Non-temporal stores for an output of detail::streaming_threshold_bytes() or more (about
    /// the size of the cache) that is not written in place, by the kernels that measured faster
    /// so (all but the structure-of-arrays quaternion → matrix, and in double the
    /// structure-of-arrays matrix → quaternion and fast slerp: detail::streams_output); ordinary
    /// stores otherwise.
    automatic,
    /// Ordinary stores: the output ends up in the cache, as far as it fits (for an output that
    /// is read again soon).
    cached,
    /// Non-temporal stores (straight to memory, not read first) wherever the target has them
    /// (x86); ordinary stores elsewhere.
    non_temporal
};

/// Execution policy of a batch call: `threads` = 1 (the default) runs on the calling thread;
/// `parallel(n)` runs the call on the calling thread and n − 1 of orient's worker threads, and
/// returns when all are done. The elements are cut into contiguous chunks (edges multiples of 64
/// elements), about eight per thread; each thread runs a contiguous share of them (the calling
/// thread the first), in order, and then takes the chunks still unclaimed at the end of the
/// others' shares: while the threads run alike each does its own part of the arrays, the same
/// call after call, and a thread that runs slower (descheduled, or sharing its core with other
/// work) has its last chunks done by the others, so the call ends when the work does, not when
/// the slowest thread's share does. An exception thrown by a chunk is rethrown once every chunk
/// has finished (the lowest chunk's, when several throw).
///
/// The workers are started on the first parallel call and reused by every later one (one pool per
/// program, joined at exit; grown to n − 1 workers for the largest n asked for, at most 255: a
/// larger n runs on those). Handing a call to them costs a wake-up, some µs (less when calls
/// follow each other closely: an idle worker polls for 50 µs before it sleeps); the share of a
/// worker that wakes late is done by the other threads. The pool runs one call at a time: a call
/// made while it is busy (from another thread, or from inside a kernel of a parallel call) runs its
/// chunks one after the other on its own thread, so concurrent and nested calls work and never wait
/// for one another. After fork() the child has no workers; its parallel calls run every chunk on
/// the calling thread.
///
/// Each element is computed by the same code however the chunks are run, so the results are bit
/// for bit those of one thread, except where the compiler contracts multiply-adds into FMA
/// (-march=native, -mfma): then the vector loop and its scalar remainder may round an element
/// differently by an ulp, and chunk edges decide which of the two computes it (-ffp-contract=off
/// restores bit equality; the chunk edges depend only on n, `threads` and the minimum below).
/// At most n / `min_elements_per_thread` threads take part (fewer for smaller arrays), so each
/// thread has about that many elements to do at least. 0, the default, lets each kernel choose by
/// its cost per element: detail::cheap_elements_per_thread (2^18) for the kernels of a few cycles
/// per element (products, rotations, matrices, normalize, nlerp, fast slerp), for which two threads
/// pay only on large arrays (and, memory-bound, not much even then), and
/// detail::costly_elements_per_thread (2^12) for those of tens of cycles or more (Euler angles,
/// accurate slerp, axis-angle and rotation vectors).
///
/// `output` says how the memory-bound kernels write their output arrays (batch::stores).
struct parallel {
    unsigned threads = 1;
    std::size_t min_elements_per_thread = 0;
    stores output = stores::automatic;

    constexpr parallel() = default;
    constexpr explicit parallel(unsigned n, std::size_t min_per_thread = 0)
        : threads(n == 0 ? 1 : n), min_elements_per_thread(min_per_thread) {}

    /// This policy with `output` set to s.
    constexpr parallel with_output(stores s) const {
        parallel p = *this;
        p.output = s;
        return p;
    }

    /// std::thread::hardware_concurrency() threads (at least 1).
    static parallel all_cores() {
        const unsigned n = std::thread::hardware_concurrency();
        return parallel(n == 0 ? 1 : n);
    }
};

namespace detail {

/// Calls kernel(begin, end) on [0, n) split as `policy` says (`automatic_per_thread`: the
/// kernel's own minimum per thread, for policy.min_elements_per_thread = 0): threads =
/// min(policy.threads, max(1, n / minimum)); for threads > 1, chunks of ⌈⌈n / (8 · threads)⌉ / 64⌉
/// · 64 elements (chunks_per_thread = 8), the last one shorter; a single chunk (n = 0 and threads
/// = 1 included) is one call kernel(0, n) on the calling thread. Chunk edges are multiples of 64
/// elements so that no two threads write the same cache line of a float or double array. The
/// chunks run on the calling thread and min(threads, chunks) − 1 workers of the pool
/// (batch/thread_pool.hpp; at most its max_workers), each with a contiguous share of them that
/// it runs in order before it takes the others' last unclaimed chunks, or, when the pool is busy,
/// one after the other on the calling thread; either way every chunk runs, and an exception
/// thrown by one (the lowest chunk's, when several throw) is rethrown here after all have
/// finished.
///
/// Why eight chunks per thread: with one each, the call lasts as long as its slowest thread's
/// share. Measured on this project's 2-vCPU VM (2026-12-25), the accurate float slerp of
/// 4,000,000 SoA pairs: its two halves took 35.5 ms on one vCPU and 49 ms on the other run at
/// the same time (the VM's vCPUs share their cores with other guests' work at times), 1.37–1.68×
/// the one-thread time in all. Eight lets the faster thread take a slower one's last chunks.
/// Stand-alone, quaternion → Euler on 8,000,000 SoA floats with the worker's vCPU shared with a
/// busy thread: one chunk per thread 0.94–0.96× one thread, chunks handed out in turn from one
/// counter 1.26–1.44×, these shares 1.43–1.53×; on two idle vCPUs all 1.85–2.00×. The shares
/// keep each thread on its own part of the arrays: on 65,536 elements (110 µs of work, the
/// arrays in the two cores' L2) one chunk per thread took 53.8 µs on two, one counter 61.2,
/// the shares 55.6 (medians of 3000 calls).
inline constexpr std::size_t chunks_per_thread = 8;
inline constexpr std::size_t cheap_elements_per_thread = std::size_t(1) << 18;
inline constexpr std::size_t costly_elements_per_thread = std::size_t(1) << 12;

/// One parallel call of detail::run: the kernel, the chunking and the first exception.
template<class Kernel>
class chunked_call {
public:
    chunked_call(const Kernel& kernel, std::size_t n, std::size_t chunk)
        : kernel_(kernel), n_(n), chunk_(chunk) {}

    /// worker_pool::chunk_function: runs chunk c of the chunked_call at `self`.
    static void run_chunk(void* self, std::size_t c) noexcept {
        auto& call = *static_cast<chunked_call*>(self);
        const std::size_t begin = c * call.chunk_, end = std::min(call.n_, begin + call.chunk_);
        try {
            call.kernel_(begin, end);
        } catch (...) {
            const std::lock_guard<std::mutex> lock(call.error_mutex_);
            if (c < call.error_chunk_) {
                call.error_ = std::current_exception();
                call.error_chunk_ = c;
            }
        }
    }

    /// Rethrows the exception of the lowest chunk that threw, if any (after all have finished).
    void rethrow_error() const {
        if (error_) std::rethrow_exception(error_);
    }

private:
    const Kernel& kernel_;
    std::size_t n_, chunk_;
    std::mutex error_mutex_;
    std::exception_ptr error_;
    std::size_t error_chunk_ = std::size_t(-1);
};

template<class Kernel>
inline void run(const parallel& policy, std::size_t n, const Kernel& kernel,
                std::size_t automatic_per_thread = cheap_elements_per_thread) {
    std::size_t threads = policy.threads;
    const std::size_t per =
        policy.min_elements_per_thread == 0 ? automatic_per_thread : policy.min_elements_per_thread;
    threads = std::min(threads, std::max<std::size_t>(1, n / per));
    if (threads <= 1) {
        kernel(std::size_t(0), n);
        return;
    }
    constexpr std::size_t align = 64;
    const std::size_t pieces =
        std::min(threads, worker_pool::max_chunks / chunks_per_thread) * chunks_per_thread;
    const std::size_t chunk = ((n + pieces - 1) / pieces + align - 1) / align * align;
    const std::size_t chunks = (n + chunk - 1) / chunk;
    if (chunks <= 1) {
        kernel(std::size_t(0), n);
        return;
    }
    chunked_call<Kernel> call(kernel, n, chunk);
    worker_pool* const pool = shared_pool();
    const std::size_t helpers = std::min({threads - 1, chunks - 1, worker_pool::max_workers});
    if (pool == nullptr || !pool->try_run(&chunked_call<Kernel>::run_chunk, &call, chunks, helpers))
        for (std::size_t c = 0; c < chunks; ++c)
            chunked_call<Kernel>::run_chunk(&call, c);
    call.rethrow_error();
}

} // namespace detail
} // namespace orient::batch

ORIENT_BATCH_DIAGNOSTICS_END
