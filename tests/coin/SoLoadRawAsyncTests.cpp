// SoLoadRaw's asynchronous mode, driven by a reader that stops at fixed fractions until the test
// lets it go on: every interleaving below is forced by latches, none by timing.
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>

#include <Inventor/SoDB.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoFieldSensor.h>
#include <Inventor/sensors/SoNodeSensor.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

// Reports each of `steps` as progress, then waits at it until release(); while waiting it keeps
// reporting (as a real reader does between chunks), so a cancel is seen without a release. After the
// last step it reads the file with shapetf::loadVolume().
class GatedReader {
public:
  explicit GatedReader(std::vector<float> steps) : steps_(std::move(steps)) {}

  SoLoadRaw::VolumeReader reader() {
    return [this](const shapetf::VolumeLoadOptions& o, const shapetf::ProgressCallback& p) { return read(o, p); };
  }
  // Blocks until the reader waits at step `k` (0-based).
  void waitAtStep(int k) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return waitingAt_ == k; });
  }
  void release() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++released_;
    changed_.notify_all();
  }
  // Blocks until read() has returned or thrown; true when it stopped because of a cancel.
  bool waitEnded() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return ended_; });
    return cancelled_;
  }
  bool ended() {
    std::lock_guard<std::mutex> lock(mutex_);
    return ended_;
  }

private:
  shapetf::Volume read(const shapetf::VolumeLoadOptions& o, const shapetf::ProgressCallback& progress) {
    try {
      for (int k = 0; k < static_cast<int>(steps_.size()); ++k) {
        if (!progress(steps_[k])) throw shapetf::Error(o.fileName + ": loading cancelled");
        std::unique_lock<std::mutex> lock(mutex_);
        waitingAt_ = k; // after the report, so that the test sees this step's fraction
        changed_.notify_all();
        while (!changed_.wait_for(lock, std::chrono::milliseconds(2), [&] { return released_ > k; })) {
          lock.unlock();
          if (!progress(steps_[k])) throw shapetf::Error(o.fileName + ": loading cancelled");
          lock.lock();
        }
        waitingAt_ = -1;
      }
      shapetf::Volume v = shapetf::loadVolume(o, progress);
      end(false);
      return v;
    } catch (const shapetf::Error& e) {
      end(std::string(e.what()).find("cancelled") != std::string::npos);
      throw;
    }
  }
  void end(bool cancelled) {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    cancelled_ = cancelled;
    changed_.notify_all();
  }

  const std::vector<float> steps_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int waitingAt_ = -1;
  int released_ = 0;
  bool ended_ = false;
  bool cancelled_ = false;
};

struct Seen {
  std::shared_ptr<const shapetf::Volume> volume;
  std::uint64_t revision = 0;
};

// A loader and a probe after it that records what the renderers would get.
struct Rig {
  Rig() {
    root = new SoSeparator;
    root->ref();
    loader = new SoLoadRaw;
    loader->phantomSize = 16;
    auto* probe = new SoCallback;
    probe->setCallback(
        [](void* data, SoAction* action) {
          if (!action->getState()) return;
          auto* s = static_cast<Seen*>(data);
          s->volume = SoLoadedVolumeElement::getVolume(action->getState());
          s->revision = SoLoadedVolumeElement::getRevision(action->getState());
        },
        &seen);
    root->addChild(loader);
    root->addChild(probe);
  }
  ~Rig() {
    if (root) root->unref();
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
  Seen traverse() {
    SoCallbackAction cb;
    cb.apply(root);
    return seen;
  }
  // Points the loader at a RAW file of nx x 3 x 2 16-bit voxels, the asynchronous way.
  void pointAt(const std::string& file, int nx, SoLoadRaw::VolumeReader reader) {
    loader->setVolumeReader(std::move(reader));
    loader->asynchronous = TRUE;
    loader->fileName = file.c_str();
    loader->format = SoLoadRaw::RAW;
    loader->dimensions.setValue(nx, 3, 2);
  }
  SoSeparator* root = nullptr;
  SoLoadRaw* loader = nullptr;
  Seen seen;
};

std::string writeRaw(const std::string& name, int nx) {
  const std::string path = shapetf::test::makeTempDir("async-" + name) + "/" + name;
  std::vector<std::uint16_t> values(static_cast<std::size_t>(nx) * 6);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::uint16_t>(100 + 10 * i);
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * 2));
  return path;
}

