// Benchmark: a 4096-entry LUT from 10 trapezoids (target: under 50 microseconds), through the
// plain sampler and through SoLUT1D with a field change in between (the editor's drag path).
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/fields/SoMFFloat.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

shapetf::TransferFunction tenTrapezoids() {
  shapetf::TransferFunction tf;
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < 10; ++i) {
    float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
    std::sort(e, e + 4);
    shapetf::Trapezoid t;
    t.lowerLeft = e[0];
    t.upperLeft = e[1];
    t.upperRight = e[2];
    t.lowerRight = e[3];
    t.height = unit(rng);
    t.colors = {{{unit(rng), 0, 0}, {0, unit(rng), 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}}};
    t.useGlobalColors = i % 3 == 0;
    tf.trapezoids.push_back(t);
  }
  tf.globalColors.positions = {0.0f, 0.3f, 0.7f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}};
  return tf;
}

template <class F>
void report(const char* what, int repeats, F&& f) {
  std::vector<double> micros;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    f(r);
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(micros.begin(), micros.end());
  std::printf("%-58s median %8.2f us   p10 %8.2f us   p90 %8.2f us   (%d runs)\n", what, micros[micros.size() / 2],
              micros[micros.size() / 10], micros[micros.size() * 9 / 10], repeats);
}

} // namespace

int main() {
  ShapeTF::init();
  const shapetf::TransferFunction tf = tenTrapezoids();
  shapetf::Lut lut;
  shapetf::sampleLut(tf, 4096, lut);
  report("sampleLut: 4096 entries, 10 trapezoids", 2000, [&](int) { shapetf::sampleLut(tf, 4096, lut); });

  SoTFParams1D* params = new SoTFParams1D;
  params->ref();
  params->setFromModel(tf);
  SoLUT1D* engine = new SoLUT1D;
  engine->ref();
  engine->params = params;
  SoMFFloat alpha;
  alpha.connectFrom(&engine->arrayAlpha);
  report("SoLUT1D: trapezoid field change -> connected arrayAlpha", 2000, [&](int r) {
    params->getTrapezoid(r % 10)->height = 0.2f + 0.0001f * (r % 100);
    (void)alpha[0];
  });
  alpha.disconnect();
  engine->unref();
  params->unref();
  return 0;
}
