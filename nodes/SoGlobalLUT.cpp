#include <ShapeTF/nodes/SoGlobalLUT.h>

#include <vector>

SO_NODE_SOURCE(SoGlobalLUT);

void SoGlobalLUT::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_NODE_INIT_CLASS(SoGlobalLUT, SoNode, "Node");
}

SoGlobalLUT::SoGlobalLUT() {
  SO_NODE_CONSTRUCTOR(SoGlobalLUT);
  SO_NODE_ADD_FIELD(colors, (SbColor(0, 0, 0)));
  SO_NODE_ADD_FIELD(positions, (0.0f));
  colors.setNum(0);
  colors.setDefault(TRUE);
  positions.setNum(0);
  positions.setDefault(TRUE);
}

SoGlobalLUT::~SoGlobalLUT() = default;

shapetf::ColorBar SoGlobalLUT::toModel() const {
  shapetf::ColorBar bar;
  for (int i = 0; i < positions.getNum(); ++i) bar.positions.push_back(positions[i]);
  for (int i = 0; i < colors.getNum(); ++i) bar.colors.push_back({colors[i][0], colors[i][1], colors[i][2]});
  return bar;
}

void SoGlobalLUT::setFromModel(const shapetf::ColorBar& bar) {
  std::vector<SbColor> c;
  for (const auto& rgb : bar.colors) c.emplace_back(rgb.r, rgb.g, rgb.b);
  colors.setNum(static_cast<int>(c.size()));
  if (!c.empty()) colors.setValues(0, static_cast<int>(c.size()), c.data());
  positions.setNum(static_cast<int>(bar.positions.size()));
  if (!bar.positions.empty()) positions.setValues(0, static_cast<int>(bar.positions.size()), bar.positions.data());
}