// Processes the timer queue, as a main loop does, until the load ended (at most 5 s, a failure).
void runSensorsUntilLoaded(SoLoadRaw* loader) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (loader->isLoading() && std::chrono::steady_clock::now() < deadline) {
    SoDB::getSensorManager()->processTimerQueue();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE_FALSE(loader->isLoading());
}

} // namespace

TEST_CASE("SoLoadRaw async: the previous volume stays until the new one is ready", "[SoLoadRaw][async]") {
  const std::vector<float> steps{0.2f, 0.45f, 0.7f};
  GatedReader gate(steps); // before the rig: it outlives the node whose worker calls it
  Rig rig;
  const auto phantom = rig.loader->getVolume();
  REQUIRE(phantom);
  const std::string file = writeRaw("four.raw", 4);
  rig.pointAt(file, 4, gate.reader());

  std::vector<float> ticks;
  SoFieldSensor progressSensor([](void* data, SoSensor* s) {
    static_cast<std::vector<float>*>(data)->push_back(
        static_cast<SoSFFloat*>(static_cast<SoFieldSensor*>(s)->getAttachedField())->getValue());
  }, &ticks);
  progressSensor.setPriority(0);
  progressSensor.attach(&rig.loader->progress);
  int redrawsForProgress = 0;
  struct Watch {
    SoLoadRaw* loader;
    int* count;
  } watch{rig.loader, &redrawsForProgress};
  SoNodeSensor rootSensor([](void* data, SoSensor* s) {
    auto* w = static_cast<Watch*>(data);
    if (static_cast<SoNodeSensor*>(s)->getTriggerField() == &w->loader->progress) ++*w->count;
  }, &watch);
  rootSensor.setPriority(0);
  rootSensor.attach(rig.root);

  Seen seen = rig.traverse(); // starts the worker and does not wait for it
  CHECK(rig.loader->isLoading());
  CHECK(rig.loader->status.getValue() == "LOADING");
  CHECK(seen.volume == phantom);
  CHECK(seen.revision == 1);
  for (int k = 0; k < static_cast<int>(steps.size()); ++k) {
    gate.waitAtStep(k);
    CHECK(rig.loader->pollLoading());
    CHECK(rig.loader->progress.getValue() == Approx(steps[k]));
    if (k == 1) rig.loader->histogramBins = 16; // while the worker runs: binned again afterwards
    seen = rig.traverse();
    CHECK(seen.volume == phantom);
    CHECK(seen.revision == 1);
    CHECK(rig.loader->status.getValue() == "LOADING");
    gate.release();
  }
  runSensorsUntilLoaded(rig.loader); // the node's own SoTimerSensor publishes the result
  CHECK(rig.loader->status.getValue() == "LOADED");
  CHECK(rig.loader->errorMessage.getValue() == "");
  CHECK(rig.loader->progress.getValue() == 1.0f);
  CHECK(rig.loader->loadedDimensions.getValue() == SbVec3i32(4, 3, 2));
  CHECK(rig.loader->dataRange.getValue() == SbVec2f(100.0f, 330.0f));
  seen = rig.traverse();
  REQUIRE(seen.volume);
  CHECK(seen.volume != phantom);
  CHECK(seen.volume->dims == std::array<int, 3>{{4, 3, 2}});
  CHECK(seen.revision == 2);
  CHECK(rig.loader->histogram.getNum() == 16);

  REQUIRE(ticks.size() >= steps.size() + 1);
  CHECK(ticks.front() == 0.0f);
  for (std::size_t i = 1; i < ticks.size(); ++i) CHECK(ticks[i] >= ticks[i - 1]);
  CHECK(ticks.back() == 1.0f);
  CHECK(redrawsForProgress == 0);
}

