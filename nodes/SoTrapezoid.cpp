#include <ShapeTF/nodes/SoTrapezoid.h>

SO_NODE_SOURCE(SoTrapezoid);

namespace {
template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}
} // namespace

void SoTrapezoid::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_NODE_INIT_CLASS(SoTrapezoid, SoNode, "Node");
}

SoTrapezoid::SoTrapezoid() {
  SO_NODE_CONSTRUCTOR(SoTrapezoid);
  const shapetf::Trapezoid d;
  SO_NODE_ADD_FIELD(lowerLeft, (d.lowerLeft));
  SO_NODE_ADD_FIELD(lowerRight, (d.lowerRight));
  SO_NODE_ADD_FIELD(upperLeft, (d.upperLeft));
  SO_NODE_ADD_FIELD(upperRight, (d.upperRight));
  SO_NODE_ADD_FIELD(height, (d.height));
  SO_NODE_ADD_FIELD(isSimple, (d.isSimple ? TRUE : FALSE));
  SO_NODE_ADD_FIELD(active, (d.active ? TRUE : FALSE));
  SO_NODE_ADD_FIELD(colors, (SbColor(1, 1, 1)));
  SO_NODE_ADD_FIELD(useGlobalColors, (d.useGlobalColors ? TRUE : FALSE));
  SO_NODE_ADD_FIELD(tissue, (""));
  colors.setNum(shapetf::Trapezoid::kColorCount);
  for (int i = 0; i < shapetf::Trapezoid::kColorCount; ++i) colors.set1Value(i, SbColor(1, 1, 1));
  colors.setDefault(TRUE);
}

SoTrapezoid::~SoTrapezoid() = default;

shapetf::Trapezoid SoTrapezoid::toModel() const {
  shapetf::Trapezoid t;
  t.lowerLeft = lowerLeft.getValue();
  t.lowerRight = lowerRight.getValue();
  t.upperLeft = upperLeft.getValue();
  t.upperRight = upperRight.getValue();
  t.height = height.getValue();
  t.isSimple = isSimple.getValue() != FALSE;
  t.active = active.getValue() != FALSE;
  t.useGlobalColors = useGlobalColors.getValue() != FALSE;
  t.tissue = tissue.getValue().getString();
  const int n = colors.getNum();
  for (int i = 0; i < shapetf::Trapezoid::kColorCount; ++i) {
    if (n == 0) {
      t.colors[i] = {};
    } else {
      const SbColor& c = colors[i < n ? i : n - 1];
      t.colors[i] = {c[0], c[1], c[2]};
    }
  }
  return t;
}

void SoTrapezoid::setFromModel(const shapetf::Trapezoid& t) {
  setIfChanged(lowerLeft, t.lowerLeft);
  setIfChanged(lowerRight, t.lowerRight);
  setIfChanged(upperLeft, t.upperLeft);
  setIfChanged(upperRight, t.upperRight);
  setIfChanged(height, t.height);
  setIfChanged(isSimple, SbBool(t.isSimple ? TRUE : FALSE));
  setIfChanged(active, SbBool(t.active ? TRUE : FALSE));
  setIfChanged(useGlobalColors, SbBool(t.useGlobalColors ? TRUE : FALSE));
  setIfChanged(tissue, SbString(t.tissue.c_str()));
  SbColor wanted[shapetf::Trapezoid::kColorCount];
  bool same = colors.getNum() == shapetf::Trapezoid::kColorCount;
  for (int i = 0; i < shapetf::Trapezoid::kColorCount; ++i) {
    wanted[i].setValue(t.colors[i].r, t.colors[i].g, t.colors[i].b);
    same = same && colors[i] == wanted[i];
  }
  if (!same) {
    colors.setNum(shapetf::Trapezoid::kColorCount);
    colors.setValues(0, shapetf::Trapezoid::kColorCount, wanted);
  }
}
