// The global colourbar and the parameter vector of a transfer function.
#include <catch2/catch.hpp>

#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TransferFunction.h>

#include <limits>

using shapetf::ColorBar;
using shapetf::Rgb;

TEST_CASE("colourbar: black when empty, constant beyond the ends, linear between", "[core][colorbar]") {
  CHECK(shapetf::colorAt(ColorBar{}, 0.5f) == Rgb{});
  ColorBar bar;
  bar.positions = {0.2f, 0.6f};
  bar.colors = {{1, 0, 0}, {0, 0, 1}};
  CHECK(shapetf::colorAt(bar, 0.0f) == Rgb{1, 0, 0});
  CHECK(shapetf::colorAt(bar, 1.0f) == Rgb{0, 0, 1});
  const Rgb mid = shapetf::colorAt(bar, 0.4f);
  CHECK(mid.r == Approx(0.5f));
  CHECK(mid.b == Approx(0.5f));
  ColorBar single;
  single.positions = {0.5f};
  single.colors = {{0, 1, 0}};
  CHECK(shapetf::colorAt(single, 0.0f) == Rgb{0, 1, 0});
  CHECK(shapetf::colorAt(single, 1.0f) == Rgb{0, 1, 0});
}

TEST_CASE("colourbar: equal positions make a step", "[core][colorbar]") {
  ColorBar bar;
  bar.positions = {0.0f, 0.5f, 0.5f, 1.0f};
  bar.colors = {{0, 0, 0}, {0, 0, 0}, {1, 1, 1}, {1, 1, 1}};
  CHECK(shapetf::colorAt(bar, 0.49f) == Rgb{});
  CHECK(shapetf::colorAt(bar, 0.5f) == Rgb{1, 1, 1});
}

TEST_CASE("colourbar problems are named and repaired", "[core][colorbar]") {
  ColorBar bar;
  bar.positions = {0.8f, 0.2f, std::numeric_limits<float>::quiet_NaN(), 1.5f};
  bar.colors = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const auto problems = shapetf::checkColorBar(bar);
  REQUIRE(problems.size() == 4);
  CHECK(problems[0].find("3 colours but 4 positions") != std::string::npos);
  CHECK(problems[1].find("position 1 (0.2) is below position 0") != std::string::npos);
  const ColorBar fixed = shapetf::repairColorBar(bar);
  REQUIRE(fixed.positions == std::vector<float>{0.2f, 0.8f});
  CHECK(fixed.colors[0] == Rgb{0, 1, 0});
  CHECK(shapetf::checkColorBar(fixed).empty());
}

TEST_CASE("parameter vector: five numbers a trapezoid in the thesis's order", "[core][params]") {
  shapetf::TransferFunction tf;
  shapetf::Trapezoid a;
  a.lowerLeft = 0.4662f;
  a.lowerRight = 1.0f;
  a.upperLeft = 0.5451f;
  a.upperRight = 1.0f;
  a.height = 1.0f;
  tf.trapezoids = {a, shapetf::Trapezoid{}};
  const auto v = shapetf::parameterVector(tf);
  REQUIRE(v.size() == 10);
  CHECK(v[0] == 0.4662f);
  CHECK(v[1] == 1.0f);
  CHECK(v[2] == 0.5451f);
  CHECK(v[5] == 0.25f);
  CHECK(v[6] == 0.75f);
  CHECK(v[7] == 0.375f);

  std::vector<float> w = v;
  w[9] = 0.5f;
  shapetf::setParameterVector(tf, w);
  CHECK(tf.trapezoids[1].height == 0.5f);
  CHECK(shapetf::parameterVector(tf) == w);
}

TEST_CASE("parameter vector of the wrong length or with NaN is refused, nothing changed", "[core][params]") {
  shapetf::TransferFunction tf;
  tf.trapezoids.resize(2);
  const auto before = shapetf::parameterVector(tf);
  CHECK_THROWS_WITH(shapetf::setParameterVector(tf, std::vector<float>(9, 0.5f)),
                    Catch::Contains("has 9 entries") && Catch::Contains("needs 10"));
  std::vector<float> withNan(10, 0.5f);
  withNan[3] = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_WITH(shapetf::setParameterVector(tf, withNan), Catch::Contains("entry 3"));
  CHECK(shapetf::parameterVector(tf) == before);
}