TEST_CASE("SoLoadRaw async: cancel keeps the previous volume and says so", "[SoLoadRaw][async]") {
  GatedReader gate({0.3f});
  Rig rig;
  const auto phantom = rig.loader->getVolume();
  const std::string file = writeRaw("cancelled.raw", 4);
  rig.pointAt(file, 4, gate.reader());
  rig.traverse();
  gate.waitAtStep(0);
  rig.loader->cancel.touch();
  CHECK(gate.waitEnded()); // the reader saw the cancel without being released
  CHECK(rig.loader->update() == true);
  CHECK_FALSE(rig.loader->isLoading());
  CHECK(rig.loader->status.getValue() == "FAILED");
  const std::string message = rig.loader->errorMessage.getValue().getString();
  CHECK(message.find(file) != std::string::npos);
  CHECK(message.find("cancelled") != std::string::npos);
  CHECK(rig.loader->progress.getValue() == Approx(0.3f)); // where it stopped
  const Seen seen = rig.traverse();
  CHECK(seen.volume == phantom);
  CHECK(seen.revision == 1);
  CHECK(rig.loader->loadedDimensions.getValue() == SbVec3i32(16, 16, 16));
  // The next input change tries again.
  rig.loader->setVolumeReader({});
  rig.loader->dimensions.setValue(2, 6, 2);
  rig.traverse();
  CHECK(rig.loader->update());
  CHECK(rig.loader->status.getValue() == "LOADED");
  CHECK(rig.loader->loadedDimensions.getValue() == SbVec3i32(2, 6, 2));
}

TEST_CASE("SoLoadRaw async: every failure reaches status and errorMessage", "[SoLoadRaw][async][errors]") {
  Rig rig;
  const auto phantom = rig.loader->getVolume();
  SECTION("a missing file") {
    const std::string missing = shapetf::test::makeTempDir("async-load") + "/no-such.raw";
    rig.pointAt(missing, 4, {});
    rig.traverse();
    CHECK(rig.loader->status.getValue() == "LOADING");
    runSensorsUntilLoaded(rig.loader);
    CHECK(rig.loader->status.getValue() == "FAILED");
    CHECK(std::string(rig.loader->errorMessage.getValue().getString()).find(missing) != std::string::npos);
  }
  SECTION("a file smaller than its dimensions") {
    const std::string file = writeRaw("short.raw", 4);
    rig.pointAt(file, 5, {});
    rig.traverse();
    CHECK(rig.loader->getVolume() == phantom); // waits for the worker
    CHECK(rig.loader->status.getValue() == "FAILED");
    const std::string message = rig.loader->errorMessage.getValue().getString();
    CHECK(message.find(file) != std::string::npos);
    CHECK(message.find("truncated") != std::string::npos);
  }
  SECTION("a bad histogramBins, checked on the worker") {
    const std::string file = writeRaw("bins.raw", 4);
    rig.pointAt(file, 4, {});
    rig.loader->histogramBins = 0;
    rig.traverse();
    runSensorsUntilLoaded(rig.loader);
    CHECK(rig.loader->status.getValue() == "FAILED");
    CHECK(std::string(rig.loader->errorMessage.getValue().getString()).find("bins") != std::string::npos);
  }
  const Seen seen = rig.traverse();
  CHECK(seen.volume == phantom);
  CHECK(seen.revision == 1);
}

