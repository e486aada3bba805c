#pragma once
/// \file
/// A small persistent thread pool for the CPU ray caster: the workers live as long as the pool,
/// so a frame costs no thread creation. run(n, job) calls job(i) for i in [0, n) on the workers
/// and the calling thread (work taken from one atomic counter, so fast tiles free their thread
/// for the next one) and returns when every call has returned. One run() at a time per pool.

#include <ShapeTF/ShapeTFExport.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace shapetf {

/// A persistent pool of worker threads; see the file description.
class SHAPETF_EXPORT ThreadPool {
public:
  /// threads <= 0: std::thread::hardware_concurrency() (at least 1). The caller counts as one
  /// thread, so threads - 1 workers are started.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads a run() uses, the calling thread included.
  int threadCount() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls job(i) for every i in [0, count). Exceptions from jobs are not allowed (they would
  /// terminate): jobs report errors through their own data.
  void run(int count, const std::function<void(int)>& job);

private:
  void workerLoop();
  void drain(const std::function<void(int)>* job, int count);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(int)>* job_ = nullptr;
  int count_ = 0;
  std::atomic<int> next_{0};
  int busy_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

} // namespace shapetf
