#include "EditorPanel.h"

#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <Inventor/sensors/SoFieldSensor.h>
#include <Inventor/sensors/SoNodeSensor.h>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QStatusBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace shapetf::view {

namespace {

const char* const kAnchorNames[6] = {"lower left", "left slope", "upper left", "upper right", "right slope",
                                     "lower right"};

QColor toQColor(const SbColor& c) {
  return QColor::fromRgbF(std::clamp(c[0], 0.0f, 1.0f), std::clamp(c[1], 0.0f, 1.0f), std::clamp(c[2], 0.0f, 1.0f));
}

SbColor toSbColor(const QColor& c) { return SbColor(float(c.redF()), float(c.greenF()), float(c.blueF())); }

void paintSwatch(QToolButton* button, const QColor& color, bool enabled) {
  button->setStyleSheet(enabled ? QString("QToolButton { background: %1; border: 1px solid #555; }").arg(color.name())
                                : QString("QToolButton { background: #ddd; border: 1px solid #bbb; }"));
}

} // namespace

EditorPanel::EditorPanel(QWidget* parent) : QWidget(parent) {
  // Side by side: the panel sits in a dock under the view.
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(makePrimitiveBox(), 3);
  layout->addWidget(makeViewBox(), 3);
  layout->addWidget(makeColorBarBox(), 4);
  setEnabled(false);
}

EditorPanel::~EditorPanel() {
  delete sensor_;
  delete readoutSensor_;
}

QWidget* EditorPanel::makePrimitiveBox() {
  auto* box = new QGroupBox(tr("Primitive"));
  auto* grid = new QGridLayout(box);
  add_ = new QPushButton(tr("Add trapezoid"));
  remove_ = new QPushButton(tr("Remove"));
  add_->setToolTip(tr("Adds a trapezoid centred in the visible part of the editor"));
  remove_->setToolTip(tr("Removes the selected primitive (Delete in the 2D view)"));
  selection_ = new QLabel;
  grid->addWidget(add_, 0, 0);
  grid->addWidget(remove_, 0, 1);
  grid->addWidget(selection_, 0, 2, 1, 2);
  ramp_ = new QCheckBox(tr("Ramp (isSimple)"));
  active_ = new QCheckBox(tr("Active"));
  globalColors_ = new QCheckBox(tr("Global colours"));
  grid->addWidget(ramp_, 1, 0);
  grid->addWidget(active_, 1, 1);
  grid->addWidget(globalColors_, 1, 2, 1, 2);
  auto* colors = new QHBoxLayout;
  colors->addWidget(new QLabel(tr("Colours:")));
  for (int i = 0; i < 6; ++i) {
    anchors_[i] = new QToolButton;
    anchors_[i]->setFixedSize(28, 22);
    anchors_[i]->setToolTip(tr("Colour at the %1 of the selected trapezoid").arg(kAnchorNames[i]));
    connect(anchors_[i], &QToolButton::clicked, this, [this, i] { pickColor(i); });
    colors->addWidget(anchors_[i]);
  }
  colors->addStretch();
  grid->addLayout(colors, 2, 0, 1, 4);
  connect(add_, &QPushButton::clicked, this, [this] { runCommand([this] { gui_->addTrapezoid.touch(); }); });
  connect(remove_, &QPushButton::clicked, this, [this] { runCommand([this] { gui_->removeSelected.touch(); }); });
  connect(ramp_, &QCheckBox::toggled, this, [this](bool on) { runCommand([this, on] { gui_->isSimple = on; }); });
  connect(active_, &QCheckBox::toggled, this, [this](bool on) { runCommand([this, on] { gui_->active = on; }); });
  connect(globalColors_, &QCheckBox::toggled, this,
          [this](bool on) { runCommand([this, on] { gui_->useGlobalColors = on; }); });
  return box;
}

