#include "CommandPanel.h"

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/sensors/SoNodeSensor.h>

#include <QCheckBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace shapetf::view {

namespace {
constexpr int kSliderSteps = 1000;

struct ButtonCommand {
  const char* label;
  const char* command; // %1 is the tissue
};
const ButtonCommand kButtons[] = {{"More opaque", "make the %1 more opaque"},
                                  {"Less opaque", "make the %1 less opaque"},
                                  {"Sharper", "sharpen the %1"},
                                  {"Softer", "soften the %1"}};
} // namespace

CommandPanel::CommandPanel(QWidget* parent) : QWidget(parent) {
  command_ = new SoTFCommand;
  command_->ref();
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  line_ = new QLineEdit;
  line_->setObjectName("tfCommand");
  line_->setPlaceholderText(tr("e.g. sharpen the vessels, make the bone less opaque, shift bone up 50 HU"));
  line_->setToolTip(tr("An English command on a tissue of the TF (docs/semantic.md). Up/Down: earlier commands."));
  line_->installEventFilter(this);
  constrain_ = new QCheckBox(tr("Keep inside the PCA model"));
  constrain_->setToolTip(tr("Replace each result by the nearest TF the learned model produces"));
  perTissue_ = new QCheckBox(tr("Per-tissue model sliders"));
  perTissue_->setToolTip(tr("Fit one PCA model per tissue (SoPCA.perTissue): a slider per tissue that moves only it"));
  top->addWidget(line_, 1);
  top->addWidget(constrain_);
  top->addWidget(perTissue_);
  layout->addLayout(top);
  status_ = new QLabel;
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setStyleSheet("color: #555;");
  layout->addWidget(status_);
  rowsWidget_ = new QWidget;
  rows_ = new QVBoxLayout(rowsWidget_);
  rows_->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(rowsWidget_);
  layout->addStretch();
  connect(line_, &QLineEdit::returnPressed, this, [this] {
    if (run(line_->text())) line_->clear();
  });
  connect(constrain_, &QCheckBox::toggled, this, [this](bool on) { command_->constrain = on ? TRUE : FALSE; });
  connect(perTissue_, &QCheckBox::toggled, this, [this](bool on) {
    if (!pca_ || (pca_->perTissue.getValue() != FALSE) == on) return;
    pca_->perTissue = on ? TRUE : FALSE;
    status_->setText(QString::fromStdString(pca_->tissueStatus.getValue().getString()));
    rebuildRows();
  });
  sensor_ = new SoNodeSensor(&CommandPanel::changed, this);
  pcaSensor_ = new SoNodeSensor(&CommandPanel::changed, this);
  bind(nullptr, nullptr);
}

CommandPanel::~CommandPanel() {
  delete sensor_;
  delete pcaSensor_;
  command_->unref();
}

void CommandPanel::bind(SoTFParams* description, SoPCA* pca) {
  sensor_->detach();
  pcaSensor_->detach();
  // SoTFCommand's grammar and effects work on the trapezoids of an SoTFParams1D (core/TfCommand*.h);
  // it refuses any other description, so the panel says so instead of offering dead controls.
  const bool oneD = description && description->isOfType(SoTFParams1D::getClassTypeId());
  unavailable_ = description && !oneD
                     ? tr("Commands edit 1D transfer functions only (SoTFCommand takes an SoTFParams1D); this "
                          "network's TF is an %1, so the Commands tab is off.")
                           .arg(description->getTypeId().getName().getString())
                     : QString();
  description_ = oneD ? static_cast<SoTFParams1D*>(description) : nullptr;
  pca = unavailable_.isEmpty() ? pca : nullptr;
  pca_ = pca;
  command_->params = description_;
  command_->pca = pca;
  if (description_) sensor_->attach(description_);
  if (pca_) pcaSensor_->attach(pca_);
  constrain_->setEnabled(pca_ != nullptr);
  perTissue_->setEnabled(pca_ != nullptr);
  if (!pca_) constrain_->setChecked(false);
  perTissue_->setChecked(pca_ && pca_->perTissue.getValue());
  line_->setEnabled(unavailable_.isEmpty());
  status_->setText(unavailable_);
  status_->setStyleSheet(unavailable_.isEmpty() ? "color: #555;" : "color: #a00;");
  rebuildRows();
}

