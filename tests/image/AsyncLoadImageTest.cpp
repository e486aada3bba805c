// The slicer keeps drawing the previous volume while SoLoadRaw loads the next one asynchronously
// (issue 14): the same bytes and no upload until the worker's result is published.
#include <catch2/catch.hpp>

#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>

namespace {

constexpr int kSize = 96;

// Holds the worker until open(); keeps reporting meanwhile, so that a cancel (or the node's
// destruction after a failed check) still stops it.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool waiting = false;
  bool isOpen = false;
  void open() {
    std::lock_guard<std::mutex> lock(mutex);
    isOpen = true;
    cv.notify_all();
  }
  void waitUntilHeld() {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock, [&] { return waiting; });
  }
};

} // namespace

TEST_CASE("the slicer draws the previous volume until the asynchronous load is done", "[image][slicer][async]") {
  shapetf::test::SliceScene scene(shapetf::test::phantom(48), 20.0f, 25.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable());
  scene.slicer->numSlices = 64;
  auto* loader = new SoLoadRaw;
  loader->phantomSize = 48; // the same phantom the scene was framed for
  scene.root->replaceChild(scene.source, loader);
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto first = renderer.render(scene.root);
  const auto& stats = scene.slicer->getStatistics();
  REQUIRE(stats.volumeUploads == 1);
  REQUIRE(loader->status.getValue() == "PHANTOM");

  auto gate = std::make_shared<Gate>();
  loader->setVolumeReader([gate](const shapetf::VolumeLoadOptions& o, const shapetf::ProgressCallback& progress) {
    std::unique_lock<std::mutex> lock(gate->mutex);
    gate->waiting = true;
    gate->cv.notify_all();
    while (!gate->cv.wait_for(lock, std::chrono::milliseconds(2), [&] { return gate->isOpen; })) {
      lock.unlock();
      if (!progress(0.5f)) throw shapetf::Error(o.fileName + ": loading cancelled");
      lock.lock();
    }
    shapetf::HeadPhantomOptions next;
    next.size = 48;
    next.coverage = shapetf::HeadPhantomCoverage::FULL_HEAD; // the skull cap: another image
    return shapetf::makeHeadPhantom(next);
  });
  loader->asynchronous = TRUE;
  loader->fileName = "held-by-the-test";
  const auto whileLoading = renderer.render(scene.root); // this render starts the worker
  gate->waitUntilHeld();
  const auto stillLoading = renderer.render(scene.root);
  CHECK(loader->status.getValue() == "LOADING");
  CHECK(whileLoading == first);
  CHECK(stillLoading == first);
  CHECK(stats.volumeUploads == 1);

  gate->open();
  REQUIRE(loader->update()); // waits for the worker and publishes its volume
  CHECK(loader->status.getValue() == "LOADED");
  const auto after = renderer.render(scene.root);
  CHECK(stats.volumeUploads == 2);
  CHECK(after != first);
}
