// orient/batch/thread_pool.hpp: the persistent worker threads that run the chunks of a
// batch::parallel call (detail::run in batch/loop.hpp). Internal: nothing here is public API.
//
// One pool per program (a function-local static, so per shared library when orient is compiled
// into several with hidden visibility), created on the first call that runs chunks in parallel
// and grown, never shrunk, to the largest number of helpers a call has asked for (at most
// max_workers). Its destructor, at static destruction, stops and joins every worker.
//
// A call hands the pool a chunk function, a context and a chunk count. The pool runs one call at
// a time (`busy_`): a call that finds the pool busy (another user thread's call, or a kernel of
// the running call that itself calls a parallel batch function) gets `false` back and its caller
// runs the chunks itself, so no call ever waits for another and nesting cannot deadlock.
//
// Chunks are shared out, then stolen. A call of c chunks and h helpers gives each of its h + 1
// participants (participant 0 the calling thread, participant k + 1 worker k) a contiguous
// share of about c / (h + 1) chunks, in one 64-bit word per participant, (h << 56) | (next << 28)
// | end, on a cache line of its own. A participant takes the chunks of its share from the front,
// one at a time, by compare-and-swap on its own word; once its share is empty it steals single
// chunks from the back of the others' shares (the same compare-and-swap, on their words, so no
// chunk is taken twice). While the threads run alike, each runs its own share, in order: the
// same part of the arrays on the same thread call after call (its cache stays warm) and no cache
// line passes between them but at the end. A thread that runs slower (descheduled, or sharing
// its core) has its last chunks taken by the others (detail::run makes about eight per thread),
// and a worker that wakes late finds its share taken, so the call ends when the work does.
// A participant reads the call's function and context only after a claim succeeded, and the
// call does not return (nor the next one overwrite them) before every claimed chunk has finished,
// so a worker waking late can never run a chunk of a finished call. Every claim checks the word's
// h, so a worker takes chunks only of calls that asked for it.
//
// Worker k (from 0) takes chunks only of calls that ask for more than k helpers, so a call of h
// helpers wakes and occupies workers 0 … h − 1 only, however large an earlier call grew the pool.
//
// Waiting: a worker that finds nothing to claim spins for worker_spin (a batch function called in
// a loop hands it the next call without a futex wake-up), then sleeps on its own condition
// variable; the calling thread, done with its chunks, spins for caller_spin on the count of
// finished chunks, then sleeps too. The "sleeping" flags are sequentially consistent atomics
// checked by both sides (a wake-up is sent only to a sleeper, and none is lost). The spins, 50 µs,
// are a compromise measured on a shared 2-vCPU machine with calls of ~600 µs of work: without a
// spin the sleeping worker often woke too late to take its chunk (1.00×), with 20–100 µs the
// two threads gave 1.96–1.98×; longer spins (500 µs) cost more than they saved once the
// machine was loaded, and every spin is CPU time taken from the program between its calls.
//
// fork(): the child has none of the parent's workers. A pthread_atfork handler marks the child,
// whose parallel calls then run their chunks one after the other on the calling thread (the pool
// is not touched: its locks may have been held by a parent's thread), and whose exit leaves the
// pool as it is (no join of threads it does not have, no wait on their condition variables).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <vector>

#if defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
#include <intrin.h>
#endif
#if defined(__unix__) || defined(__APPLE__)
#include <pthread.h>
#define ORIENT_BATCH_HAS_ATFORK 1
#endif

namespace orient::batch::detail {

/// A hint to the core that this thread is spinning (x86 `pause`, ARM `yield`): frees the
/// pipeline for its hyper-thread sibling and saves power. A no-op elsewhere.
inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(_MSC_VER) && (defined(_M_X64) || defined(_M_IX86))
    _mm_pause();
#elif defined(__aarch64__) || defined(__arm__)
    __asm__ __volatile__("yield");
#endif
}

/// Polls ready() for up to `budget`; true as soon as it holds, false when the time is up.
template<class Ready>
inline bool spin_until(const Ready& ready, std::chrono::nanoseconds budget) {
    if (ready()) return true;
    if (budget <= std::chrono::nanoseconds(0)) return false;
    const auto deadline = std::chrono::steady_clock::now() + budget;
    for (;;) {
        for (int i = 0; i < 32; ++i) {
            cpu_relax();
            if (ready()) return true;
        }
        if (std::chrono::steady_clock::now() >= deadline) return false;
    }
}

/// Set in the child of a fork() (by a pthread_atfork handler): the pool's workers are the
/// parent's, and the child's parallel calls run their chunks on the calling thread.
inline std::atomic<bool>& pool_in_forked_child() {
    static constinit std::atomic<bool> forked{false};
    return forked;
}

class worker_pool {
public:
    /// Runs chunk c of a call; must not throw (detail::run's trampoline catches).
    using chunk_function = void (*)(void* context, std::size_t chunk) noexcept;

