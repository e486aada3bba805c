// SoVolumeSlicer and SoVolumeRaycaster as Coin shapes (SoTFVolumeShape): SoRayPickAction through
// the HU phantom with an SoTFVolumeDetail, SoCallbackAction's box triangles, the bounding box;
// under a transform and a patient orientation. No GL needed.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/core/VolumePick.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFVolumeDetail.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoPickedPoint.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoGetPrimitiveCountAction.h>
#include <Inventor/actions/SoRayPickAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoClipPlane.h>
#include <Inventor/nodes/SoPickStyle.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTransform.h>

#include <cmath>
#include <functional>
#include <memory>

namespace {

void setVolume(void* data, SoAction* action) {
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(),
                             *static_cast<std::shared_ptr<const shapetf::Volume>*>(data), 1);
}

// Bone (>= 900 HU) white with `boneAlpha`, everything else transparent.
void setBoneTable(SoLut* lut, float boneAlpha) {
  lut->arrayColor.setNum(4096);
  lut->arrayAlpha.setNum(4096);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int i = 0; i < 4096; ++i) {
    const bool bone = i >= 1024 + 900;
    c[i].setValue(bone ? 0.9f : 0.1f, bone ? 0.8f : 0.1f, bone ? 0.7f : 0.1f);
    a[i] = bone ? boneAlpha : 0.0f;
  }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
  lut->dataRange.setValue(-1024.0f, 3072.0f);
  lut->bitsUsed = 12;
}

struct Scene {
  explicit Scene(std::shared_ptr<const shapetf::Volume> v, SoTFVolumeShape* shape) : volume(std::move(v)), node(shape) {
    root = new SoSeparator;
    root->ref();
    transform = new SoTransform;
    transform->translation.setValue(5.0f, -3.0f, 2.0f);
    transform->rotation.setValue(SbVec3f(0, 0, 1), 0.3f);
    root->addChild(transform);
    auto* source = new SoCallback;
    source->setCallback(setVolume, &volume);
    root->addChild(source);
    lut = new SoLut;
    setBoneTable(lut, 1.0f);
    root->addChild(lut);
    root->addChild(node);
  }
  ~Scene() { root->unref(); }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  // The unturned box frame of core/VolumePick.h from world space.
  SbMatrix worldToBox() const {
    SbMatrix model;
    model.setTransform(transform->translation.getValue(), transform->rotation.getValue(), SbVec3f(1, 1, 1));
    const shapetf::Matrix4 o = shapetf::volumeOrientationMatrix(*volume);
    const SbMatrix orient(o[0][0], o[0][1], o[0][2], o[0][3], o[1][0], o[1][1], o[1][2], o[1][3], o[2][0], o[2][1], o[2][2],
                          o[2][3], o[3][0], o[3][1], o[3][2], o[3][3]);
    return (orient * model).inverse();
  }

  const SoPickedPoint* pick(SoRayPickAction& action, const SbVec3f& start, const SbVec3f& dir) {
    action.setRay(start, dir);
    action.apply(root);
    return action.getPickedPoint();
  }

  std::shared_ptr<const shapetf::Volume> volume;
  SoSeparator* root = nullptr;
  SoTransform* transform = nullptr;
  SoLut* lut = nullptr;
  SoTFVolumeShape* node = nullptr;
};

std::shared_ptr<const shapetf::Volume> phantom(bool turned) {
  auto v = std::make_shared<shapetf::Volume>(shapetf::makeHeadPhantom(32));
  // i along -y, j along +x (a rotation about z), origin 10 20 30 mm.
  if (turned) shapetf::setVolumeOrientation(*v, {{{{0, -1, 0}}, {{1, 0, 0}}, {{0, 0, 1}}}}, {10, 20, 30}, "test");
  return v;
}

// Each node is referenced for the whole body: scenes built around it in turn do not free it.
void forEachNode(const std::function<void(SoTFVolumeShape*, const char*)>& body) {
  SoTFVolumeShape* nodes[] = {new SoVolumeSlicer, new SoVolumeRaycaster};
  for (SoTFVolumeShape* node : nodes) {
    node->ref();
    body(node, node->getTypeId().getName().getString());
    node->unref();
  }
}

} // namespace

TEST_CASE("both volume nodes are SoShapes with a pickThreshold field", "[shape]") {
  forEachNode([](SoTFVolumeShape* node, const char* name) {
    INFO(name);
    CHECK(node->isOfType(SoShape::getClassTypeId()));
    CHECK(node->isOfType(SoTFVolumeShape::getClassTypeId()));
    CHECK(node->pickThreshold.getValue() == 0.1f);
    CHECK(SoType::fromName("SoTFVolumeDetail").isDerivedFrom(SoDetail::getClassTypeId()));
  });
}

