// SoVolumeSlicer as a citizen of the scene graph: SoClipPlane, opaque geometry drawn before it,
// perspective cameras, opacityUnitDistance; each against the CPU reference of the same scene.
#include <catch2/catch.hpp>

#include "CubeFixture.h"
#include "PhantomFixture.h"
#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/SbLine.h>
#include <Inventor/SbPlane.h>
#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoRotation.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>

using shapetf::test::litPixels;
using shapetf::test::SliceScene;

namespace {

constexpr int kSize = 128;

const std::shared_ptr<const shapetf::Volume>& smallPhantom() { return shapetf::test::smallPhantom(48); }

const shapetf::test::PngPairKeeper save{"citizen-", kSize, kSize, "gl.png", "reference.png"};

// Rays through the pixel centres of any camera's view volume, taken into object space by `toObject`.
shapetf::ReferenceView raysOf(const SbViewVolume& vv, const SbMatrix& toObject, int w, int h) {
  shapetf::ReferenceView view;
  view.width = w;
  view.height = h;
  view.rayThroughPixel = [vv, toObject, w, h](int x, int y) {
    SbLine line;
    vv.projectPointToLine(SbVec2f((x + 0.5f) / static_cast<float>(w), (y + 0.5f) / static_cast<float>(h)), line);
    SbVec3f p, d;
    toObject.multVecMatrix(line.getPosition(), p);
    toObject.multDirMatrix(line.getDirection(), d);
    return shapetf::Ray{{p[0], p[1], p[2]}, {d[0], d[1], d[2]}};
  };
  return view;
}

shapetf::Vec3 toVec(const SbVec3f& v) { return {v[0], v[1], v[2]}; }

std::array<float, 4> objectPlane(SbPlane world, const SbMatrix& toObject) {
  world.transform(toObject);
  const SbVec3f n = world.getNormal();
  return {{n[0], n[1], n[2], -world.getDistanceFromOrigin()}};
}

double compare(SliceScene& scene, const std::string& name, const shapetf::ReferenceOptions& options,
               const shapetf::ReferenceView* view = nullptr, const shapetf::Vec3* dir = nullptr,
               std::vector<std::uint8_t>* glOut = nullptr, std::vector<std::uint8_t>* refOut = nullptr) {
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto gl = renderer.render(scene.root);
  const auto ref = scene.reference(options, view, dir);
  const double p = shapetf::psnr(gl, ref);
  if (p < 40.0) save(name, gl, ref);
  if (glOut) *glOut = gl;
  if (refOut) *refOut = ref;
  return p;
}

} // namespace

TEST_CASE("SoClipPlane nodes above the volume clip it, one and two planes, under a transform", "[image][slicer][clip]") {
  for (auto classification : {SoVolumeSlicer::PREINTEGRATED, SoVolumeSlicer::POST}) {
    SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
    scene.setTable(shapetf::test::phantomTable(0.6f));
    scene.slicer->numSlices = 60;
    scene.slicer->classification = classification;
    // Clip planes in world space before a rotation of the volume: the node must take them into
    // the volume's object space.
    auto* first = new SoClipPlane;
    first->plane.setValue(SbPlane(SbVec3f(1, 0.3f, 0), 5.0f));
    first->ref(); // it is taken out of the graph and put back
    auto* second = new SoClipPlane;
    second->plane.setValue(SbPlane(SbVec3f(0, -0.2f, -1), 12.0f)); // cuts through the CTA coverage (which ends 5 mm above the centre)
    auto* rotation = new SoRotation;
    rotation->rotation.setValue(SbVec3f(0, 0, 1), 0.4f);
    const int at = scene.root->findChild(scene.source);
    scene.root->insertChild(rotation, at);
    scene.root->insertChild(first, at);
    SbMatrix toObject;
    toObject.setRotate(rotation->rotation.getValue().inverse());
    const SbVec3f d = scene.camera->getViewVolume(1.0f).getProjectionDirection();
    SbVec3f od;
    toObject.multDirMatrix(d, od);
    const shapetf::Vec3 dir = toVec(od);
    const auto view = raysOf(scene.camera->getViewVolume(1.0f), toObject, kSize, kSize);

    shapetf::ReferenceOptions none;
    std::vector<std::uint8_t> unclippedRef;
    scene.root->removeChild(first);
    CHECK(compare(scene, "unclipped", none, &view, &dir, nullptr, &unclippedRef) >= 40.0);

    scene.root->insertChild(first, at);
    shapetf::ReferenceOptions one;
    one.clipPlanes.push_back(objectPlane(first->plane.getValue(), toObject));
    std::vector<std::uint8_t> oneRef;
    const double p1 = compare(scene, "one-plane", one, &view, &dir, nullptr, &oneRef);
    INFO("one plane: PSNR " << p1 << " dB");
    CHECK(p1 >= 40.0);
    // The plane changes a good part of the image.
    CHECK(shapetf::psnr(oneRef, unclippedRef) < 25.0);

    scene.root->insertChild(second, at);
    shapetf::ReferenceOptions two = one;
    two.clipPlanes.push_back(objectPlane(second->plane.getValue(), toObject));
    std::vector<std::uint8_t> twoRef;
    const double p2 = compare(scene, "two-planes", two, &view, &dir, nullptr, &twoRef);
    INFO("two planes: PSNR " << p2 << " dB");
    CHECK(p2 >= 40.0);
    CHECK(shapetf::psnr(twoRef, oneRef) < 25.0);
    CHECK(litPixels(twoRef) < litPixels(oneRef));
    // An SoClipPlane turned off clips nothing.
    first->on = FALSE;
    second->on = FALSE;
    CHECK(compare(scene, "off", none, &view, &dir) >= 40.0);
    first->unref();
  }
}