    /// The most worker threads the pool starts: a call of more chunks shares them out among
    /// these and its calling thread.
    static constexpr std::size_t max_workers = 255;
    /// The most chunks a call may have (28 bits for each of a share's next and end).
    static constexpr std::size_t max_chunks = (std::size_t(1) << 28) - 1;
    /// How long an idle worker polls for the next call before it sleeps, and how long a calling
    /// thread done with its own chunks polls for the workers' before it sleeps.
    static constexpr std::chrono::microseconds worker_spin{50};
    static constexpr std::chrono::microseconds caller_spin{50};

    worker_pool() {
#ifdef ORIENT_BATCH_HAS_ATFORK
        pthread_atfork(nullptr, nullptr, [] { pool_in_forked_child().store(true); });
#endif
    }
    worker_pool(const worker_pool&) = delete;
    worker_pool& operator=(const worker_pool&) = delete;

    ~worker_pool() {
        stopping_.store(true);
        for (const auto& w : workers_) {
            { const std::lock_guard<std::mutex> lock(w->mutex); }
            w->wake.notify_one();
        }
        for (const auto& w : workers_)
            w->thread.join();
    }

    /// Runs run_chunk(context, c) for every c in [0, chunks) and returns true once all have
    /// returned: the calling thread and up to `helpers` workers each run a contiguous share of
    /// the chunks (the caller the first, from chunk 0, which it always runs itself), then take
    /// the chunks still unclaimed in the others'.
    /// Returns false, having run nothing, when the pool is running another call. Preconditions:
    /// 1 ≤ helpers < chunks ≤ max_chunks, helpers ≤ max_workers.
    bool try_run(chunk_function run_chunk, void* context, std::size_t chunks, std::size_t helpers) {
        if (busy_.exchange(true, std::memory_order_acquire)) return false;
        grow(helpers);
        function_ = run_chunk;
        context_ = context;
        finished_.store(0, std::memory_order_relaxed);
        // Participant p's share: [p · chunks / P, (p + 1) · chunks / P), P = helpers + 1 (none
        // empty, as helpers < chunks). The caller's is posted without its chunk 0, which it runs
        // itself whatever the workers do.
        const std::size_t participants = helpers + 1;
        // Sequentially consistent stores, as the sleeping flags wake() reads: a worker that
        // goes to sleep after the check sees its share (no lost wake-up).
        for (std::size_t p = participants; p-- > 0;)
            shares_[p].word.store(pack(helpers, p == 0 ? 1 : p * chunks / participants,
                                       (p + 1) * chunks / participants));
        wake(helpers);
        run_chunk(context, 0);
        std::size_t ran_here = 1, chunk = 0;
        while (claim(0, participants, chunk)) {
            run_chunk(context, chunk);
            ++ran_here;
        }

        // Every chunk is claimed; wait for those the workers took.
        const std::size_t by_workers = chunks - ran_here;
        const auto all_finished = [&] { return finished_.load() == by_workers; };
        if (!spin_until(all_finished, caller_spin)) {
            std::unique_lock<std::mutex> lock(mutex_);
            caller_sleeping_.store(true);
            done_.wait(lock, all_finished);
            caller_sleeping_.store(false);
        }
        busy_.store(false, std::memory_order_release);
        return true;
    }

private:
    /// A participant's share of a call: (helpers << 56) | (next << 28) | end, chunks [next, end)
    /// unclaimed.
    struct alignas(64) share {
        std::atomic<std::uint64_t> word{0};
    };
    static std::uint64_t pack(std::size_t helpers, std::size_t next, std::size_t end) {
        return std::uint64_t(helpers) << 56 | std::uint64_t(next) << 28 | std::uint64_t(end);
    }
    static std::size_t helpers_of(std::uint64_t t) {
        return std::size_t(t >> 56);
    }
    static std::size_t next_of(std::uint64_t t) {
        return std::size_t(t >> 28) & max_chunks;
    }
    static std::size_t end_of(std::uint64_t t) {
        return std::size_t(t) & max_chunks;
    }
    /// Whether participant `self` (0: the caller, k + 1: worker k) may take a chunk of the share
    /// in word t: one is left, and t's call asked for that participant.
    static bool may_take(std::uint64_t t, std::size_t self) {
        return next_of(t) < end_of(t) && self <= helpers_of(t);
    }

