// ShapeTF::OffscreenImageRenderer's size limits and its buffer: SbViewportRegion holds sizes in
// shorts, so a side above 32767 used to wrap (70000 x 16 rendered 4464 x 16, and render() then
// copied 70000 * 16 * 3 bytes out of that buffer: a heap over-read under ASan; 40000 wrapped to a
// negative width and threw std::bad_alloc). It is refused now, naming the size.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstddef>
#include <cstdint>
#include <vector>

using Catch::Matchers::Contains;

TEST_CASE("offscreen: OffscreenImageRenderer refuses a side outside 1 .. 32767, naming the size",
          "[image][offscreen]") {
  REQUIRE(ShapeTF::kMaxOffscreenImageSide == 32767);
  REQUIRE_THROWS_AS(ShapeTF::OffscreenImageRenderer(40000, 16), shapetf::Error);
  REQUIRE_THROWS_WITH(ShapeTF::OffscreenImageRenderer(40000, 16),
                      Contains("40000 x 16") && Contains("outside 1 x 1 .. 32767 x 32767"));
  REQUIRE_THROWS_WITH(ShapeTF::OffscreenImageRenderer(70000, 16), Contains("70000 x 16"));
  REQUIRE_THROWS_WITH(ShapeTF::OffscreenImageRenderer(16, 32768), Contains("16 x 32768"));
  REQUIRE_THROWS_WITH(ShapeTF::OffscreenImageRenderer(0, 16), Contains("0 x 16"));
  REQUIRE_THROWS_WITH(ShapeTF::OffscreenImageRenderer(16, -1), Contains("16 x -1"));
}

TEST_CASE("offscreen: OffscreenImageRenderer returns width x height RGB pixels of the background",
          "[image][offscreen]") {
  // An odd, non-square size: rows are not padded and width and height are not swapped.
  ShapeTF::OffscreenImageRenderer renderer(37, 19);
  REQUIRE(renderer.width() == 37);
  REQUIRE(renderer.height() == 19);
  renderer.setBackground(1.0f, 0.0f, 1.0f);
  SoSeparator* root = new SoSeparator;
  root->ref();
  const std::vector<std::uint8_t> pixels = renderer.render(root);
  root->unref();
  REQUIRE(pixels.size() == std::size_t(37) * 19 * 3);
  int magenta = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 3)
    if (pixels[i] == 255 && pixels[i + 1] == 0 && pixels[i + 2] == 255) ++magenta;
  CHECK(magenta == 37 * 19);
  REQUIRE_THROWS_AS(renderer.render(nullptr), shapetf::Error);
}
