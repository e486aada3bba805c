// Benchmark: the 2D LUT (value x gradient magnitude, issue 16) at 4096 x 256 entries from 10
// random primitives, each with a random gradient band (so no row can be copied from the one
// before), through the plain sampler and through SoLUT2D with a field change in between (the
// path of a gradient-edge drag); and, for comparison, a converted 1D TF (full gradient range on
// every primitive, all rows copies of the first).
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/LutSampler2D.h>
#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/fields/SoMFFloat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

void sorted4(std::mt19937& rng, float e[4]) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int k = 0; k < 4; ++k) e[k] = unit(rng);
  std::sort(e, e + 4);
}

shapetf::TransferFunction2D tenPrimitives(bool bands) {
  shapetf::TransferFunction2D tf;
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 10; ++i) {
    float e[4];
    sorted4(rng, e);
    shapetf::Trapezoid2D t;
    t.value.lowerLeft = e[0];
    t.value.upperLeft = e[1];
    t.value.upperRight = e[2];
    t.value.lowerRight = e[3];
    t.value.height = unit(rng);
    t.value.colors = {{{unit(rng), 0, 0}, {0, unit(rng), 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}}};
    t.value.useGlobalColors = i % 3 == 0;
    sorted4(rng, e);
    if (bands) {
      t.gradientLowerLeft = e[0];
      t.gradientUpperLeft = e[1];
      t.gradientUpperRight = e[2];
      t.gradientLowerRight = e[3];
    }
    tf.primitives.push_back(t);
  }
  tf.globalColors.positions = {0.0f, 0.3f, 0.7f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  return tf;
}

template <class F>
void report(const char* what, int repeats, F&& f) {
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    f(r);
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%-62s median %8.2f ms   p10 %8.2f ms   p90 %8.2f ms   (%d runs)\n", what, ms[ms.size() / 2],
              ms[ms.size() / 10], ms[ms.size() * 9 / 10], repeats);
}

} // namespace

int main() {
  ShapeTF::init();
  const int repeats = 60;
  shapetf::Lut2D lut;
  const shapetf::TransferFunction2D banded = tenPrimitives(true);
  const shapetf::TransferFunction2D full = tenPrimitives(false);
  shapetf::sampleLut2D(banded, 4096, 256, lut); // warm-up, allocates
  report("sampleLut2D 4096 x 256, 10 primitives with gradient bands", repeats,
         [&](int) { shapetf::sampleLut2D(banded, 4096, 256, lut); });
  report("sampleLut2D 4096 x 256, 10 full-range primitives (1D TF)", repeats,
         [&](int) { shapetf::sampleLut2D(full, 4096, 256, lut); });

  SoTFParams2D* params = new SoTFParams2D;
  params->ref();
  params->setFromModel(banded);
  SoLUT2D* engine = new SoLUT2D;
  engine->ref();
  engine->params = params;
  SoMFFloat alpha;
  alpha.connectFrom(&engine->arrayAlpha);
  alpha.getNum();
  SoTrapezoid2D* first = params->getTrapezoid(0);
  const float base = first->gradientUpperRight.getValue();
  report("gradient field change -> connected SoLUT2D.arrayAlpha (4096x256)", repeats, [&](int r) {
    first->gradientUpperRight = base + (r % 2 ? 0.001f : 0.0f);
    if (alpha.getNum() != 4096 * 256) std::printf("unexpected size %d\n", alpha.getNum());
  });
  alpha.disconnect();
  engine->unref();
  params->unref();
  return 0;
}