QWidget* EditorPanel::makeViewBox() {
  auto* box = new QGroupBox(tr("View"));
  auto* grid = new QGridLayout(box);
  undo_ = new QPushButton(tr("Undo"));
  redo_ = new QPushButton(tr("Redo"));
  undo_->setToolTip(tr("Ctrl+Z in the 2D view"));
  redo_->setToolTip(tr("Ctrl+Y in the 2D view"));
  units_ = new QComboBox;
  units_->addItem(tr("Hounsfield units"), int(SoTFEditorGUI::HOUNSFIELD));
  units_->addItem(tr("Normalized 0..1"), int(SoTFEditorGUI::NORMALIZED));
  units_->addItem(tr("Scalar values"), int(SoTFEditorGUI::SCALAR));
  zoom_ = new QSlider(Qt::Horizontal);
  zoom_->setRange(10, 210); // tenths: 1x .. 21x (thesis 4.2.3)
  zoomLabel_ = new QLabel;
  zoomLabel_->setMinimumWidth(40);
  scroll_ = new QSlider(Qt::Horizontal);
  scroll_->setRange(0, 1000);
  logHistogram_ = new QCheckBox(tr("Log histogram"));
  grid->addWidget(undo_, 0, 0);
  grid->addWidget(redo_, 0, 1);
  grid->addWidget(new QLabel(tr("Units")), 0, 2);
  grid->addWidget(units_, 0, 3);
  grid->addWidget(new QLabel(tr("Zoom")), 1, 0);
  grid->addWidget(zoom_, 1, 1, 1, 2);
  grid->addWidget(zoomLabel_, 1, 3);
  grid->addWidget(new QLabel(tr("Scroll")), 2, 0);
  grid->addWidget(scroll_, 2, 1, 1, 2);
  grid->addWidget(logHistogram_, 2, 3);
  connect(undo_, &QPushButton::clicked, this, [this] { runCommand([this] { gui_->undo.touch(); }); });
  connect(redo_, &QPushButton::clicked, this, [this] { runCommand([this] { gui_->redo.touch(); }); });
  connect(units_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this](int i) { runCommand([this, i] { gui_->units = units_->itemData(i).toInt(); }); });
  connect(zoom_, &QSlider::valueChanged, this, [this](int v) { runCommand([this, v] { gui_->zoom = v / 10.0f; }); });
  connect(scroll_, &QSlider::valueChanged, this,
          [this](int v) { runCommand([this, v] { gui_->scroll = v / 1000.0f; }); });
  connect(logHistogram_, &QCheckBox::toggled, this,
          [this](bool on) { runCommand([this, on] { gui_->logHistogram = on; }); });
  return box;
}

QWidget* EditorPanel::makeColorBarBox() {
  auto* box = new QGroupBox(tr("Global colourbar"));
  auto* layout = new QVBoxLayout(box);
  auto* options = new QHBoxLayout;
  showBar_ = new QCheckBox(tr("Show"));
  modulate_ = new QCheckBox(tr("LUT bar shows alpha"));
  options->addWidget(showBar_);
  options->addWidget(modulate_);
  options->addStretch();
  layout->addLayout(options);
  bar_ = new QTableWidget(0, 2);
  bar_->setHorizontalHeaderLabels({tr("Position (0..1)"), tr("Colour")});
  bar_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  bar_->verticalHeader()->setVisible(false);
  bar_->setMinimumHeight(90);
  layout->addWidget(bar_, 1);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add colour"));
  auto* remove = new QPushButton(tr("Remove colour"));
  auto* load = new QPushButton(tr("Load..."));
  auto* save = new QPushButton(tr("Save..."));
  for (QPushButton* b : {add, remove, load, save}) buttons->addWidget(b);
  layout->addLayout(buttons);
  connect(showBar_, &QCheckBox::toggled, this, [this](bool on) { runCommand([this, on] { gui_->showGlobalBar = on; }); });
  connect(modulate_, &QCheckBox::toggled, this,
          [this](bool on) { runCommand([this, on] { gui_->modulateLutByAlpha = on; }); });
  connect(add, &QPushButton::clicked, this, &EditorPanel::addColorBarEntry);
  connect(remove, &QPushButton::clicked, this, &EditorPanel::removeColorBarEntry);
  connect(load, &QPushButton::clicked, this, &EditorPanel::loadColorBar);
  connect(save, &QPushButton::clicked, this, &EditorPanel::saveColorBar);
  connect(bar_, &QTableWidget::cellChanged, this, &EditorPanel::colorBarCellEdited);
  connect(bar_, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
    if (column == 1) pickColorBarColor(row);
  });
  return box;
}

