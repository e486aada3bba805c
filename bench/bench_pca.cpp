// bench_pca: training the PCA model on 10,000 TFs of 50 parameters, and one slider move through
// SoPCA -> SoTFParams1D -> SoLUT1D to a finished 4096-entry LUT (target: under 1 ms).
//   usage: bench_pca [numTFs]   (default 10000)
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoMaterial.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// Ten trapezoids side by side; three latent factors (shift, width, opacity) plus noise, so that
// the set has a few dominant components like expert TFs of one clinical question.
std::vector<float> makeTFs(int n, int trapezoids) {
  std::mt19937 rng(20261214);
  std::normal_distribution<double> factor(0.0, 1.0);
  std::uniform_real_distribution<double> noise(-0.002, 0.002);
  std::vector<float> out;
  out.reserve(static_cast<size_t>(n) * trapezoids * 5);
  for (int j = 0; j < n; ++j) {
    const double shift = 0.01 * factor(rng), width = 0.004 * factor(rng), opacity = 0.1 * factor(rng);
    for (int k = 0; k < trapezoids; ++k) {
      const double c = 0.05 + 0.09 * k + shift;
      const double w = 0.03 + width;
      out.push_back(static_cast<float>(c - w + noise(rng)));              // lowerLeft
      out.push_back(static_cast<float>(c + w + noise(rng)));              // lowerRight
      out.push_back(static_cast<float>(c - 0.4 * w + noise(rng)));        // upperLeft
      out.push_back(static_cast<float>(c + 0.4 * w + noise(rng)));        // upperRight
      out.push_back(static_cast<float>(std::clamp(0.5 + opacity + noise(rng), 0.05, 1.0))); // height
    }
  }
  return out;
}

struct Stats {
  double median, p95, max;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[v.size() * 95 / 100], v.back()};
}

} // namespace

int main(int argc, char** argv) {
  ShapeTF::init();
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int trapezoids = 10, p = 5 * trapezoids;
  const std::vector<float> data = makeTFs(n, trapezoids);
  std::printf("bench_pca: %d TFs of %d parameters\n", n, p);

  std::vector<double> fit, fitCpu;
  shapetf::PcaModel model;
  for (int r = 0; r < 5; ++r) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    model = shapetf::fitPcaModel(data, n, p, 0.95);
    fitCpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    fit.push_back(ms(Clock::now() - t0));
  }
  const Stats f = stats(fit);
  std::printf("core fitPcaModel: wall median %.2f ms, max %.2f ms, CPU median %.2f ms (5 runs); %s\n", f.median,
              f.max, stats(fitCpu).median, model.status.c_str());

  // The node: a template description, the stored set put into its fields, one refit.
  SoTFParams1D* params = new SoTFParams1D;
  params->ref();
  shapetf::TransferFunction tf;
  tf.trapezoids.resize(trapezoids);
  shapetf::setParameterVector(tf, std::vector<float>(data.begin(), data.begin() + p));
  params->setFromModel(tf);
  SoPCA* pca = new SoPCA;
  pca->ref();
  pca->params.setValue(params);
  std::vector<SbString> names;
  for (int j = 0; j < n; ++j) names.emplace_back(("TF " + std::to_string(j + 1)).c_str());
  const auto t0 = Clock::now();
  pca->data.setValues(0, static_cast<int>(data.size()), data.data());
  pca->tfNames.setValues(0, n, names.data());
  pca->numParamsPerTF.setValue(p);
  pca->numTFs.setValue(n);
  const double nodeFit = ms(Clock::now() - t0);
  std::printf("SoPCA refit from its fields: %.2f ms; %s\n", nodeFit, pca->status.getValue().getString());

  SoLUT1D* lut = new SoLUT1D;
  lut->ref();
  lut->params.setValue(params);
  lut->bitsUsed.setValue(12);
  // A field connected to the engine's output: reading it is what a renderer does.
  SoMaterial* sink = new SoMaterial;
  sink->ref();
  sink->transparency.connectFrom(&lut->arrayAlpha);
  (void)sink->transparency.getValues(0);

  const int k = pca->numEigenvectors.getValue();
  const int moves = 2000;
  std::vector<double> move, outputOnly;
  std::vector<float> sliders(k, 0.5f);
  std::vector<bool> ramps(trapezoids, false);
  float checksum = 0.0f;
  for (int i = 0; i < moves; ++i) {
    sliders[0] = static_cast<float>((i % 100) / 99.0);
    const auto a = Clock::now();
    pca->sliders.set1Value(0, sliders[0]);
    const float* alpha = sink->transparency.getValues(0);
    checksum += alpha[1000] + sink->transparency.getNum();
    move.push_back(ms(Clock::now() - a));
    const auto b = Clock::now();
    const auto out = shapetf::pcaOutput(pca->getModel(), sliders, ramps);
    checksum += out.parameters[0];
    outputOnly.push_back(ms(Clock::now() - b));
  }
  if (sink->transparency.getNum() != 4096) {
    std::printf("bench_pca: the LUT has %d entries, expected 4096\n", sink->transparency.getNum());
    return 1;
  }
  // The timed path really produced the LUT of the TF now in the description.
  shapetf::Lut expect;
  shapetf::sampleLut(params->toModel(), 4096, expect);
  const float* alpha = sink->transparency.getValues(0);
  for (int i = 0; i < 4096; ++i) {
    if (alpha[i] != expect.alpha[i]) {
      std::printf("bench_pca: LUT entry %d is %g, the description gives %g\n", i, alpha[i], expect.alpha[i]);
      return 1;
    }
  }
  const Stats m = stats(move);
  const Stats o = stats(outputOnly);
  std::printf("slider move -> finished 4096-entry LUT (%d moves, k = %d): median %.3f ms, p95 %.3f ms, max %.3f ms\n",
              moves, k, m.median, m.p95, m.max);
  std::printf("  of which the output TF alone (pcaOutput): median %.4f ms\n", o.median);
  std::printf("(checksum %g)\n", checksum);
  sink->unref();
  lut->unref();
  pca->unref();
  params->unref();
  return 0;
}
