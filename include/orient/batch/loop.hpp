// orient/batch/loop.hpp: how orient's batch kernels loop: the vectorisation hint and the
// execution policy (single thread, or the span split in chunks over std::threads).
//
// Every batch kernel is a plain loop over element indices with no branch in its body, so the
// compiler vectorises it at -O2/-O3 (SSE2 on any x86-64, AVX2/AVX-512 with -march=native); the
// library itself needs no particular -march and no OpenMP.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

/// Placed before a kernel loop: tells the compiler that iterations are independent, so it need not
/// version the loop for aliasing between the many spans (more than GCC checks at run time).
/// Precondition of every batch kernel, stated there: an output span either is one of the inputs
/// exactly (in place, element i read before element i is written) or does not overlap any input.
#if defined(__clang__)
#define ORIENT_BATCH_INDEPENDENT _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define ORIENT_BATCH_INDEPENDENT _Pragma("GCC ivdep")
#else
#define ORIENT_BATCH_INDEPENDENT
#endif

namespace orient::batch {

/// Execution policy of a batch call: `threads` = 1 (the default) runs on the calling thread;
/// `parallel(n)` splits the elements into up to n contiguous chunks, runs all but one of them on
/// new std::threads and one on the calling thread, and returns when all are done. Each element is
/// computed by the same code either way, so the results are bit for bit those of one thread,
/// except where the compiler contracts multiply-adds into FMA (-march=native, -mfma): then the
/// vector loop and its scalar remainder may round an element differently by an ulp, and chunk
/// edges decide which of the two computes it (-ffp-contract=off restores bit equality).
/// A thread costs some 10–50 µs to start, so each chunk gets at least `min_elements_per_thread`
/// elements (fewer threads for smaller arrays). 0, the default, lets each kernel choose by its
/// cost per element: detail::cheap_elements_per_thread (2^18) for the kernels of a few cycles per
/// element (products, rotations, matrices, normalize, nlerp, fast slerp), for which two threads
/// pay only on large arrays (and, memory-bound, not much even then), and
/// detail::costly_elements_per_thread (2^12) for those of tens of cycles or more (Euler angles,
/// accurate slerp, axis-angle and rotation vectors).
struct parallel {
    unsigned threads = 1;
    std::size_t min_elements_per_thread = 0;

    constexpr parallel() = default;
    constexpr explicit parallel(unsigned n, std::size_t min_per_thread = 0)
        : threads(n == 0 ? 1 : n), min_elements_per_thread(min_per_thread) {}

    /// std::thread::hardware_concurrency() threads (at least 1).
    static parallel all_cores() {
        const unsigned n = std::thread::hardware_concurrency();
        return parallel(n == 0 ? 1 : n);
    }
};

namespace detail {

/// Calls kernel(begin, end) on [0, n) split as `policy` says (`automatic_per_thread`: the
/// kernel's own minimum chunk, for policy.min_elements_per_thread = 0). Chunk edges are multiples
/// of 64 elements so that no two threads write the same cache line of a float or double array. An
/// exception thrown by a chunk is rethrown here after every thread has joined.
inline constexpr std::size_t cheap_elements_per_thread = std::size_t(1) << 18;
inline constexpr std::size_t costly_elements_per_thread = std::size_t(1) << 12;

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
    const std::size_t chunk = ((n + threads - 1) / threads + align - 1) / align * align;
    std::vector<std::thread> workers;
    std::vector<std::exception_ptr> errors(threads);
    workers.reserve(threads - 1);
    for (std::size_t t = 1; t < threads; ++t) {
        const std::size_t b = std::min(n, t * chunk), e = std::min(n, b + chunk);
        workers.emplace_back([&kernel, &errors, t, b, e] {
            try {
                kernel(b, e);
            } catch (...) {
                errors[t] = std::current_exception();
            }
        });
    }
    try {
        kernel(std::size_t(0), std::min(n, chunk));
    } catch (...) {
        errors[0] = std::current_exception();
    }
    for (auto& w : workers)
        w.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

} // namespace detail
} // namespace orient::batch
