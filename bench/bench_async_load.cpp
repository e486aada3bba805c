// How long SoLoadRaw blocks the thread that traverses the scene (the viewer's main thread) while it
// loads, with `asynchronous` FALSE and TRUE (issue 14). For each volume and mode a fresh node is
// traversed by an SoCallbackAction right after fileName is set (a viewer's first frame), then, in
// the asynchronous mode, traversed and polled every 16 ms (the frames a 60 Hz viewer draws while the
// worker reads) until the new volume is published. Printed per volume, medians over `repeats` runs
// (argument 1, default 3): the blocking traversal, the longest traversal + poll while the worker
// runs, the poll that publishes the volume (outputs, histogram), and the time until then.
// Usage: bench_async_load [repeats] [data-dir]

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/nodes/SoLoadRaw.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double firstTraversal = 0.0; // the traversal that finds the node stale
  double longestFrame = 0.0;   // the longest traversal + poll while the worker runs
  double publishing = 0.0;     // the poll that takes the result
  double published = 0.0;      // from fileName set to the new volume's publication
  int frames = 0;
};

Timing loadOnce(const std::string& file, int phantomSize, bool asynchronous) {
  auto* root = new SoSeparator;
  root->ref();
  auto* loader = new SoLoadRaw;
  root->addChild(loader);
  loader->asynchronous = asynchronous ? TRUE : FALSE;
  Timing t;
  const auto start = Clock::now();
  if (file.empty()) loader->phantomSize = phantomSize;
  else loader->fileName = file.c_str();
  SoCallbackAction action;
  action.apply(root);
  t.firstTraversal = msSince(start);
  while (loader->isLoading()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
    const auto frame = Clock::now();
    action.apply(root);
    const bool stillLoading = loader->pollLoading();
    (stillLoading ? t.longestFrame : t.publishing) = std::max(stillLoading ? t.longestFrame : t.publishing, msSince(frame));
    ++t.frames;
  }
  t.published = msSince(start);
  if (loader->status.getValue() == "FAILED")
    std::printf("  FAILED: %s\n", loader->errorMessage.getValue().getString());
  root->unref();
  return t;
}

void run(const std::string& name, const std::string& file, int phantomSize, int repeats) {
  if (!file.empty() && !std::filesystem::exists(file)) {
    std::printf("%-30s skipped (%s not found)\n", name.c_str(), file.c_str());
    return;
  }
  for (const bool async : {false, true}) {
    std::vector<double> first, longest, publishing, published;
    for (int i = 0; i < repeats; ++i) {
      const Timing t = loadOnce(file, phantomSize, async);
      first.push_back(t.firstTraversal);
      longest.push_back(t.longestFrame);
      publishing.push_back(t.publishing);
      published.push_back(t.published);
    }
    std::printf("%-30s %-13s first traversal %8.2f ms  longest frame while loading %6.2f ms  publishing poll %6.2f ms"
                "  published after %8.1f ms\n",
                name.c_str(), async ? "asynchronous" : "synchronous", median(first), median(longest), median(publishing),
                median(published));
  }
}

} // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string data = argc > 2 ? argv[2] : SHAPETF_DATA_DIR;
  ShapeTF::init();
  std::printf("bench_async_load: median of %d runs each, data from %s\n", repeats, data.c_str());
  run("siemens-j2k (DICOM JPEG 2000)", data + "/dicom/siemens-j2k", 0, repeats);
  run("ct_cropped (NIfTI gz int16)", data + "/totalseg/ct_cropped.nii.gz", 0, repeats);
  run("headsq (NRRD, 93 files)", data + "/headsq/quarter.nhdr", 0, repeats);
  run("phantom 256", "", 256, repeats);
  return 0;
}