void CommandPanel::changed(void* data, SoSensor*) {
  auto* self = static_cast<CommandPanel*>(data);
  std::vector<std::string> names;
  if (self->description_) names = shapetf::tissueNames(self->description_->toModel());
  std::vector<std::string> sliders;
  if (self->pca_)
    for (int i = 0; i < self->pca_->tissues.getNum(); ++i) sliders.push_back(self->pca_->tissues[i].getString());
  if (names != self->tissues_ || sliders != self->sliderTissues_) self->rebuildRows();
}

bool CommandPanel::run(const QString& text) {
  const QString trimmed = text.trimmed();
  if (trimmed.isEmpty()) return false;
  if (!unavailable_.isEmpty()) {
    emit message(tr("Command not applied: %1").arg(unavailable_));
    return false;
  }
  if (history_.isEmpty() || history_.back() != trimmed) history_.push_back(trimmed);
  historyIndex_ = history_.size();
  const bool ok = command_->apply(trimmed.toStdString());
  const QString answer = QString::fromStdString(command_->status.getValue().getString());
  status_->setText(answer);
  status_->setStyleSheet(ok ? "color: #555;" : "color: #a00;");
  emit message(ok ? answer : tr("Command not applied: %1").arg(answer));
  return ok;
}

void CommandPanel::recall(int step) {
  if (history_.isEmpty()) return;
  historyIndex_ = std::clamp(historyIndex_ + step, 0, static_cast<int>(history_.size()));
  line_->setText(historyIndex_ < history_.size() ? history_[historyIndex_] : QString());
}

bool CommandPanel::eventFilter(QObject* object, QEvent* event) {
  if (object == line_ && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Up || key == Qt::Key_Down) {
      recall(key == Qt::Key_Up ? -1 : 1);
      return true;
    }
  }
  return QWidget::eventFilter(object, event);
}

QSlider* CommandPanel::tissueSlider(const std::string& tissue) const {
  return rowsWidget_->findChild<QSlider*>(QString::fromStdString(tissue) + "/slider");
}

QPushButton* CommandPanel::button(const std::string& tissue, const QString& text) const {
  return rowsWidget_->findChild<QPushButton*>(QString::fromStdString(tissue) + "/" + text);
}

void CommandPanel::rebuildRows() {
  while (QLayoutItem* item = rows_->takeAt(0)) {
    if (QWidget* w = item->widget()) w->deleteLater();
    delete item;
  }
  tissues_.clear();
  sliderTissues_.clear();
  if (description_) tissues_ = shapetf::tissueNames(description_->toModel());
  if (pca_)
    for (int i = 0; i < pca_->tissues.getNum(); ++i) sliderTissues_.push_back(pca_->tissues[i].getString());
  if (tissues_.empty()) {
    auto* none = new QLabel(description_         ? tr("The TF names no tissues (SoTrapezoid.tissue): type commands with \"all\".")
                            : !unavailable_.isEmpty() ? tr("No commands for this TF")
                                                      : tr("No transfer function"));
    rows_->addWidget(none);
    return;
  }
  for (const std::string& tissue : tissues_) {
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto* name = new QLabel(QString::fromStdString(tissue));
    name->setMinimumWidth(90);
    h->addWidget(name);
    for (const auto& b : kButtons) {
      auto* button = new QPushButton(tr(b.label));
      button->setObjectName(QString::fromStdString(tissue) + "/" + b.label);
      const QString command = QString(b.command).arg(QString::fromStdString(tissue));
      button->setToolTip(command);
      connect(button, &QPushButton::clicked, this, [this, command] { run(command); });
      h->addWidget(button);
    }
    const auto at = std::find(sliderTissues_.begin(), sliderTissues_.end(), tissue);
    if (at != sliderTissues_.end() && pca_) {
      const int index = static_cast<int>(at - sliderTissues_.begin());
      auto* slider = new QSlider(Qt::Horizontal);
      slider->setObjectName(QString::fromStdString(tissue) + "/slider");
      slider->setRange(0, kSliderSteps);
      slider->setToolTip(tr("The %1 model's first component: moves only this tissue").arg(QString::fromStdString(tissue)));
      if (index < pca_->tissueSliders.getNum())
        slider->setValue(static_cast<int>(std::lround(pca_->tissueSliders[index] * kSliderSteps)));
      connect(slider, &QSlider::valueChanged, this, [this, index](int value) {
        if (pca_ && index < pca_->tissueSliders.getNum()) pca_->tissueSliders.set1Value(index, float(value) / kSliderSteps);
      });
      h->addWidget(new QLabel(tr("model")));
      h->addWidget(slider, 1);
    } else {
      h->addStretch(1);
    }
    rows_->addWidget(row);
  }
}

} // namespace shapetf::view
