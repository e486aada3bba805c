#pragma once
// The PCA node's panel (thesis 6.3, Figure 6.2): page A manages the stored TFs (Number and
// Parameter counts, save, clearAll, rename, remove, a combo box that applies a stored TF, Apply);
// page B has one slider per kept eigenvector with its share of the variance, and Perform returns to
// page A. Every control reads or writes a field of the SoPCA node; a sensor keeps them current.

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QStackedWidget;
class QVBoxLayout;
class SoNodeSensor;
class SoPCA;
class SoSensor;

namespace shapetf::view {

class PcaPanel : public QWidget {
  Q_OBJECT

public:
  explicit PcaPanel(QWidget* parent = nullptr);
  ~PcaPanel() override;
  PcaPanel(const PcaPanel&) = delete;
  PcaPanel& operator=(const PcaPanel&) = delete;

  /// Binds the panel to `pca` (NULL: the panel says the network has no PCA node).
  void bind(SoPCA* pca);

  /// Page B with the sliders is shown (after Apply, until Perform).
  bool showingSliders() const;
  /// Opens page B (what the Apply button does); false when fewer than two TFs are stored.
  bool openSliders();
  /// The slider of eigenvector `index` (NULL when there is none); for scripted runs.
  QSlider* slider(int index) const;

signals:
  void problem(const QString& message);
  void message(const QString& message);

private:
  static void changed(void* data, SoSensor* sensor);
  void refresh();
  void rebuildSliders();
  void act(const char* what, const std::function<void()>& action);
  void sliderMoved(int index, int value);
  void perform();

  SoPCA* pca_ = nullptr;
  SoNodeSensor* sensor_ = nullptr;
  bool refreshing_ = false;

  QStackedWidget* pages_ = nullptr;
  QLabel* number_ = nullptr;
  QLabel* parameters_ = nullptr;
  QLabel* components_ = nullptr;
  QComboBox* stored_ = nullptr;
  QLineEdit* newName_ = nullptr;
  QPushButton* apply_ = nullptr;
  QLabel* status_ = nullptr;
  QVBoxLayout* sliderLayout_ = nullptr;
  std::vector<QSlider*> sliders_;
  std::vector<QLabel*> sliderValues_;
};

} // namespace shapetf::view
