// The PCA core on 2D parameter vectors (issue 16): nine entries per primitive, heights at 9i + 4,
// outputs repaired on both axes with the gradient ramp flag, leave-one-out with a gradient error.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/PcaOutput.h>
#include <ShapeTF/core/TissuePca.h>

#include <functional>
#include <string>
#include <vector>

namespace {

// Three one-primitive 2D TFs: value trapezoid, height, gradient band [0, 0, ur, lr].
std::vector<float> primitive(float shift, float height, float ur, float lr) {
  return {0.2f + shift, 0.4f + shift, 0.25f + shift, 0.35f + shift, height, 0.0f, lr, 0.0f, ur};
}

std::string thrown(const std::function<void()>& f) {
  try {
    f();
  } catch (const shapetf::Error& e) {
    return e.what();
  }
  return {};
}

} // namespace

TEST_CASE("fitPcaModel with stride 9 finds the heights at entry 4 of each primitive", "[core][pca][tf2d]") {
  std::vector<float> data;
  for (const auto& tf : {primitive(0.0f, 0.3f, 0.2f, 0.4f), primitive(0.01f, 0.5f, 0.25f, 0.45f),
                         primitive(0.02f, 0.4f, 0.3f, 0.5f)})
    data.insert(data.end(), tf.begin(), tf.end());
  const shapetf::PcaModel m = shapetf::fitPcaModel(data, 3, 9, 0.95, 9);
  CHECK(m.stride == 9);
  CHECK(m.minHeight == Approx(0.3));
  CHECK(m.maxHeight == Approx(0.5));
  // A stride of 5 reads entries 4 and (within 9-vectors that are not multiples of 5) nothing else:
  // 9 is not a multiple of 5, so the heights stay at their defaults.
  const shapetf::PcaModel wrong = shapetf::fitPcaModel(data, 3, 9, 0.95, 5);
  CHECK(wrong.minHeight == 0.0);
  CHECK(wrong.maxHeight == 1.0);
  CHECK(thrown([&] { shapetf::fitPcaModel(data, 3, 9, 0.95, 7); }) ==
        "PCA: 7 parameters per primitive is neither 5 (a 1D TF) nor 9 (a 2D TF)");
}

TEST_CASE("2D PCA output repairs the gradient axis, keeps a gradient ramp and limits the height", "[core][pca][tf2d]") {
  std::vector<float> data;
  for (const auto& tf : {primitive(0.0f, 0.3f, 0.2f, 0.3f), primitive(0.0f, 0.5f, 0.6f, 0.7f),
                         primitive(0.0f, 0.4f, 0.4f, 0.5f)})
    data.insert(data.end(), tf.begin(), tf.end());
  const shapetf::PcaModel m = shapetf::fitPcaModel(data, 3, 9, 1.0, 9);
  REQUIRE(m.numEigenvectors >= 1);
  // Two ramp flags per primitive: one flag is refused, naming the counts.
  CHECK(thrown([&] { shapetf::pcaOutput(m, std::vector<float>(m.numEigenvectors, 0.5f), {false}); })
            .find("1 ramp flags (isSimple and gradientIsSimple of each primitive) for a 2D model of 9 parameters (2 flags "
                  "needed)") != std::string::npos);
  // Far past the stored range the gradient plateau end would pass its zero: repaired and said so.
  std::vector<double> v = {4.0 * (m.finalDataMaxs[0] - m.finalDataMins[0])};
  std::vector<std::string> adjustments;
  const std::vector<float> t = shapetf::reconstructFromCoefficients(m, v, {false, false}, &adjustments);
  REQUIRE(t.size() == 9);
  CHECK(t[4] <= 0.5f);
  CHECK(t[4] >= 0.3f);
  CHECK(t[8] <= t[6]); // gradientUpperRight <= gradientLowerRight
  CHECK(t[6] <= 1.0f);
  CHECK_FALSE(adjustments.empty());
  // A gradient ramp keeps its upper end at 1.
  const std::vector<float> ramp = shapetf::reconstructFromCoefficients(m, {0.0}, {false, true}, nullptr);
  CHECK(ramp[6] == 1.0f);
  CHECK(ramp[8] == 1.0f);
}

TEST_CASE("leaveOneOut2D reports gradient errors in gradient units and improves with components", "[core][pca][tf2d]") {
  std::vector<std::vector<float>> tfs;
  for (int i = 0; i < 6; ++i) {
    const float s = 0.01f * static_cast<float>(i);
    tfs.push_back(primitive(s, 0.3f + s, 0.2f + 2.0f * s, 0.35f + 3.0f * s));
  }
  const shapetf::LooReport r = shapetf::leaveOneOut2D(tfs, {false, false}, -1024.0, 3072.0, 0.0, 1000.0);
  REQUIRE(r.summary.size() >= 2);
  // The set lies on a line: one component reconstructs it (rounding only), the mean does not.
  CHECK(r.summary[0].maxGradientError > 10.0);
  CHECK(r.summary[1].maxGradientError < 0.01);
  CHECK(r.summary[1].maxEdgeError < 0.01);
  CHECK(shapetf::leaveOneOut(std::vector<std::vector<float>>(3, std::vector<float>(10, 0.5f)), {false, false}, 0, 1)
            .summary[0]
            .maxGradientError == 0.0);
  CHECK(thrown([&] { shapetf::leaveOneOut2D(tfs, {false}, -1024.0, 3072.0, 0.0, 1000.0); })
            .find("1 ramp flags for 9 parameters") != std::string::npos);
  CHECK(thrown([&] { shapetf::leaveOneOut2D(tfs, {false, false}, -1024.0, 3072.0, 5.0, 5.0); })
            .find("gradient range") != std::string::npos);
  // Per tissue, one tissue owning the primitive: the same errors.
  const shapetf::LooReport t = shapetf::leaveOneOutPerTissue2D(tfs, {false, false}, {"vessels"}, -1024.0, 3072.0, 0.0, 1000.0);
  REQUIRE(t.summary.size() == r.summary.size());
  CHECK(t.summary[1].maxGradientError == Approx(r.summary[1].maxGradientError).margin(1e-9));
}
