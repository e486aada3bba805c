#pragma once
// shapetf-view's main window: one SoQt render area showing the network (through its viewport
// group: the 3D view and the 2D editor), the editor and PCA panels in a dock, menus for files,
// a progress bar while a volume loads, and every error in the status bar and a dialog.

#include "Network.h"

#include <Inventor/SbBasic.h>

#include <QImage>
#include <QMainWindow>

#include <memory>

#include <string>

class QEvent;
class QLabel;
class QProgressBar;
class QTabWidget;
class SoError;
class SoQtRenderArea;

namespace shapetf::view {

class AutosaveController;
class CommandPanel;
class EditorPanel;
class PcaPanel;
class PresetMenu;

class MainWindow : public QMainWindow {
  Q_OBJECT

public:
  explicit MainWindow(bool interactive);
  ~MainWindow() override;
  MainWindow(const MainWindow&) = delete;
  MainWindow& operator=(const MainWindow&) = delete;

  bool openNetwork(const QString& path);
  bool openVolume(const QString& path);
  bool openTransferFunction(const QString& path);
  bool saveTransferFunction(const QString& path);
  bool saveNetwork(const QString& path);
  bool exportPng(const QString& path);
  /// Keeps the TF and PCA set autosaved in `dir` every 2 s. When the last session there did not
  /// end cleanly, offers its autosave back (restores it without asking when `restoreWithoutAsking`).
  void startAutosave(const QString& dir, bool restoreWithoutAsking);

  /// Renders the scene now and returns the render area's framebuffer (what the user sees).
  QImage grabView();
  /// Saves a picture of the whole window (panels and view) to `path`.
  bool saveWindowShot(const QString& path);

  Network& network() { return network_; }
  PcaPanel* pcaPanel() { return pcaPanel_; }
  CommandPanel* commandPanel() { return commandPanel_; }
  EditorPanel* editorPanel() { return editorPanel_; }
  QTabWidget* tabs() { return tabs_; }
  /// The Presets menu's actions (import, apply, export; docs/interop.md).
  PresetMenu* presets() { return presets_; }
  /// The render area's GL widget (events sent to it reach the scene as the user's would).
  QWidget* viewWidget() const;

  /// Shows `text` in the status bar and, when interactive, in a dialog; also on stderr.
  void showError(const QString& text);
  void showMessage(const QString& text);
  /// The status bar's readout under the mouse: value (HU), voxel index and patient position of
  /// the volume's first visible sample there (VolumeReadout.h); empty off the volume.
  QString pickReadout() const;

protected:
  void closeEvent(QCloseEvent* event) override;
  /// Files dropped on the window: presets (.vp, .xml, .json) are imported, .iv files opened as TF.
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void buildMenus();
  void buildPresetsMenu();
  void bindNetwork();
  bool confirmDiscard(const QString& action);
  void updateTitle();
  static void coinMessage(const SoError* error, void* data);
  // The render area's raw events, before the scene sees them: mouse moves update the readout.
  static SbBool viewEvent(void* data, QEvent* event);
  // Loads (save false) or saves the editor's TF through its tfFile / loadTF / saveTF fields.
  bool runTfFileAction(const QString& path, bool save);

  bool interactive_;
  Network network_;
  SoQtRenderArea* area_ = nullptr;
  EditorPanel* editorPanel_ = nullptr;
  PcaPanel* pcaPanel_ = nullptr;
  CommandPanel* commandPanel_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* volumeLabel_ = nullptr;
  QLabel* pickLabel_ = nullptr;
  void (*oldHandler_)(const SoError*, void*) = nullptr;
  void* oldHandlerData_ = nullptr;
  std::unique_ptr<AutosaveController> autosave_;
  PresetMenu* presets_ = nullptr;
};

} // namespace shapetf::view
