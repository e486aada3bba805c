#include <ShapeTF/io/AsyncVolumeLoad.h>

#include <exception>
#include <utility>

namespace shapetf {

AsyncVolumeLoad::AsyncVolumeLoad(std::string name, Task task)
    : name_(std::move(name)), thread_([this, task = std::move(task)] { run(task); }) {}

AsyncVolumeLoad::~AsyncVolumeLoad() {
  cancel();
  if (thread_.joinable()) thread_.join();
}

void AsyncVolumeLoad::cancel() { cancel_.store(true); }

void AsyncVolumeLoad::run(const Task& task) {
  const ProgressCallback progress = [this](float fraction) {
    float seen = progress_.load();
    while (fraction > seen && !progress_.compare_exchange_weak(seen, fraction)) {
    }
    return !cancel_.load();
  };
  std::shared_ptr<Volume> volume;
  std::string error;
  try {
    volume = std::make_shared<Volume>(task(progress));
  } catch (const std::exception& e) {
    // std::bad_alloc included: a volume too large for the memory is a failed load like any other.
    error = e.what();
  } catch (...) {
    error = name_ + ": the load failed with an unknown exception";
  }
  if (volume && cancel_.load()) {
    volume.reset();
    error = name_ + ": loading cancelled";
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    volume_ = std::move(volume);
    error_ = std::move(error);
    done_ = true;
  }
  finished_.notify_all();
}

bool AsyncVolumeLoad::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void AsyncVolumeLoad::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return done_; });
}

std::shared_ptr<Volume> AsyncVolumeLoad::volume() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return volume_;
}

std::string AsyncVolumeLoad::error() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

} // namespace shapetf
