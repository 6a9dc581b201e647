// How the frame's passes share a run's work among the workers: in slices of
// consecutive items, so that bins hold triangles in order for any thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "renderer/thread_pool.hpp"

namespace glim::render {

/// The vertex, bin and lighting passes split a run's work into slices, two
/// per worker when there are several: consecutive stretches of the run's
/// items (vertices or triangles), batch after batch. A slice's bins then
/// hold triangles in triangle order, and the bins of slices 0, 1, ... in
/// turn hold the run's triangles in order, whatever the worker count.
class RunSlices {
  public:
    static int per_worker(int workers) { return workers == 1 ? 1 : 2; }
    /// How many slices a run has for `workers` workers.
    static int count(int workers) { return workers * per_worker(workers); }

    /// Items of batch k of the run: items_of(k).
    template <class ItemsOf>
    RunSlices(std::size_t batches, int workers, ItemsOf items_of)
        : slices_(count(workers)), starts_(batches + 1, 0) {
        for (std::size_t k = 0; k < batches; ++k) starts_[k + 1] = starts_[k] + items_of(k);
    }
    /// Calls f(k, begin, end) for each batch k with items [begin, end) in slice s.
    template <class F>
    void for_each_part(int s, F f) const {
        const std::uint64_t total = starts_.back();
        const std::uint64_t lo = total * static_cast<std::uint64_t>(s) / static_cast<std::uint64_t>(slices_);
        const std::uint64_t hi = total * static_cast<std::uint64_t>(s + 1) / static_cast<std::uint64_t>(slices_);
        if (lo >= hi) return;
        // The first batch that ends after lo.
        std::size_t k =
            static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), lo) - starts_.begin()) - 1;
        for (; k + 1 < starts_.size() && starts_[k] < hi; ++k) {
            const std::uint64_t b = std::max(lo, starts_[k]), e = std::min(hi, starts_[k + 1]);
            if (b < e) f(k, static_cast<std::uint32_t>(b - starts_[k]), static_cast<std::uint32_t>(e - starts_[k]));
        }
    }

  private:
    int slices_;
    std::vector<std::uint64_t> starts_;
};

/// Runs job(worker, slice) once for every slice of RunSlices: worker w
/// takes its own slices (w * per_worker, ...) first, in order, then those
/// of the other workers that no worker has taken yet. Each pass thus keeps
/// to the slices the worker had in the pass before (the vertices it
/// transformed are mostly those its binning reads, in its own cache), and
/// when one core runs slower for a while, as on a shared host, the faster
/// worker takes over what the slower has not started.
template <class Job>
void run_slices(ThreadPool& pool, Job job) {
    const int workers = pool.size(), per_worker = RunSlices::per_worker(workers);
    const std::unique_ptr<std::atomic<int>[]> taken(new std::atomic<int>[static_cast<std::size_t>(workers)]());
    pool.run([&](int w) {
        for (int k = 0; k < workers; ++k) {
            const int owner = (w + k) % workers;
            std::atomic<int>& next = taken[static_cast<std::size_t>(owner)];
            for (int i = next.fetch_add(1, std::memory_order_relaxed); i < per_worker;
                 i = next.fetch_add(1, std::memory_order_relaxed))
                job(w, owner * per_worker + i);
        }
    });
}

}  // namespace glim::render
