// Independent runs of a sweep on all cores: run(i) for i in [0, n) by a few worker threads
// that take the next index in turn. Each result lands in its own slot, so the outcome does not
// depend on the number of threads or their timing (every run is deterministic on its own);
// only the wall time does. The first exception a run throws is rethrown after all workers
// stop. Runs must not touch shared state (GSL's error handler is one: set up every run's
// inputs before, on the calling thread).
#pragma once

#include "cases/framework/progress.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace demefg::cases {

/// Threads parallel_runs uses: the hardware's, at least 1.
inline unsigned run_threads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls run(i) once for every i in [0, n), on up to run_threads() threads.
template <class Run> void parallel_runs(std::size_t n, Run&& run) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < n;) {
            try {
                run(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next.store(n); // no new runs
            }
        }
    };
    const unsigned threads = unsigned(std::min<std::size_t>(run_threads(), n));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (auto& t : pool)
        t.join();
    if (failure) std::rethrow_exception(failure);
}

/// parallel_runs with a progress line (`what`, counted in `unit`) as runs finish; returns the
/// wall time [s].
template <class Run>
double parallel_runs_with_progress(const std::string& what, const std::string& unit, std::size_t n,
                                   Run&& run) {
    Progress progress(what, double(n), unit, 1);
    std::mutex progress_mutex;
    std::size_t done = 0;
    const auto t0 = std::chrono::steady_clock::now();
    parallel_runs(n, [&](std::size_t i) {
        run(i);
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress.tick(double(++done));
    });
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace demefg::cases
