#pragma once
// The TF commands panel (issue 17, thesis 8.3): a command line ("sharpen the vessels") with a
// history (Up/Down recall earlier commands), the node's answer below it, and one row per tissue of
// the current TF with buttons for the common commands (more/less opaque, sharper/softer) and,
// where the PCA node has a per-tissue model, that tissue's own slider. A "keep inside the model"
// box sets SoTFCommand.constrain. Every command goes through an SoTFCommand node bound to the
// network's description and PCA node; a sensor on the description rebuilds the rows when the
// tissues change. SoTFCommand edits 1D descriptions only: bound to a 2D one (an SoTFParams2D) the
// panel is disabled, and its status line and available() say why.

#include <QStringList>
#include <QWidget>

#include <string>
#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QVBoxLayout;
class SoNodeSensor;
class SoPCA;
class SoSensor;
class SoTFCommand;
class SoTFParams;
class SoTFParams1D;

namespace shapetf::view {

class CommandPanel : public QWidget {
  Q_OBJECT

public:
  explicit CommandPanel(QWidget* parent = nullptr);
  ~CommandPanel() override;
  CommandPanel(const CommandPanel&) = delete;
  CommandPanel& operator=(const CommandPanel&) = delete;

  /// Binds the panel to a description and an optional PCA node (both may be NULL). A description
  /// SoTFCommand cannot edit (2D) disables the panel (see unavailableReason()).
  void bind(SoTFParams* description, SoPCA* pca);
  /// Empty when commands can run on the bound description; else why not (shown in the panel).
  const QString& unavailableReason() const { return unavailable_; }

  /// Runs `text` as if typed and entered; returns whether the node applied it.
  bool run(const QString& text);

  QLineEdit* commandLine() const { return line_; }
  const QStringList& history() const { return history_; }
  /// The tissues that have a row, in order.
  const std::vector<std::string>& tissues() const { return tissues_; }
  /// The button of `tissue` with label `text` ("More opaque", "Less opaque", "Sharper", "Softer").
  QPushButton* button(const std::string& tissue, const QString& text) const;
  QLabel* statusLabel() const { return status_; }
  /// The "Per-tissue model sliders" box (SoPCA.perTissue) and the slider of `tissue` (NULL when
  /// the PCA node has no model for it).
  QCheckBox* perTissueBox() const { return perTissue_; }
  QSlider* tissueSlider(const std::string& tissue) const;

signals:
  void message(const QString& message);

protected:
  bool eventFilter(QObject* object, QEvent* event) override;

private:
  static void changed(void* data, SoSensor* sensor);
  void rebuildRows();
  void recall(int step);

  SoTFCommand* command_ = nullptr;
  SoTFParams1D* description_ = nullptr;
  SoPCA* pca_ = nullptr;
  SoNodeSensor* sensor_ = nullptr;
  QLineEdit* line_ = nullptr;
  QCheckBox* constrain_ = nullptr;
  QCheckBox* perTissue_ = nullptr;
  SoNodeSensor* pcaSensor_ = nullptr;
  QLabel* status_ = nullptr;
  QVBoxLayout* rows_ = nullptr;
  QWidget* rowsWidget_ = nullptr;
  std::vector<std::string> tissues_;
  std::vector<std::string> sliderTissues_;
  QStringList history_;
  QString unavailable_;
  int historyIndex_ = 0;
};

} // namespace shapetf::view
