// batch::parallel and the worker pool behind it (orient/batch/loop.hpp, batch/thread_pool.hpp):
// results of several threads equal to those of one, bit for bit, against a reference computed on
// one thread with the same chunk edges (worked out here from the documented formula, so the test
// holds with FMA contraction too); chunk edges themselves; exceptions; concurrent callers from
// several std::threads; batch calls nested in a kernel; many small calls in a row (the pool is
// reused, not restarted); n = 0, n < 64, more threads than elements; calls at static
// destruction, after the pool is gone.
#include "support/orient_test.hpp"

#include <orient/batch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__unix__)
#include <csignal>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>
#endif
#if defined(__has_feature)
#if __has_feature(thread_sanitizer) && !defined(__SANITIZE_THREAD__)
#define __SANITIZE_THREAD__ 1
#endif
#endif

namespace {

#if defined(__SANITIZE_THREAD__)
constexpr bool slow_build = true;
#else
constexpr bool slow_build = orient::test::sanitized;
#endif

using orient::EulerSequence;
using orient::Quat;
namespace batch = orient::batch;
namespace seq = orient::seq;

/// The chunk edges detail::run documents: threads = min(policy threads, max(1, n / minimum));
/// for threads > 1, chunks of ⌈⌈n / (8 · threads)⌉ / 64⌉ · 64 elements, the last one shorter; one
/// chunk [0, n) when that leaves one (n = 0 included).
std::vector<std::pair<std::size_t, std::size_t>> expected_chunks(std::size_t n, std::size_t threads,
                                                                 std::size_t minimum) {
    threads = std::min(threads, std::max<std::size_t>(1, n / minimum));
    if (threads <= 1) return {{0, n}};
    const std::size_t pieces = 8 * threads;
    const std::size_t aligned = ((n + pieces - 1) / pieces + 63) / 64 * 64;
    if (aligned >= n) return {{0, n}};
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    for (std::size_t b = 0; b < n; b += aligned)
        edges.emplace_back(b, std::min(n, b + aligned));
    return edges;
}

/// A number per thread, given on first use: threads that are not the same get different numbers
/// (std::thread::id may be reused after a thread ends; this is not).
std::atomic<int> thread_serials{0};
int thread_serial() {
    thread_local const int serial = thread_serials.fetch_add(1);
    return serial;
}

template<class T>
std::vector<Quat<T>> random_quats(std::size_t n, std::uint64_t seed) {
    orient::test::RandomQuats r(seed);
    std::vector<Quat<T>> q(n);
    for (auto& e : q)
        e = r.next<T>();
    return q;
}

template<class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// ---------------------------------------------------------------------------------------------
// Chunk edges, the calling thread's chunk, n = 0, n < 64, more threads than elements.

struct RecordedChunks {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    std::vector<int> serials;
};

RecordedChunks record(std::size_t n, const batch::parallel& policy, std::size_t automatic) {
    RecordedChunks r;
    std::mutex mutex;
    batch::detail::run(
        policy, n,
        [&](std::size_t b, std::size_t e) {
            const std::lock_guard<std::mutex> lock(mutex);
            r.edges.emplace_back(b, e);
            r.serials.push_back(b == 0 ? thread_serial() : -1);
        },
        automatic);
    std::sort(r.edges.begin(), r.edges.end());
    return r;
}

TEST(BatchParallel, ChunkEdgesAreTheDocumentedOnesAndChunkZeroRunsOnTheCaller) {
    struct Case {
        std::size_t n;
        unsigned threads;
        std::size_t minimum; // 0: the kernel's automatic minimum below
    };
    const std::size_t automatic = batch::detail::costly_elements_per_thread;
    const Case cases[] = {
        {0, 2, 0},           {0, 8, 1},        {1, 8, 1},     {63, 8, 1},     {64, 8, 1},
        {65, 8, 1},          {200, 1000, 1},   {8191, 2, 0},  {8192, 2, 0},   {8193, 3, 0},
        {100000, 7, 0},      {100000, 2, 0},   {65536, 2, 0}, {1000, 4, 100}, {1000, 40, 1},
        {300 * 64, 300, 64}, {12345, 5, 1000},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE("n " + std::to_string(c.n) + ", threads " + std::to_string(c.threads) +
                     ", minimum " + std::to_string(c.minimum));
        const RecordedChunks r = record(c.n, batch::parallel(c.threads, c.minimum), automatic);
        const auto expected =
            expected_chunks(c.n, c.threads, c.minimum == 0 ? automatic : c.minimum);
        EXPECT_EQ(r.edges, expected);
        for (std::size_t i = 0; i + 1 < r.edges.size(); ++i)
            EXPECT_EQ(r.edges[i].second % 64, 0u);
        EXPECT_LE(r.edges.size(), 8 * std::max<std::size_t>(1, c.threads));
        // Chunk 0 on the calling thread (recorded once, by the chunk that begins at 0).
        int caller_chunks = 0;
        for (const int s : r.serials)
            if (s != -1) {
                EXPECT_EQ(s, thread_serial());
                ++caller_chunks;
            }
        EXPECT_EQ(caller_chunks, 1);
    }
    // parallel(0) is parallel(1); all_cores() has at least one thread.
    EXPECT_EQ(batch::parallel(0).threads, 1u);
    EXPECT_GE(batch::parallel::all_cores().threads, 1u);
    EXPECT_EQ(record(100000, batch::parallel(0), automatic).edges.size(), 1u);
    const auto all = record(100000, batch::parallel::all_cores(), automatic);
    EXPECT_EQ(all.edges, expected_chunks(100000, batch::parallel::all_cores().threads, automatic));
}

// Chunk 1 runs on another thread while the calling thread is still in chunk 0: chunk 0 waits for
// chunk 1 to begin (a worker must take it; the caller cannot), with a time-out that fails.
TEST(BatchParallel, WorkersRunChunksWhileTheCallerRunsItsOwn) {
    for (int round = 0; round < 20; ++round) {
        std::atomic<bool> second_started{false}, timed_out{false};
        std::atomic<int> second_serial{-1};
        batch::detail::run(batch::parallel(2, 64), 128, [&](std::size_t b, std::size_t) {
            if (b == 0) {
                const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
                while (!second_started.load())
                    if (std::chrono::steady_clock::now() > deadline) {
                        timed_out = true;
                        break;
                    }
            } else {
                second_serial = thread_serial();
                second_started = true;
            }
        });
        ASSERT_FALSE(timed_out.load());
        EXPECT_NE(second_serial.load(), thread_serial());
    }
}

// Each thread runs its own share of the chunks in order (parallel(2): eight chunks per thread,
// the caller's share 0 … 7, the worker's 8 … 15): with each thread held in the last chunk of its
// share until the other has started eight chunks (every chunk is then claimed), neither can take
// the other's, and the caller runs 0 to 7 and the worker 8 to 15, in order.
TEST(BatchParallel, EachThreadRunsItsOwnShareInOrder) {
    const std::size_t n = 64 * 16; // parallel(2, 64): 16 chunks of 64
    ASSERT_EQ(expected_chunks(n, 2, 64).size(), 16u);
    for (int round = 0; round < 10; ++round) {
        std::mutex mutex;
        std::vector<std::size_t> orders[2]; // the caller's, the worker's
        std::atomic<int> started[2] = {0, 0};
        std::atomic<bool> timed_out{false};
        const int caller = thread_serial();
        const auto wait_for = [&](const std::atomic<int>& count, int value) {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
            while (count.load() < value)
                if (std::chrono::steady_clock::now() > deadline) {
                    timed_out = true;
                    return;
                }
        };
        batch::detail::run(batch::parallel(2, 64), n, [&](std::size_t b, std::size_t) {
            const int me = thread_serial() == caller ? 0 : 1, other = 1 - me;
            {
                const std::lock_guard<std::mutex> lock(mutex);
                orders[me].push_back(b / 64);
            }
            if (++started[me] == 8) wait_for(started[other], 8);
        });
        ASSERT_FALSE(timed_out.load()) << "round " << round;
        EXPECT_EQ(orders[0], (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
        EXPECT_EQ(orders[1], (std::vector<std::size_t>{8, 9, 10, 11, 12, 13, 14, 15}));
    }
}

// A thread that is slow in its share has its last chunks taken by the other: while the worker is
// held in the first chunk of its share, the calling thread runs its own share and then every
// other chunk of the worker's, from the back.
TEST(BatchParallel, AThreadHeldInOneChunkLeavesTheOthersToTheOtherThread) {
    const std::size_t n = 64 * 16; // parallel(2, 64): 16 chunks of 64
    ASSERT_EQ(expected_chunks(n, 2, 64).size(), 16u);
    for (int round = 0; round < 10; ++round) {
        std::atomic<bool> worker_started{false}, timed_out{false};
        std::atomic<int> caller_chunks{0}, worker_chunks{0};
        std::vector<std::size_t> caller_order; // written by the caller only
        const int caller = thread_serial();
        const auto wait_for = [&](const auto& ready) {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
            while (!ready())
                if (std::chrono::steady_clock::now() > deadline) {
                    timed_out = true;
                    return;
                }
        };
        batch::detail::run(batch::parallel(2, 64), n, [&](std::size_t b, std::size_t) {
            if (thread_serial() != caller) {
                ++worker_chunks;
                worker_started = true;
                wait_for([&] { return caller_chunks.load() == 15; }); // all but this one
                return;
            }
            if (b == 0) wait_for([&] { return worker_started.load(); }); // a worker takes one
            caller_order.push_back(b / 64);
            ++caller_chunks;
        });
        ASSERT_FALSE(timed_out.load()) << "round " << round;
        EXPECT_EQ(worker_chunks.load(), 1);
        EXPECT_EQ(caller_chunks.load(), 15);
        // Its own share in order, then the worker's from the back (the worker holds chunk 8).
        EXPECT_EQ(caller_order,
                  (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 15, 14, 13, 12, 11, 10, 9}));
    }
}

// ---------------------------------------------------------------------------------------------
// Results bit for bit those of one thread with the same chunk edges.

/// out = f(0, n) computed chunk by chunk on this thread with the edges parallel(threads) uses.
template<class F>
void per_chunk(std::size_t n, unsigned threads, std::size_t minimum, const F& f) {
    for (const auto& [b, e] : expected_chunks(n, threads, minimum))
        f(b, e);
}

TEST(BatchParallel, ToEulerSlerpMultiplyEqualOneThreadBitForBit) {
    const std::size_t sizes[] = {0, 1, 63, 64, 65, 4096 * 2 - 1, 4096 * 2 + 5, 30000};
    const unsigned thread_counts[] = {2, 3, 4, 7};
    const EulerSequence s = seq::ZYX;
    for (const std::size_t n : sizes) {
        const auto a = random_quats<float>(n, 11 + n), b = random_quats<float>(n, 12 + n);
        const auto ad = random_quats<double>(n, 13 + n), bd = random_quats<double>(n, 14 + n);
        for (const unsigned t : thread_counts) {
            SCOPED_TRACE("n " + std::to_string(n) + ", threads " + std::to_string(t));
            const std::size_t costly = batch::detail::costly_elements_per_thread;
            const std::span<const Quat<float>> as(a), bs(b);
            const std::span<const Quat<double>> ads(ad), bds(bd);

            // to_euler, array of structures, float (vectorised kernel in blocks of each chunk).
            std::vector<std::array<float, 3>> e_mt(n), e_ref(n);
            batch::to_euler<float>(as, s, std::span(e_mt), {},
                                   orient::default_gimbal_lock_tolerance<float>(),
                                   batch::parallel(t));
            per_chunk(n, t, costly, [&](std::size_t lo, std::size_t hi) {
                batch::to_euler<float>(as.subspan(lo, hi - lo), s,
                                       std::span(e_ref).subspan(lo, hi - lo));
            });
            EXPECT_TRUE(same_bits(e_mt, e_ref));

            // to_euler, structure of arrays, double.
            std::vector<double> qx(n), qy(n), qz(n), qw(n);
            for (std::size_t i = 0; i < n; ++i)
                qx[i] = ad[i].x, qy[i] = ad[i].y, qz[i] = ad[i].z, qw[i] = ad[i].w;
            std::vector<double> m0(n), m1(n), m2(n), r0(n), r1(n), r2(n);
            const batch::QuatSoA<const double> qsoa{
                std::span<const double>(qx), std::span<const double>(qy),
                std::span<const double>(qz), std::span<const double>(qw)};
            batch::to_euler<double>(qsoa, s, batch::EulerAnglesSoA<double>(m0, m1, m2), {},
                                    orient::default_gimbal_lock_tolerance<double>(),
                                    batch::parallel(t));
            per_chunk(n, t, costly, [&](std::size_t lo, std::size_t hi) {
                const std::size_t k = hi - lo;
                const batch::QuatSoA<const double> sub{qsoa.x.subspan(lo, k), qsoa.y.subspan(lo, k),
                                                       qsoa.z.subspan(lo, k),
                                                       qsoa.w.subspan(lo, k)};
                batch::to_euler<double>(
                    sub, s,
                    batch::EulerAnglesSoA<double>(std::span(r0).subspan(lo, k),
                                                  std::span(r1).subspan(lo, k),
                                                  std::span(r2).subspan(lo, k)));
            });
            EXPECT_TRUE(same_bits(m0, r0) && same_bits(m1, r1) && same_bits(m2, r2));

            // Accurate slerp, float.
            std::vector<Quat<float>> s_mt(n), s_ref(n);
            batch::slerp<float>(as, bs, 0.3f, std::span(s_mt), batch::parallel(t));
            per_chunk(n, t, costly, [&](std::size_t lo, std::size_t hi) {
                batch::slerp<float>(as.subspan(lo, hi - lo), bs.subspan(lo, hi - lo), 0.3f,
                                    std::span(s_ref).subspan(lo, hi - lo));
            });
            EXPECT_TRUE(same_bits(s_mt, s_ref));

            // Product, double, a cheap kernel: with a minimum chunk of 1000 elements.
            std::vector<Quat<double>> p_mt(n), p_ref(n);
            batch::multiply<double>(ads, bds, std::span(p_mt), batch::parallel(t, 1000));
            per_chunk(n, t, 1000, [&](std::size_t lo, std::size_t hi) {
                batch::multiply<double>(ads.subspan(lo, hi - lo), bds.subspan(lo, hi - lo),
                                        std::span(p_ref).subspan(lo, hi - lo));
            });
            EXPECT_TRUE(same_bits(p_mt, p_ref));
            for (std::size_t i = 0; i < n; i += 97) // and the product is the product
                EXPECT_TRUE(p_mt[i] == ad[i] * bd[i]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Exceptions.

TEST(BatchParallel, TheLowestThrowingChunksExceptionIsRethrownAfterEveryChunkRan) {
    const std::size_t n = 64 * 8;
    for (const std::size_t first_thrower : {std::size_t(0), std::size_t(1), std::size_t(5)}) {
        SCOPED_TRACE("first throwing chunk " + std::to_string(first_thrower));
        std::vector<int> done(n, 0);
        try {
            batch::detail::run(batch::parallel(8, 64), n, [&](std::size_t b, std::size_t e) {
                for (std::size_t i = b; i < e; ++i)
                    done[i] = 1;
                const std::size_t c = b / 64;
                if (c == first_thrower || c == 6) throw std::runtime_error(std::to_string(c));
            });
            ADD_FAILURE() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()), std::to_string(first_thrower));
        }
        EXPECT_EQ(std::count(done.begin(), done.end(), 1), std::ptrdiff_t(n));
    }
    // One chunk: the kernel's exception goes straight through.
    EXPECT_THROW(
        batch::detail::run(batch::parallel(8, 64), 63,
                           [](std::size_t, std::size_t) { throw std::logic_error("one"); }),
        std::logic_error);
    // The pool is fine afterwards.
    const RecordedChunks r = record(1000, batch::parallel(4, 1), 1);
    EXPECT_EQ(r.edges, expected_chunks(1000, 4, 1));
}

// ---------------------------------------------------------------------------------------------
// Concurrency, nesting, reuse.

/// out[i] = i · 7 + salt, written through detail::run (integer-exact: no rounding anywhere).
bool fill_and_check(const batch::parallel& policy, std::size_t n, std::uint64_t salt) {
    std::vector<std::uint64_t> out(n, 0);
    batch::detail::run(policy, n, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
            out[i] = i * 7 + salt;
    });
    for (std::size_t i = 0; i < n; ++i)
        if (out[i] != i * 7 + salt) return false;
    return true;
}

TEST(BatchParallel, ConcurrentCallersFromSeveralThreads) {
    const std::size_t n = 20000;
    const auto q = random_quats<float>(n, 7);
    std::vector<std::array<float, 3>> ref(n);
    per_chunk(n, 2, batch::detail::costly_elements_per_thread, [&](std::size_t lo, std::size_t hi) {
        batch::to_euler<float>(std::span<const Quat<float>>(q).subspan(lo, hi - lo), seq::ZYX,
                               std::span(ref).subspan(lo, hi - lo));
    });
    const int rounds = slow_build ? 10 : 100;
    std::atomic<int> failures{0};
    std::vector<std::thread> users;
    for (int u = 0; u < 4; ++u)
        users.emplace_back([&, u] {
            std::vector<std::array<float, 3>> out(n);
            for (int r = 0; r < rounds; ++r) {
                std::fill(out.begin(), out.end(), std::array<float, 3>{});
                batch::to_euler<float>(q, seq::ZYX, std::span(out), {},
                                       orient::default_gimbal_lock_tolerance<float>(),
                                       batch::parallel(2));
                if (!same_bits(out, ref)) ++failures;
                if (!fill_and_check(batch::parallel(3, 64), 64 * 3 + u, std::uint64_t(r)))
                    ++failures;
            }
        });
    for (auto& t : users)
        t.join();
    EXPECT_EQ(failures.load(), 0);
}

TEST(BatchParallel, ABatchCallInsideAKernelRunsAndDoesNotDeadlock) {
    const std::size_t outer = 64 * 6, inner = 64 * 4;
    std::vector<std::uint64_t> out(outer * inner, 0);
    std::atomic<int> failures{0};
    batch::detail::run(batch::parallel(6, 64), outer, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; i += 64) {
            // A parallel call from a kernel: from the calling thread's chunk and from workers'.
            batch::detail::run(batch::parallel(4, 64), inner, [&](std::size_t ib, std::size_t ie) {
                for (std::size_t j = ib; j < ie; ++j)
                    out[i * inner + j] = i * 1000003 + j;
                if (!fill_and_check(batch::parallel(2, 64), 256, i)) ++failures; // and deeper
            });
        }
    });
    EXPECT_EQ(failures.load(), 0);
    for (std::size_t i = 0; i < outer; i += 64)
        for (std::size_t j = 0; j < inner; ++j)
            ASSERT_EQ(out[i * inner + j], i * 1000003 + j);

    // A nested call's exception reaches the outer call's caller.
    EXPECT_THROW(batch::detail::run(batch::parallel(2, 64), 128,
                                    [](std::size_t b, std::size_t) {
                                        batch::detail::run(batch::parallel(2, 64), 128,
                                                           [b](std::size_t ib, std::size_t) {
                                                               if (b > 0 && ib > 0)
                                                                   throw std::range_error("inner");
                                                           });
                                    }),
                 std::range_error);
}

TEST(BatchParallel, ManySmallCallsReuseThePoolsThreads) {
    const int calls = 10000;
    std::mutex mutex;
    std::set<int> serials;
    std::vector<std::uint64_t> out(256);
    bool all_right = true;
    for (int c = 0; c < calls; ++c) {
        batch::detail::run(batch::parallel(4, 64), out.size(), [&](std::size_t b, std::size_t e) {
            for (std::size_t i = b; i < e; ++i)
                out[i] = i + std::uint64_t(c);
            const int s = thread_serial();
            const std::lock_guard<std::mutex> lock(mutex);
            serials.insert(s);
        });
        for (std::size_t i = 0; i < out.size(); ++i)
            all_right = all_right && out[i] == i + std::uint64_t(c);
    }
    EXPECT_TRUE(all_right);
    // 10000 calls of 4 chunks ran on the caller and the pool's workers, not on new threads.
    EXPECT_LE(serials.size(), batch::detail::worker_pool::max_workers + 1);
    EXPECT_GE(serials.size(), 1u);
}

TEST(BatchParallel, MoreChunksThanThePoolHasWorkers) {
    // 300 chunks of 64 elements: the pool stops at max_workers; the chunks are shared out.
    EXPECT_TRUE(fill_and_check(batch::parallel(300, 64), 300 * 64, 5));
    EXPECT_TRUE(fill_and_check(batch::parallel(300, 64), 300 * 64 - 1, 6));
    EXPECT_TRUE(fill_and_check(batch::parallel(2, 64), 128, 7)); // and smaller calls after it
}

// ---------------------------------------------------------------------------------------------
// fork(): the child has none of the parent's workers; its parallel calls run on its one thread,
// and it exits normally (nothing to join).

#if defined(__unix__) && !defined(__SANITIZE_THREAD__)
TEST(BatchParallel, AForkedChildRunsParallelCallsAndExits) {
    ASSERT_TRUE(fill_and_check(batch::parallel(4, 64), 64 * 40, 1)); // the parent's pool is up
    std::fflush(nullptr);
    const pid_t child = fork();
    ASSERT_NE(child, -1);
    if (child == 0) {
        const bool ok = fill_and_check(batch::parallel(4, 64), 64 * 40, 2) &&
                        fill_and_check(batch::parallel(2, 64), 64 * 2, 3);
        // std::exit runs the static destructors, the pool's among them. Under AddressSanitizer
        // the child skips them with _exit: LeakSanitizer's exit-time check stops the threads it
        // knows of, which are the parent's, and hung there (clean-clone CI, 60 s).
        if constexpr (orient::test::sanitized) _exit(ok ? 0 : 1);
        std::exit(ok ? 0 : 1);
    }
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    pid_t done = 0;
    while ((done = waitpid(child, &status, WNOHANG)) == 0 &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (done == 0) {
        kill(child, SIGKILL);
        waitpid(child, &status, 0);
        FAIL() << "the forked child hung";
    }
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_TRUE(fill_and_check(batch::parallel(4, 64), 64 * 40, 4)); // and the parent's pool works
}
#endif

// ---------------------------------------------------------------------------------------------
// Static destruction: this object is constructed before any test runs, so before the pool, and
// destroyed after it; its parallel call then runs its chunks inline. A wrong result aborts.

struct CallsAtExit {
    ~CallsAtExit() {
        if (!fill_and_check(batch::parallel(4, 64), 64 * 4, 3)) std::abort();
    }
};
const CallsAtExit calls_at_exit;

} // namespace
