#include <ShapeTF/nodes/SoTrapezoid2D.h>

SO_NODE_SOURCE(SoTrapezoid2D);

namespace {
template <class Field, class Value>
void setIfChanged(Field& field, const Value& value) {
  if (!(field.getValue() == value)) field.setValue(value);
}
} // namespace

void SoTrapezoid2D::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTrapezoid::initClass();
  SO_NODE_INIT_CLASS(SoTrapezoid2D, SoTrapezoid, "SoTrapezoid");
}

SoTrapezoid2D::SoTrapezoid2D() {
  SO_NODE_CONSTRUCTOR(SoTrapezoid2D);
  const shapetf::Trapezoid2D d;
  SO_NODE_ADD_FIELD(gradientLowerLeft, (d.gradientLowerLeft));
  SO_NODE_ADD_FIELD(gradientLowerRight, (d.gradientLowerRight));
  SO_NODE_ADD_FIELD(gradientUpperLeft, (d.gradientUpperLeft));
  SO_NODE_ADD_FIELD(gradientUpperRight, (d.gradientUpperRight));
  SO_NODE_ADD_FIELD(gradientIsSimple, (d.gradientIsSimple ? TRUE : FALSE));
}

SoTrapezoid2D::~SoTrapezoid2D() = default;

shapetf::Trapezoid2D SoTrapezoid2D::toModel2D() const {
  shapetf::Trapezoid2D t;
  t.value = toModel();
  t.gradientLowerLeft = gradientLowerLeft.getValue();
  t.gradientLowerRight = gradientLowerRight.getValue();
  t.gradientUpperLeft = gradientUpperLeft.getValue();
  t.gradientUpperRight = gradientUpperRight.getValue();
  t.gradientIsSimple = gradientIsSimple.getValue() != FALSE;
  return t;
}

void SoTrapezoid2D::setFromModel2D(const shapetf::Trapezoid2D& t) {
  setFromModel(t.value);
  setIfChanged(gradientLowerLeft, t.gradientLowerLeft);
  setIfChanged(gradientLowerRight, t.gradientLowerRight);
  setIfChanged(gradientUpperLeft, t.gradientUpperLeft);
  setIfChanged(gradientUpperRight, t.gradientUpperRight);
  setIfChanged(gradientIsSimple, SbBool(t.gradientIsSimple ? TRUE : FALSE));
}