void EditorPanel::bind(SoTFEditorGUI* gui) {
  delete sensor_;
  sensor_ = nullptr;
  delete readoutSensor_;
  readoutSensor_ = nullptr;
  gui_ = gui;
  setEnabled(gui != nullptr);
  shownPositions_.clear();
  shownColors_.clear();
  if (!readout_) {
    if (auto* main = qobject_cast<QMainWindow*>(window())) {
      readout_ = new QLabel;
      readout_->setMinimumWidth(260);
      readout_->setToolTip(tr("Under the pointer in the TF editor: value and opacity; while dragging: the part's values"));
      main->statusBar()->addPermanentWidget(readout_);
    }
  }
  if (readout_) readout_->clear();
  if (!gui) return;
  sensor_ = new SoNodeSensor(&EditorPanel::changed, this);
  sensor_->attach(gui);
  readoutSensor_ = new SoFieldSensor(&EditorPanel::readoutChanged, this);
  readoutSensor_->attach(&gui->readout);
  refresh();
}

void EditorPanel::changed(void* data, SoSensor*) { static_cast<EditorPanel*>(data)->refresh(); }

void EditorPanel::readoutChanged(void* data, SoSensor*) {
  auto* self = static_cast<EditorPanel*>(data);
  if (self->readout_ && self->gui_) self->readout_->setText(QString::fromUtf8(self->gui_->readout.getValue().getString()));
}

void EditorPanel::runCommand(const std::function<void()>& command) {
  if (!gui_ || refreshing_) return;
  const std::string before = gui_->status.getValue().getString();
  command();
  const std::string after = gui_->status.getValue().getString();
  if (after == before || after.empty()) return;
  if (gui_->failed.getValue()) emit problem(QString::fromStdString(after));
  else emit message(QString::fromStdString(after));
}

void EditorPanel::refresh() {
  if (!gui_) return;
  refreshing_ = true;
  auto* params = dynamic_cast<SoTFParams*>(gui_->params.getValue());
  const int count = params ? params->getNumTrapezoids() : 0;
  const int selected = gui_->selected.getValue();
  const bool hasSelection = selected >= 0 && selected < count;
  selection_->setText(hasSelection ? tr("Selected %1 of %2").arg(selected + 1).arg(count)
                                   : tr("%1 primitive(s), none selected").arg(count));
  remove_->setEnabled(hasSelection);
  for (QCheckBox* box : {ramp_, active_, globalColors_}) box->setEnabled(hasSelection);
  ramp_->setChecked(gui_->isSimple.getValue());
  active_->setChecked(gui_->active.getValue());
  globalColors_->setChecked(gui_->useGlobalColors.getValue());
  const int numColors = gui_->currentTrapezoidColors.getNum();
  for (int i = 0; i < 6; ++i) {
    const bool has = hasSelection && i < numColors;
    anchors_[i]->setEnabled(has);
    paintSwatch(anchors_[i], has ? toQColor(gui_->currentTrapezoidColors[i]) : QColor(), has);
  }
  units_->setCurrentIndex(std::clamp(gui_->units.getValue(), 0, 2));
  const float zoom = gui_->zoom.getValue();
  zoom_->setValue(int(std::lround(zoom * 10.0f)));
  zoomLabel_->setText(QString("%1x").arg(double(zoom), 0, 'f', 1));
  scroll_->setValue(int(std::lround(gui_->scroll.getValue() * 1000.0f)));
  scroll_->setEnabled(zoom > 1.0f);
  logHistogram_->setChecked(gui_->logHistogram.getValue());
  showBar_->setChecked(gui_->showGlobalBar.getValue());
  modulate_->setChecked(gui_->modulateLutByAlpha.getValue());
  refreshColorBarTable();
  refreshing_ = false;
}

void EditorPanel::refreshColorBarTable() {
  // The node sensor fires on every change of the GUI node, also for each pointer move (the
  // read-outs): the table is rebuilt only when the colourbar itself changed.
  const int entries = std::min(gui_->globalLUTColors.getNum(), gui_->globalLUTPositions.getNum());
  std::vector<float> positions(entries);
  std::vector<unsigned> colors(entries);
  for (int r = 0; r < entries; ++r) {
    positions[r] = gui_->globalLUTPositions[r];
    colors[r] = toQColor(gui_->globalLUTColors[r]).rgb();
  }
  if (positions == shownPositions_ && colors == shownColors_ && bar_->rowCount() == entries) return;
  shownPositions_ = positions;
  shownColors_ = colors;
  bar_->setRowCount(entries);
  for (int r = 0; r < entries; ++r) {
    auto* pos = new QTableWidgetItem(QString::number(double(gui_->globalLUTPositions[r]), 'f', 4));
    auto* col = new QTableWidgetItem(toQColor(gui_->globalLUTColors[r]).name());
    col->setBackground(toQColor(gui_->globalLUTColors[r]));
    col->setFlags(col->flags() & ~Qt::ItemIsEditable);
    col->setToolTip(tr("Double-click to choose the colour"));
    bar_->setItem(r, 0, pos);
    bar_->setItem(r, 1, col);
  }
}

