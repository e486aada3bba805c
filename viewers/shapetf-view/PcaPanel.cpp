#include "PcaPanel.h"

#include <ShapeTF/nodes/SoPCA.h>

#include <Inventor/sensors/SoNodeSensor.h>

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace shapetf::view {

namespace {
constexpr int kSliderSteps = 1000;
}

PcaPanel::PcaPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  pages_ = new QStackedWidget;
  layout->addWidget(pages_);

  // Page A: the stored TFs.
  auto* manage = new QWidget;
  auto* m = new QHBoxLayout(manage);
  auto* counts = new QGroupBox(tr("Stored transfer functions"));
  auto* form = new QFormLayout(counts);
  number_ = new QLabel;
  parameters_ = new QLabel;
  components_ = new QLabel;
  form->addRow(tr("Number:"), number_);
  form->addRow(tr("Parameter:"), parameters_);
  form->addRow(tr("Kept components:"), components_);
  auto* row = new QHBoxLayout;
  auto* save = new QPushButton(tr("Save current TF"));
  auto* clearAll = new QPushButton(tr("Clear all"));
  save->setToolTip(tr("Stores the TF shown in the editor (same parameter count as the stored ones)"));
  row->addWidget(save);
  row->addWidget(clearAll);
  form->addRow(row);
  m->addWidget(counts);

  auto* pick = new QGroupBox(tr("Saved TF"));
  auto* grid = new QGridLayout(pick);
  stored_ = new QComboBox;
  stored_->setToolTip(tr("Choosing a stored TF applies it to the editor"));
  newName_ = new QLineEdit;
  newName_->setPlaceholderText(tr("new name"));
  auto* rename = new QPushButton(tr("Rename"));
  auto* remove = new QPushButton(tr("Remove"));
  grid->addWidget(stored_, 0, 0, 1, 3);
  grid->addWidget(newName_, 1, 0);
  grid->addWidget(rename, 1, 1);
  grid->addWidget(remove, 1, 2);
  m->addWidget(pick);
  auto* right = new QVBoxLayout;
  apply_ = new QPushButton(tr("Apply: open the sliders"));
  apply_->setToolTip(tr("One slider per kept eigenvector (needs at least two stored TFs)"));
  right->addWidget(apply_);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setStyleSheet("color: #555;");
  status_->setMinimumWidth(260);
  right->addWidget(status_);
  right->addStretch();
  m->addLayout(right, 1);
  pages_->addWidget(manage);

  // Page B: the sliders.
  auto* slidersPage = new QWidget;
  auto* s = new QVBoxLayout(slidersPage);
  auto* box = new QGroupBox(tr("Principal components: move a slider, the TF and the image follow"));
  sliderLayout_ = new QVBoxLayout(box);
  s->addWidget(box);
  auto* performRow = new QHBoxLayout;
  auto* performButton = new QPushButton(tr("Perform: back to the stored TFs"));
  performRow->addWidget(performButton);
  performRow->addStretch();
  s->addLayout(performRow);
  s->addStretch();
  pages_->addWidget(slidersPage);

  connect(save, &QPushButton::clicked, this, [this] { act("Save", [this] { pca_->save.touch(); }); });
  connect(clearAll, &QPushButton::clicked, this, [this] { act("Clear all", [this] { pca_->clearAll.touch(); }); });
  connect(stored_, QOverload<int>::of(&QComboBox::activated), this, [this](int i) {
    act("Apply saved TF", [this, i] {
      pca_->selected = i;
      pca_->applySaved.touch();
    });
  });
  connect(rename, &QPushButton::clicked, this, [this] {
    act("Rename", [this] {
      pca_->selected = std::max(0, stored_->currentIndex());
      pca_->newName = newName_->text().toStdString().c_str();
      pca_->rename.touch();
    });
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    act("Remove", [this] {
      pca_->selected = std::max(0, stored_->currentIndex());
      pca_->remove.touch();
    });
  });
  connect(apply_, &QPushButton::clicked, this, [this] { openSliders(); });
  connect(performButton, &QPushButton::clicked, this, &PcaPanel::perform);
  setEnabled(false);
}

PcaPanel::~PcaPanel() { delete sensor_; }

void PcaPanel::bind(SoPCA* pca) {
  delete sensor_;
  sensor_ = nullptr;
  pca_ = pca;
  pages_->setCurrentIndex(0);
  setEnabled(pca != nullptr);
  if (!pca) {
    status_->setText(tr("This network has no SoPCA node (open pca.iv for the statistical sliders)."));
    return;
  }
  sensor_ = new SoNodeSensor(&PcaPanel::changed, this);
  sensor_->attach(pca);
  refresh();
}

void PcaPanel::changed(void* data, SoSensor*) { static_cast<PcaPanel*>(data)->refresh(); }

void PcaPanel::act(const char* what, const std::function<void()>& action) {
  if (!pca_ || refreshing_) return;
  const std::string before = pca_->status.getValue().getString();
  action();
  const std::string after = pca_->status.getValue().getString();
  // SoPCA words its refusals as "... refused: reason"; everything else is news.
  const bool refused = after.find("refused") != std::string::npos;
  if (after != before || refused) {
    const QString text = QString("%1: %2").arg(what, QString::fromStdString(after));
    if (refused) emit problem(text);
    else emit message(text);
  }
}