TEST_CASE("an opaque cube drawn before the volume hides it and is hidden by it", "[image][slicer][depth]") {
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable(0.6f));
  scene.slicer->numSlices = 60;
  // A flat green cube through the middle of the volume, offset towards one side.
  const shapetf::test::CubeFixture cube{{10.0f, -5.0f, 15.0f}, 60.0f};
  SoSeparator* cubeGroup = cube.makeNode();
  scene.root->insertChild(cubeGroup, 1);

  // The cube alone (the frame the volume is composited over) and its entry distance per ray.
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto background = shapetf::test::CubeFixture::renderAlone(renderer, scene.camera, cubeGroup);
  shapetf::ReferenceOptions options;
  options.backgroundImage = &background;
  options.depthLimit = cube.entryDistance(ShapeTF::referenceView(*scene.camera, kSize, kSize));
  REQUIRE(shapetf::test::CubeFixture::cubePixels(background) > kSize * kSize / 10);

  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    scene.slicer->textureMode = path;
    std::vector<std::uint8_t> gl, ref;
    const double p = compare(scene, path == SoVolumeSlicer::TEXTURE_3D ? "cube-3d" : "cube-2d", options, nullptr, nullptr, &gl, &ref);
    INFO("cube: PSNR " << p << " dB");
    CHECK(p >= 38.0);
    // Both effects are present: some cube pixels are covered by the volume in front, and the
    // volume behind the cube is hidden (the image is not the volume simply drawn over the cube).
    shapetf::ReferenceOptions noDepth = options;
    noDepth.depthLimit = nullptr;
    const auto over = scene.reference(noDepth, nullptr, nullptr);
    CHECK(shapetf::psnr(gl, over) < p - 10.0);
    CHECK(shapetf::test::CubeFixture::coveredPixels(gl, background) > 50);
  }
}

TEST_CASE("a perspective camera: opacity correction with each ray's own sample distance", "[image][slicer][perspective]") {
  for (auto path : {SoVolumeSlicer::TEXTURE_3D, SoVolumeSlicer::TEXTURE_2D}) {
    for (auto classification : {SoVolumeSlicer::PREINTEGRATED, SoVolumeSlicer::POST}) {
      SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
      scene.setTable(shapetf::test::phantomTable(0.6f));
      scene.slicer->numSlices = 60;
      scene.slicer->textureMode = path;
      scene.slicer->classification = classification;
      // A wide-angle camera close to the volume: rays at the edges cross the slices at up to about
      // 30 degrees, so their sample distance is up to 15% longer than on the axis.
      auto* camera = new SoPerspectiveCamera;
      camera->position.setValue(-140.0f, -195.0f, 115.0f);
      camera->pointAt(SbVec3f(0, 0, 0), SbVec3f(0, 0, 1));
      camera->heightAngle = 1.2f;
      camera->nearDistance = 50.0f;
      camera->farDistance = 800.0f;
      scene.root->replaceChild(scene.camera, camera);
      scene.camera = nullptr; // gone with the replacement
      const SbViewVolume vv = camera->getViewVolume(1.0f);
      const auto view = raysOf(vv, SbMatrix::identity(), kSize, kSize);
      const shapetf::Vec3 dir = toVec(vv.getProjectionDirection());
      std::vector<std::uint8_t> gl, ref;
      const double p = compare(scene, "perspective", {}, &view, &dir, &gl, &ref);
      INFO((path == SoVolumeSlicer::TEXTURE_3D ? "3D " : "2D ") << (classification == SoVolumeSlicer::POST ? "post" : "pre")
                                                               << ": perspective PSNR " << p << " dB");
      // The axis's slice distance for every ray (orthographic correction) gives 43-45 dB on the
      // 3D path and about 30 dB on the 2D path here.
      CHECK(p >= 55.0);
      CHECK(litPixels(ref) > kSize * kSize / 10);
    }
  }
}

TEST_CASE("opacityUnitDistance sets the thickness a LUT alpha stands for", "[image][slicer][opacity]") {
  shapetf::test::CoinMessages messages;
  SliceScene scene(smallPhantom(), 30.0f, 20.0f, kSize, kSize);
  scene.setTable(shapetf::test::phantomTable(0.3f));
  scene.slicer->numSlices = 60;
  ShapeTF::OffscreenImageRenderer renderer(kSize, kSize);
  const auto voxel = renderer.render(scene.root);
  const float spacing = scene.volume->spacing[0];
  // 0 means the smallest spacing: setting it explicitly renders the same bytes.
  scene.slicer->opacityUnitDistance = spacing;
  CHECK(renderer.render(scene.root) == voxel);
  // Four voxels per unit: the same TF is more transparent, and matches the reference.
  scene.slicer->opacityUnitDistance = 4.0f * spacing;
  for (auto classification : {SoVolumeSlicer::PREINTEGRATED, SoVolumeSlicer::POST}) {
    scene.slicer->classification = classification;
    std::vector<std::uint8_t> gl;
    CHECK(compare(scene, "unit-distance", {}, nullptr, nullptr, &gl) >= 40.0);
    CHECK(shapetf::psnr(gl, voxel) < 30.0);
  }
  scene.slicer->opacityUnitDistance = -2.0f;
  scene.slicer->classification = SoVolumeSlicer::PREINTEGRATED;
  CHECK(renderer.render(scene.root) == voxel);
  CHECK(messages.contains("opacityUnitDistance -2"));
}
