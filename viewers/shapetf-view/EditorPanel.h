#pragma once
// The TF editor's panel (thesis 4.1.2, the SoRadTFEEditorGUI panel): every control reads and writes
// a field of one SoTFEditorGUI node, and a sensor on that node brings the controls up to date after
// any change (from the 2D view, a script or a file), so panel, scripts and tests share the fields.

#include <QWidget>

#include <array>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QToolButton;
class SoFieldSensor;
class SoNodeSensor;
class SoSensor;
class SoTFEditorGUI;

namespace shapetf::view {

class EditorPanel : public QWidget {
  Q_OBJECT

public:
  explicit EditorPanel(QWidget* parent = nullptr);
  ~EditorPanel() override;
  EditorPanel(const EditorPanel&) = delete;
  EditorPanel& operator=(const EditorPanel&) = delete;

  /// Binds the panel to `gui` (NULL: disabled). The editor's read-out (value and opacity under
  /// the pointer, the dragged part's values: SoTFEditorGUI::readout) is shown in the status bar
  /// of the main window the panel is in.
  void bind(SoTFEditorGUI* gui);

signals:
  /// A command reported a problem in the GUI node's status (shown by the main window).
  void problem(const QString& message);
  void message(const QString& message);

private:
  static void changed(void* data, SoSensor* sensor);
  static void readoutChanged(void* data, SoSensor* sensor);
  void refreshColorBarTable();
  void refresh();
  void pickColor(int anchor);
  void addColorBarEntry();
  void removeColorBarEntry();
  void colorBarCellEdited(int row, int column);
  void pickColorBarColor(int row);
  void loadColorBar();
  void saveColorBar();
  void runCommand(const std::function<void()>& command);
  QWidget* makePrimitiveBox();
  QWidget* makeViewBox();
  QWidget* makeColorBarBox();

  SoTFEditorGUI* gui_ = nullptr;
  SoNodeSensor* sensor_ = nullptr;
  SoFieldSensor* readoutSensor_ = nullptr;
  QLabel* readout_ = nullptr; // in the main window's status bar
  std::vector<float> shownPositions_; // the colourbar table's contents, rebuilt only when they change
  std::vector<unsigned> shownColors_;
  bool refreshing_ = false;

  QLabel* selection_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QCheckBox* ramp_ = nullptr;
  QCheckBox* active_ = nullptr;
  QCheckBox* globalColors_ = nullptr;
  std::array<QToolButton*, 6> anchors_{};
  QPushButton* undo_ = nullptr;
  QPushButton* redo_ = nullptr;
  QComboBox* units_ = nullptr;
  QSlider* zoom_ = nullptr;
  QLabel* zoomLabel_ = nullptr;
  QSlider* scroll_ = nullptr;
  QCheckBox* logHistogram_ = nullptr;
  QCheckBox* showBar_ = nullptr;
  QCheckBox* modulate_ = nullptr;
  QTableWidget* bar_ = nullptr;
};

} // namespace shapetf::view