void PcaPanel::refresh() {
  if (!pca_) return;
  refreshing_ = true;
  const int n = pca_->numTFs.getValue();
  number_->setText(QString::number(n));
  parameters_->setText(QString::number(pca_->numParamsPerTF.getValue()));
  double kept = 0.0;
  for (int i = 0; i < std::min(pca_->numEigenvectors.getValue(), pca_->percentages.getNum()); ++i) kept += pca_->percentages[i];
  components_->setText(pca_->numEigenvectors.getValue() > 0
                           ? tr("%1 of %2 (%3% of the variance; goal %4%)")
                                 .arg(pca_->numEigenvectors.getValue())
                                 .arg(pca_->percentages.getNum())
                                 .arg(kept, 0, 'f', 2)
                                 .arg(double(pca_->informationPercentage.getValue()) * 100.0, 0, 'f', 0)
                           : tr("none (needs two different TFs)"));
  const int current = stored_->currentIndex();
  stored_->clear();
  for (int i = 0; i < pca_->tfNames.getNum(); ++i) stored_->addItem(pca_->tfNames[i].getString());
  stored_->setCurrentIndex(std::min(std::max(current, 0), stored_->count() - 1));
  apply_->setEnabled(pca_->numEigenvectors.getValue() > 0);
  status_->setText(QString::fromUtf8(pca_->status.getValue().getString()));
  if (int(sliders_.size()) != pca_->numEigenvectors.getValue()) rebuildSliders();
  for (size_t i = 0; i < sliders_.size(); ++i) {
    const float v = i < size_t(pca_->sliders.getNum()) ? pca_->sliders[int(i)] : 0.5f;
    sliders_[i]->setValue(int(std::lround(std::clamp(v, 0.0f, 1.0f) * kSliderSteps)));
    sliderValues_[i]->setText(QString::number(double(v), 'f', 3));
  }
  if (pages_->currentIndex() == 1 && sliders_.empty()) pages_->setCurrentIndex(0);
  refreshing_ = false;
}

void PcaPanel::rebuildSliders() {
  while (QLayoutItem* item = sliderLayout_->takeAt(0)) {
    if (QWidget* w = item->widget()) {
      w->hide();
      w->deleteLater();
    }
    if (QLayout* l = item->layout()) {
      while (QLayoutItem* inner = l->takeAt(0)) {
        if (QWidget* w = inner->widget()) {
          w->hide(); // deleted later, but gone from the screen now
          w->deleteLater();
        }
        delete inner;
      }
    }
    delete item;
  }
  sliders_.clear();
  sliderValues_.clear();
  for (int i = 0; i < pca_->numEigenvectors.getValue(); ++i) {
    auto* row = new QHBoxLayout;
    auto* name = new QLabel(tr("PC %1").arg(i + 1));
    auto* slider = new QSlider(Qt::Horizontal);
    slider->setRange(0, kSliderSteps);
    slider->setMinimumWidth(320);
    auto* value = new QLabel;
    value->setMinimumWidth(44);
    const float share = i < pca_->percentages.getNum() ? pca_->percentages[i] : 0.0f;
    auto* percent = new QLabel(tr("%1 %").arg(double(share), 0, 'f', 2));
    percent->setToolTip(tr("Share of the stored TFs' variance along this eigenvector"));
    row->addWidget(name);
    row->addWidget(slider, 1);
    row->addWidget(value);
    row->addWidget(percent);
    sliderLayout_->addLayout(row);
    connect(slider, &QSlider::valueChanged, this, [this, i](int v) { sliderMoved(i, v); });
    sliders_.push_back(slider);
    sliderValues_.push_back(value);
  }
}

bool PcaPanel::showingSliders() const { return pages_->currentIndex() == 1; }

bool PcaPanel::openSliders() {
  if (!pca_ || pca_->numEigenvectors.getValue() <= 0) {
    emit problem(tr("Apply needs at least two different stored TFs"));
    return false;
  }
  if (int(sliders_.size()) != pca_->numEigenvectors.getValue()) rebuildSliders();
  refresh();
  pages_->setCurrentIndex(1);
  return true;
}

QSlider* PcaPanel::slider(int index) const {
  return index >= 0 && index < int(sliders_.size()) ? sliders_[size_t(index)] : nullptr;
}

void PcaPanel::sliderMoved(int index, int value) {
  if (refreshing_ || !pca_) return;
  const float v = float(value) / float(kSliderSteps);
  sliderValues_[size_t(index)]->setText(QString::number(double(v), 'f', 3));
  // The node writes the output TF into the description; the editor and the render follow.
  act("Slider", [this, index, v] { pca_->sliders.set1Value(index, v); });
}

void PcaPanel::perform() {
  act("Perform", [this] { pca_->perform.touch(); });
  pages_->setCurrentIndex(0);
}

} // namespace shapetf::view