    /// Claims a chunk for participant `self`: the next of its own share, or else the last of
    /// another's among shares [0, participants) (from self + 1 on, round). False when none of
    /// them has one left that self may take.
    bool claim(std::size_t self, std::size_t participants, std::size_t& chunk) {
        std::atomic<std::uint64_t>& own = shares_[self].word;
        std::uint64_t t = own.load(std::memory_order_acquire);
        while (may_take(t, self))
            if (own.compare_exchange_weak(t, t + (std::uint64_t(1) << 28),
                                          std::memory_order_acq_rel, std::memory_order_acquire)) {
                chunk = next_of(t);
                return true;
            }
        for (std::size_t k = 1; k < participants; ++k) {
            std::atomic<std::uint64_t>& other = shares_[(self + k) % participants].word;
            t = other.load(std::memory_order_acquire);
            while (may_take(t, self))
                if (other.compare_exchange_weak(t, t - 1, std::memory_order_acq_rel,
                                                std::memory_order_acquire)) {
                    chunk = end_of(t) - 1;
                    return true;
                }
        }
        return false;
    }

    /// One worker thread: it takes chunks of calls of more than `index` helpers only, so that a
    /// call wakes and keeps busy no more workers than it asked for.
    struct worker {
        std::mutex mutex;
        std::condition_variable wake;
        std::atomic<bool> sleeping{false};
        std::thread thread;
    };

    /// Starts workers until there are `wanted` (called by the busy call only). A thread that
    /// cannot be started (resource limits) leaves the pool smaller: the calling thread then runs
    /// the chunks no worker takes.
    void grow(std::size_t wanted) {
        if (workers_.size() >= wanted) return;
        const std::lock_guard<std::mutex> lock(mutex_);
        try {
            workers_.reserve(wanted);
            while (workers_.size() < wanted) {
                auto w = std::make_unique<worker>();
                worker& slot = *w;
                const std::size_t index = workers_.size();
                slot.thread = std::thread([this, &slot, index] { work(slot, index); });
                workers_.push_back(std::move(w));
            }
        } catch (const std::system_error&) {
        } catch (const std::bad_alloc&) {
        }
    }

    /// Wakes those of the first `wanted` workers that sleep, for the call just posted.
    void wake(std::size_t wanted) {
        wanted = std::min(wanted, workers_.size());
        for (std::size_t i = 0; i < wanted; ++i) {
            worker& w = *workers_[i];
            if (!w.sleeping.load()) continue;
            { const std::lock_guard<std::mutex> lock(w.mutex); }
            w.wake.notify_one();
        }
    }

    void work(worker& self, std::size_t index) {
        const std::size_t me = index + 1; // participant number
        // A call has posted a share for this worker.
        const auto claimable = [&] {
            return may_take(shares_[me].word.load(), me) || stopping_.load();
        };
        for (;;) {
            // The call's participants, from this worker's own share (posted by the call that
            // woke it; a later call's shares are told apart by their words' helpers).
            const std::size_t participants =
                helpers_of(shares_[me].word.load(std::memory_order_acquire)) + 1;
            std::size_t chunk = 0;
            while (claim(me, std::max(participants, me + 1), chunk)) {
                function_(context_, chunk);
                finished_.fetch_add(1);
                if (caller_sleeping_.load()) {
                    { const std::lock_guard<std::mutex> lock(mutex_); }
                    done_.notify_one();
                }
            }
            if (stopping_.load()) return;
            if (!spin_until(claimable, worker_spin)) {
                std::unique_lock<std::mutex> lock(self.mutex);
                self.sleeping.store(true);
                self.wake.wait(lock, claimable);
                self.sleeping.store(false);
            }
        }
    }

    // Written by the busy call before it posts the shares, read by a worker after its claim.
    chunk_function function_ = nullptr;
    void* context_ = nullptr;

    share shares_[max_workers + 1]; // per participant; a worker polls its own when idle
    alignas(64) std::atomic<std::size_t> finished_{0}; // workers' finished chunks of this call
    std::atomic<bool> caller_sleeping_{false};
    alignas(64) std::atomic<bool> busy_{false};
    std::atomic<bool> stopping_{false};

    std::mutex mutex_; // the caller's sleep on done_, and growing workers_
    std::condition_variable done_;
    std::vector<std::unique_ptr<worker>> workers_;
};

/// Set when the pool has been destroyed (static destruction): calls made after it, from
/// destructors of statics created before the pool, run their chunks inline.
inline constinit std::atomic<bool> pool_destroyed{false};

/// The program's pool, created on first use; nullptr once it has been destroyed, and in the
/// child of a fork().
inline worker_pool* shared_pool() {
    if (pool_destroyed.load(std::memory_order_acquire) ||
        pool_in_forked_child().load(std::memory_order_relaxed))
        return nullptr;
    struct owner {
        worker_pool* pool = new worker_pool;
        ~owner() {
            pool_destroyed.store(true, std::memory_order_release);
            // A forked child's pool is left alone: its workers, and the waits on its condition
            // variables, are the parent's (destroying them would wait for those threads).
            if (!pool_in_forked_child().load()) delete pool;
        }
    };
    static owner the;
    return the.pool;
}

} // namespace orient::batch::detail
