#pragma once
/// Independent runs spread over threads. Every run writes only its own result slot and
/// shares nothing mutable (the model's evaluation is const and allocation-free), so the
/// results are bit-identical to a serial loop whatever the thread count and scheduling.
/// Threads take the next run index from an atomic counter (std::thread; no pool is kept
/// between calls). An exception from a run is rethrown after all threads have joined: the
/// one of the lowest run index that failed, so a failing batch fails the same way serially.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <optional>
#include <span>
#include <thread>
#include <type_traits>
#include <vector>

#include "simulator/aircraft_model.h"
#include "simulator/simulation.h"

namespace tailsim::simulator {

/// threads == 0: std::thread::hardware_concurrency() (at least 1).
unsigned batch_threads(unsigned threads);

/// results[i] = run(i) for i in [0, n), on batch_threads(threads) threads.
template <class Run>
auto parallel_map(std::size_t n, const Run& run, unsigned threads = 0)
    -> std::vector<std::invoke_result_t<const Run&, std::size_t>> {
  using R = std::invoke_result_t<const Run&, std::size_t>;
  std::vector<std::optional<R>> slots(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  const auto work = [&]() {
    for (std::size_t i = next.fetch_add(1); i < n; i = next.fetch_add(1)) {
      try {
        slots[i].emplace(run(i));
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const unsigned count =
      static_cast<unsigned>(std::min<std::size_t>(batch_threads(threads), n == 0 ? 1 : n));
  std::vector<std::thread> pool;
  pool.reserve(count > 0 ? count - 1 : 0);
  for (unsigned k = 1; k < count; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<R> results;
  results.reserve(n);
  for (std::optional<R>& s : slots) results.push_back(std::move(*s));
  return results;
}

/// One run of a batch: the model (not owned; it must outlive the batch), the initial state
/// at times.front(), the output time base and the largest step (<= 0: the model's).
struct BatchRun {
  const AircraftModel* model = nullptr;
  AircraftState<double> initial;
  std::vector<double> times;
  double max_step = 0.0;
};

/// simulate() of every run, on batch_threads(threads) threads.
std::vector<SimulationHistory<double>> simulate_batch(std::span<const BatchRun> runs,
                                                      unsigned threads = 0);

}  // namespace tailsim::simulator