void EditorPanel::pickColor(int anchor) {
  if (!gui_ || anchor >= gui_->currentTrapezoidColors.getNum()) return;
  const QColor chosen = QColorDialog::getColor(toQColor(gui_->currentTrapezoidColors[anchor]), this,
                                               tr("Colour at the %1").arg(kAnchorNames[anchor]));
  if (!chosen.isValid()) return;
  runCommand([this, anchor, chosen] {
    SoMFColor colors;
    colors = gui_->currentTrapezoidColors;
    colors.set1Value(anchor, toSbColor(chosen));
    gui_->currentTrapezoidColors = colors;
  });
}

void EditorPanel::addColorBarEntry() {
  runCommand([this] {
    const int n = std::min(gui_->globalLUTColors.getNum(), gui_->globalLUTPositions.getNum());
    // A new entry halfway between the last one and the right end, in the last entry's colour.
    const float last = n > 0 ? gui_->globalLUTPositions[n - 1] : 0.0f;
    const SbColor colour = n > 0 ? gui_->globalLUTColors[n - 1] : SbColor(1, 1, 1);
    SoMFFloat positions;
    SoMFColor colors;
    positions = gui_->globalLUTPositions;
    colors = gui_->globalLUTColors;
    positions.setNum(n);
    colors.setNum(n);
    positions.set1Value(n, n > 0 ? (last + 1.0f) / 2.0f : 0.0f);
    colors.set1Value(n, colour);
    gui_->globalLUTColors = colors;
    gui_->globalLUTPositions = positions;
  });
}

void EditorPanel::removeColorBarEntry() {
  const int row = bar_->currentRow();
  if (row < 0) return emit message(tr("Select a colour of the colourbar to remove"));
  runCommand([this, row] {
    SoMFFloat positions;
    SoMFColor colors;
    positions = gui_->globalLUTPositions;
    colors = gui_->globalLUTColors;
    if (row < positions.getNum()) positions.deleteValues(row, 1);
    if (row < colors.getNum()) colors.deleteValues(row, 1);
    gui_->globalLUTColors = colors;
    gui_->globalLUTPositions = positions;
  });
}

void EditorPanel::colorBarCellEdited(int row, int column) {
  if (refreshing_ || !gui_ || column != 0) return;
  bool ok = false;
  const double value = bar_->item(row, 0)->text().toDouble(&ok);
  if (!ok || !std::isfinite(value) || value < 0.0 || value > 1.0) {
    emit problem(tr("Colourbar position \"%1\" is not a number in [0, 1]; not changed").arg(bar_->item(row, 0)->text()));
    shownPositions_.clear(); // puts the stored value back into the edited cell
    refresh();
    return;
  }
  runCommand([this, row, value] { gui_->globalLUTPositions.set1Value(row, float(value)); });
}

void EditorPanel::pickColorBarColor(int row) {
  if (!gui_ || row >= gui_->globalLUTColors.getNum()) return;
  const QColor chosen = QColorDialog::getColor(toQColor(gui_->globalLUTColors[row]), this, tr("Colourbar colour"));
  if (chosen.isValid()) runCommand([this, row, chosen] { gui_->globalLUTColors.set1Value(row, toSbColor(chosen)); });
}

void EditorPanel::loadColorBar() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Load colourbar"), QString(), tr("Inventor files (*.iv)"));
  if (file.isEmpty()) return;
  runCommand([this, file] {
    gui_->colorBarFile = file.toStdString().c_str();
    gui_->loadColorBar.touch();
  });
}

void EditorPanel::saveColorBar() {
  const QString file = QFileDialog::getSaveFileName(this, tr("Save colourbar"), QString(), tr("Inventor files (*.iv)"));
  if (file.isEmpty()) return;
  runCommand([this, file] {
    gui_->colorBarFile = file.toStdString().c_str();
    gui_->saveColorBar.touch();
  });
}

} // namespace shapetf::view
