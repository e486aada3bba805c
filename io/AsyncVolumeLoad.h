#pragma once
/// \file
/// shapetf::AsyncVolumeLoad: one volume load on a worker thread, with progress and cancel.
///
/// Plain C++ (no Coin): the worker runs only the task it is given (typically shapetf::loadVolume()
/// or shapetf::makeHeadPhantom()), and the owner thread collects the result. SoLoadRaw uses it for
/// its `asynchronous` mode; anything may, as long as the task itself is safe to run on another
/// thread (the readers of io/ are: they share no state).
///
/// The task gets a ProgressCallback; the fraction it reports is kept as progress() (never smaller
/// than a fraction reported before, so that a bar does not run back), and the callback returns false
/// once cancel() was called, which makes the readers throw "<file>: loading cancelled". A task that
/// ends after cancel() counts as cancelled even when it returned a volume. The destructor cancels and
/// joins the worker, so no thread outlives the object and nothing the task captured is used after it.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace shapetf {

/// A volume load running on its own thread; see the file description.
class SHAPETF_EXPORT AsyncVolumeLoad {
public:
  /// The work: loads and returns a volume, calls `progress` with fractions in [0, 1], and throws
  /// (any std::exception) on failure.
  using Task = std::function<Volume(const ProgressCallback& progress)>;

  /// Starts the worker thread at once. `name` (the file, or "the phantom") begins the message of a
  /// cancelled load.
  AsyncVolumeLoad(std::string name, Task task);
  /// Cancels and waits for the worker (it stops at the task's next progress report).
  ~AsyncVolumeLoad();
  AsyncVolumeLoad(const AsyncVolumeLoad&) = delete;
  AsyncVolumeLoad& operator=(const AsyncVolumeLoad&) = delete;

  /// Asks the task to stop; thread-safe, returns at once.
  void cancel();
  /// True once cancel() was called (from any thread).
  bool cancelRequested() const { return cancel_.load(); }
  /// The largest fraction the task reported so far, 0..1 (1 only after a finished task reported it).
  float progress() const { return progress_.load(); }
  /// True once the task returned or threw.
  bool done() const;
  /// Blocks until done().
  void wait();
  /// After done(): the volume, NULL when the load failed or was cancelled.
  std::shared_ptr<Volume> volume() const;
  /// After done(): why it failed ("<name>: loading cancelled" after cancel()), "" after a success.
  std::string error() const;

private:
  void run(const Task& task);

  std::string name_;
  std::atomic<bool> cancel_{false};
  std::atomic<float> progress_{0.0f};
  mutable std::mutex mutex_;
  std::condition_variable finished_;
  bool done_ = false;
  std::shared_ptr<Volume> volume_;
  std::string error_;
  std::thread thread_; // last: started after every other member exists
};

} // namespace shapetf