TEST_CASE("SoRayPickAction through the phantom gives the first voxel above the threshold with its HU", "[shape][pick]") {
  forEachNode([](SoTFVolumeShape* node, const char* name) {
    for (bool turned : {false, true}) {
      Scene scene(phantom(turned), node);
      INFO(name << (turned ? ", turned patient orientation" : ", identity orientation"));
      SoRayPickAction action(SbViewportRegion(100, 100));
      // Through the face, slightly oblique, in world space.
      SbVec3f dir(0.12f, 1.0f, 0.05f);
      dir.normalize();
      const SbVec3f start(-10.0f, -300.0f, -25.0f);
      const SoPickedPoint* picked = scene.pick(action, start, dir);
      REQUIRE(picked);
      REQUIRE(picked->getDetail());
      REQUIRE(picked->getDetail()->isOfType(SoTFVolumeDetail::getClassTypeId()));
      const auto* detail = static_cast<const SoTFVolumeDetail*>(picked->getDetail());

      // The same ray in the box frame, through the plain C++ pick.
      const SbMatrix toBox = scene.worldToBox();
      SbVec3f o, d;
      toBox.multVecMatrix(start, o);
      toBox.multDirMatrix(dir, d);
      const auto hit = shapetf::pickVolume(*scene.volume, *scene.lut->getTable(), {o[0], o[1], o[2]}, {d[0], d[1], d[2]});
      REQUIRE(hit);
      const SbVec3i32 voxel = detail->getVoxel();
      CHECK(voxel[0] == hit->voxel[0]);
      CHECK(voxel[1] == hit->voxel[1]);
      CHECK(voxel[2] == hit->voxel[2]);
      CHECK(detail->getValue() == Approx(hit->value));
      CHECK(detail->getValue() >= 900.0f);
      CHECK(detail->getVoxelValue() == scene.volume->valueAt(voxel[0], voxel[1], voxel[2]));
      CHECK(std::string(detail->getUnit()) == "HU");
      CHECK(detail->getRgba()[0] == Approx(0.9f));
      CHECK(detail->getRgba()[3] == Approx(1.0f));
      CHECK(detail->getPatientPosition()[0] == Approx(hit->patientPosition.x));
      CHECK(detail->getPatientPosition()[1] == Approx(hit->patientPosition.y));
      // The world point is the box-frame hit taken back to world space.
      SbVec3f world;
      toBox.inverse().multVecMatrix(SbVec3f(hit->position.x, hit->position.y, hit->position.z), world);
      CHECK((picked->getPoint() - world).length() < 1e-3f);
      CHECK(picked->getNormal().dot(dir) < -0.99f);
      // The frontal bone is in front of the head's centre along the ray.
      CHECK((picked->getPoint() - start).dot(dir) < (SbVec3f(5, -3, 2) - start).dot(dir));
    }
  });
}

TEST_CASE("a volume pick misses with a transparent TF or a threshold above the TF, and respects clip planes", "[shape][pick]") {
  forEachNode([](SoTFVolumeShape* node, const char* name) {
    INFO(name);
    Scene scene(phantom(false), node);
    SoRayPickAction action(SbViewportRegion(100, 100));
    const SbVec3f start(5.0f, -300.0f, -20.0f), dir(0, 1, 0);
    const SoPickedPoint* front = scene.pick(action, start, dir);
    REQUIRE(front);
    const float frontY = front->getPoint()[1];

    // Clip away everything in front of y = frontY + 40 (world space, above the transform).
    auto* clip = new SoClipPlane;
    clip->plane.setValue(SbPlane(SbVec3f(0, 1, 0), frontY + 40.0f));
    scene.root->insertChild(clip, 0);
    const SoPickedPoint* behind = scene.pick(action, start, dir);
    REQUIRE(behind);
    CHECK(behind->getPoint()[1] >= frontY + 40.0f);
    CHECK(static_cast<const SoTFVolumeDetail*>(behind->getDetail())->getValue() >= 900.0f);
    scene.root->removeChild(clip);

    setBoneTable(scene.lut, 0.6f);
    scene.node->pickThreshold = 0.7f;
    CHECK_FALSE(scene.pick(action, start, dir));
    scene.node->pickThreshold = 0.5f;
    CHECK(scene.pick(action, start, dir));
    setBoneTable(scene.lut, 0.0f);
    CHECK_FALSE(scene.pick(action, start, dir));
    // Off the box.
    setBoneTable(scene.lut, 1.0f);
    CHECK_FALSE(scene.pick(action, SbVec3f(400.0f, -300.0f, 0.0f), dir));
    // SoPickStyle BOUNDING_BOX picks the box itself, UNPICKABLE nothing.
    auto* style = new SoPickStyle;
    style->style = SoPickStyle::BOUNDING_BOX;
    scene.root->insertChild(style, 0);
    const SoPickedPoint* boxHit = scene.pick(action, start, dir);
    REQUIRE(boxHit);
    CHECK(boxHit->getPoint()[1] < frontY - 5.0f);
    style->style = SoPickStyle::UNPICKABLE;
    CHECK_FALSE(scene.pick(action, start, dir));
    scene.root->removeChild(style);

    shapetf::test::CoinMessages messages;
    scene.node->pickThreshold = 1.5f;
    // Clamped to 1 with one warning (not one per pick): bone alpha 1 still passes.
    CHECK(scene.pick(action, start, dir));
    CHECK(scene.pick(action, start, dir));
    CHECK(messages.count("pickThreshold 1.5 is outside [0, 1]; using 1") == 1);
  });
}