TEST_CASE("SoLoadRaw async: a new fileName cancels the running load", "[SoLoadRaw][async]") {
  GatedReader gate({0.5f});
  Rig rig;
  rig.loader->getVolume();
  const std::string first = writeRaw("first.raw", 4);
  const std::string second = writeRaw("second.raw", 4);
  rig.pointAt(first, 4, [&](const shapetf::VolumeLoadOptions& o, const shapetf::ProgressCallback& p) {
    return o.fileName == first ? gate.reader()(o, p) : shapetf::loadVolume(o, p);
  });
  std::vector<std::string> statuses;
  SoFieldSensor statusSensor([](void* data, SoSensor* s) {
    static_cast<std::vector<std::string>*>(data)->push_back(
        static_cast<SoSFString*>(static_cast<SoFieldSensor*>(s)->getAttachedField())->getValue().getString());
  }, &statuses);
  statusSensor.setPriority(0);
  statusSensor.attach(&rig.loader->status);
  rig.traverse();
  gate.waitAtStep(0);
  rig.loader->fileName = second.c_str();
  rig.traverse(); // starts the second load, which cancels (and joins) the first
  CHECK(gate.ended());
  CHECK(gate.waitEnded()); // stopped by the cancel, never released
  CHECK(rig.loader->isLoading());
  runSensorsUntilLoaded(rig.loader);
  CHECK(rig.loader->status.getValue() == "LOADED");
  CHECK(rig.loader->fileName.getValue() == second.c_str());
  CHECK(rig.loader->getRevision() == 2); // the superseded load published nothing
  for (const std::string& s : statuses) CHECK(s != "FAILED");
}

TEST_CASE("SoLoadRaw async: destroying the node while it loads stops the worker", "[SoLoadRaw][async]") {
  const std::string file = writeRaw("destroyed.raw", 4);
  GatedReader gate({0.1f, 0.6f});
  {
    Rig rig;
    rig.loader->getVolume();
    rig.pointAt(file, 4, gate.reader());
    rig.traverse();
    gate.waitAtStep(0);
    rig.loader->pollLoading();
    CHECK(rig.loader->isLoading());
  } // unref: the node cancels the worker and waits for it
  CHECK(gate.ended());
  CHECK(gate.waitEnded());
}

TEST_CASE("SoLoadRaw async: the new fields round-trip and the outputs stay out of files", "[SoLoadRaw][async]") {
  Rig rig;
  rig.loader->asynchronous = TRUE;
  rig.traverse();
  REQUIRE(rig.loader->update());
  CHECK(rig.loader->status.getValue() == "PHANTOM"); // the phantom loads on the worker too
  CHECK(rig.loader->progress.getValue() == 1.0f);
  rig.loader->cancel.touch(); // nothing runs: no effect
  CHECK(rig.loader->status.getValue() == "PHANTOM");
  std::string error;
  const std::string text = ShapeTF::writeIvString(rig.loader);
  INFO(text);
  CHECK(text.find("asynchronous TRUE") != std::string::npos);
  // (The names are in the `fields [ ... ]` header; the values of outputs and triggers are not written.)
  CHECK(text.find("    progress") == std::string::npos);
  CHECK(text.find("    cancel") == std::string::npos);
  CHECK(text.find("LOADING") == std::string::npos);
  SoSeparator* back = ShapeTF::readIvString(text, "written", &error);
  REQUIRE(back);
  back->ref();
  auto* reread = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(back, SoLoadRaw::getClassTypeId()));
  REQUIRE(reread);
  CHECK(reread->asynchronous.getValue() == TRUE);
  // A program without a main loop still gets the volume: getVolume() waits for the worker.
  CHECK(reread->getVolume() != nullptr);
  CHECK(reread->status.getValue() == "PHANTOM");
  back->unref();
}

TEST_CASE("SoLoadRaw async: a cancel after the reader returned still keeps the previous volume", "[SoLoadRaw][async]") {
  GatedReader gate({0.4f});
  Rig rig;
  const auto phantom = rig.loader->getVolume();
  const std::string file = writeRaw("late-cancel.raw", 4);
  rig.pointAt(file, 4, gate.reader());
  rig.traverse();
  gate.waitAtStep(0);
  gate.release();
  CHECK_FALSE(gate.waitEnded()); // the reader read the file: the result exists, not yet published
  rig.loader->cancel.touch();
  rig.loader->update();
  CHECK(rig.loader->status.getValue() == "FAILED");
  CHECK(std::string(rig.loader->errorMessage.getValue().getString()) == file + ": loading cancelled");
  CHECK(rig.loader->getVolume() == phantom);
  CHECK(rig.loader->getRevision() == 1);
}
