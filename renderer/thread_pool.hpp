// A small fork-join pool: run(job) calls job(worker) once on every worker
// (the calling thread is worker 0) and returns when all have finished.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace glim::render {

class ThreadPool {
  public:
    /// `workers` <= 0 means the hardware concurrency.
    explicit ThreadPool(int workers);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return workers_; }
    void run(const std::function<void(int)>& job);

  private:
    void worker_loop(int index);

    int workers_ = 1;
    std::vector<std::thread> threads_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const std::function<void(int)>* job_ = nullptr;
    unsigned generation_ = 0;
    int pending_ = 0;
    bool stop_ = false;
};

}  // namespace glim::render