namespace {

struct Triangles {
  std::vector<SbVec3f> points;
  std::vector<SbVec3f> normals;
};

void collectTriangle(void* data, SoCallbackAction*, const SoPrimitiveVertex* a, const SoPrimitiveVertex* b,
                     const SoPrimitiveVertex* c) {
  auto* t = static_cast<Triangles*>(data);
  for (const SoPrimitiveVertex* v : {a, b, c}) {
    t->points.push_back(v->getPoint());
    t->normals.push_back(v->getNormal());
  }
}

} // namespace

TEST_CASE("SoCallbackAction sees the oriented box's 12 triangles, SoGetBoundingBoxAction the box", "[shape]") {
  auto v = std::make_shared<shapetf::Volume>();
  v->dims = {{8, 6, 4}};
  v->spacing = {{1.0f, 1.5f, 4.0f}};
  v->voxels.assign(v->voxelCount(), 100);
  shapetf::setVolumeOrientation(*v, {{{{0, -1, 0}}, {{1, 0, 0}}, {{0, 0, 1}}}}, {0, 0, 0}, "test");
  const std::shared_ptr<const shapetf::Volume> volume = v;
  // Extents 8, 9, 16 mm along i, j, k; turned: 9 along x, 8 along y.
  const SbVec3f half(4.5f, 4.0f, 8.0f);
  forEachNode([&](SoTFVolumeShape* node, const char* name) {
    INFO(name);
    Scene scene(volume, node);
    scene.root->removeChild(scene.transform);
    SoCallbackAction callbacks;
    Triangles triangles;
    callbacks.addTriangleCallback(SoShape::getClassTypeId(), collectTriangle, &triangles);
    callbacks.apply(scene.root);
    REQUIRE(triangles.points.size() == 36);
    double area = 0.0;
    for (std::size_t t = 0; t < 36; t += 3) {
      const SbVec3f& p0 = triangles.points[t];
      const SbVec3f& p1 = triangles.points[t + 1];
      const SbVec3f& p2 = triangles.points[t + 2];
      for (const SbVec3f& p : {p0, p1, p2})
        for (int a = 0; a < 3; ++a) CHECK(std::fabs(p[a]) == Approx(half[a]));
      const SbVec3f turn = (p1 - p0).cross(p2 - p0);
      area += 0.5 * turn.length();
      const SbVec3f centre = (p0 + p1 + p2) / 3.0f;
      CHECK(turn.dot(triangles.normals[t]) > 0.0f);  // counter-clockwise seen from outside
      CHECK(centre.dot(triangles.normals[t]) > 0.0f); // the normal points outwards
    }
    CHECK(area == Approx(2.0 * (9.0 * 8.0 + 9.0 * 16.0 + 8.0 * 16.0)));

    SoGetPrimitiveCountAction count;
    count.apply(scene.root);
    CHECK(count.getTriangleCount() == 12);

    SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
    bbox.apply(scene.root);
    const SbBox3f box = bbox.getBoundingBox();
    for (int a = 0; a < 3; ++a) {
      CHECK(box.getMin()[a] == Approx(-half[a]));
      CHECK(box.getMax()[a] == Approx(half[a]));
    }
    CHECK(bbox.getCenter().length() == Approx(0.0f).margin(1e-6));
  });
}
