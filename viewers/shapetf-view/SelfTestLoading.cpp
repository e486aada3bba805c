#include "SelfTestLoading.h"

#include "MainWindow.h"

#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/SoLoadRaw.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace shapetf::view {

namespace {

// How long one wait for the background loader may take, in wall time. A wait ends as soon as its
// condition holds (milliseconds on an idle machine); the guard only turns a load that never ends
// into a failed check. It was 10 s, which a load once ran past in CI stage 2 (ASan, about 3x
// slower, on 2 cores shared with the other tests); 60 s leaves room for that and stays well
// inside the app test's 300 s time limit.
constexpr qint64 kLoadWaitLimitMs = 60000;

// Runs the Qt event loop (and with it SoQt's processing of Coin's sensor queues) until a condition
// holds, kLoadWaitLimitMs at most. A wait that runs out fails a check naming what it waited for;
// after one has, the later waits only test their condition, so that a load that never ends fails
// within one limit instead of several (and the test's own time limit, which prints no checks).
class EventLoopWaits {
public:
  using Check = std::function<void(bool, const std::string&)>;
  explicit EventLoopWaits(const Check& check) : check_(check) {}

  bool until(const std::string& what, const std::function<bool()>& done) {
    QElapsedTimer clock;
    clock.start();
    while (!timedOut_ && !done() && clock.elapsed() < kLoadWaitLimitMs) QApplication::processEvents(QEventLoop::AllEvents, 20);
    if (done()) return true;
    check_(false, timedOut_ ? what + ": not waited for (an earlier wait timed out)"
                            : "timed out after " + std::to_string(kLoadWaitLimitMs / 1000) + " s waiting for " + what);
    timedOut_ = true;
    return false;
  }

private:
  const Check& check_;
  bool timedOut_ = false;
};

} // namespace

// A background load (issue 14) in the app's own main loop: the reader is held at 50 % until the
// check lets it go, so "the view is live while loading" is seen, not timed.
void checkBackgroundLoad(MainWindow& window, const QString& dir, const std::function<void(bool, const std::string&)>& check) {
  Network& net = window.network();
  SoLoadRaw* loader = net.loader();
  check(loader && loader->asynchronous.getValue(), "the app's loader loads asynchronously");
  if (!loader) return;
  loader->update();
  const std::string previousFile = loader->fileName.getValue().getString();
  const std::uint64_t revision = loader->getRevision();
  QDir().mkpath(dir);
  const std::string nrrd = (dir + "/background.nrrd").toStdString();
  {
    std::ofstream out(nrrd, std::ios::binary);
    out << "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 6 5 4\nencoding: raw\nendian: little\n\n";
    for (std::uint16_t v = 0; v < 120; ++v) out.write(reinterpret_cast<const char*>(&v), 2);
  }
  struct Gate {
    std::mutex mutex;
    std::condition_variable cv;
    bool waiting = false, open = false;
  };
  auto gate = std::make_shared<Gate>();
  loader->setVolumeReader([gate](const shapetf::VolumeLoadOptions& o, const shapetf::ProgressCallback& p) {
    if (!p(0.5f)) throw std::runtime_error(o.fileName + ": loading cancelled");
    std::unique_lock<std::mutex> lock(gate->mutex);
    gate->waiting = true;
    gate->cv.notify_all();
    while (!gate->cv.wait_for(lock, std::chrono::milliseconds(2), [&] { return gate->open; })) {
      lock.unlock();
      if (!p(0.5f)) throw std::runtime_error(o.fileName + ": loading cancelled");
      lock.lock();
    }
    lock.unlock();
    return shapetf::loadVolume(o, p);
  });
  bool finished = false, succeeded = false;
  std::string message;
  float lastProgress = 0.0f;
  const auto done = [&](bool ok, const std::string& m) {
    finished = true;
    succeeded = ok;
    message = m;
  };
  std::string error;
  EventLoopWaits wait(check);
  const bool started = net.setVolumeInBackground(nrrd, [&](float f) { lastProgress = f; }, done, &error);
  const bool held = wait.until("the test reader to hold the load at 50 %", [&] {
    std::lock_guard<std::mutex> lock(gate->mutex);
    return gate->waiting;
  });
  wait.until("the 50 % progress to reach the window", [&] { return lastProgress >= 0.5f; });
  check(started && held && loader->isLoading() && !finished && loader->getRevision() == revision &&
            loader->status.getValue() == "LOADING" && lastProgress == 0.5f,
        "while the reader works the loop runs, the old volume stays and progress reaches the window (" +
            std::to_string(lastProgress) + ")");
  {
    std::lock_guard<std::mutex> lock(gate->mutex);
    gate->open = true;
  }
  gate->cv.notify_all();
  wait.until("the held load to finish", [&] { return finished; });
  check(finished && succeeded && loader->loadedDimensions.getValue() == SbVec3i32(6, 5, 4) &&
            loader->getRevision() == revision + 1,
        "when the worker is done the sensor queue publishes the new volume (" + message + ")");
  finished = false;
  const std::string missing = (dir + "/no-such-volume.nrrd").toStdString();
  net.setVolumeInBackground(missing, {}, done, &error);
  wait.until("the load of a missing file to fail", [&] { return finished; });
  check(finished && !succeeded && message.find(missing) != std::string::npos &&
            loader->loadedDimensions.getValue() == SbVec3i32(6, 5, 4),
        "a failing background load reports its error and keeps the volume (" + message + ")");
  wait.until("the loader to be idle after the failed load", [&] { return !loader->isLoading(); });
  loader->setVolumeReader({});
  finished = false;
  net.setVolumeInBackground(previousFile, {}, done, &error);
  wait.until("the load back to the network's own volume to finish", [&] { return finished; });
  check(finished && succeeded && loader->fileName.getValue() == previousFile.c_str(),
        "and back to the network's own volume (" + message + ")");
}

} // namespace shapetf::view
