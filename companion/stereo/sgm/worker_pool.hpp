// A fixed pool of worker threads, created with the matcher: run(job) calls
// job(index, count) on every thread of the pool — the calling thread is
// index 0 — and returns when all have finished. Dispatch takes a reference to
// the job, never a copy, so a frame allocates nothing.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace navbox::stereo {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }

  template <typename Job>
  void run(Job& job) {
    run_erased([](void* context, int index, int count) { (*static_cast<Job*>(context))(index, count); },
               &job);
  }

 private:
  using Erased = void (*)(void*, int, int);
  void run_erased(Erased fn, void* context);
  void worker_loop(int index);

  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
  Erased fn_ = nullptr;
  void* context_ = nullptr;
  std::vector<std::thread> workers_;
};

}  // namespace navbox::stereo
