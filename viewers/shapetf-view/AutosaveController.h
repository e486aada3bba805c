#pragma once
// shapetf-view's autosave (MainWindow::startAutosave): the network's TF and PCA set saved every
// 2 s through ShapeTF::SessionAutosave, and the offer to restore them when the last session in
// the folder did not end cleanly.

#include <QString>

#include <memory>

class QTimer;
namespace ShapeTF {
class SessionAutosave;
}

namespace shapetf::view {

class MainWindow;
class Network;

class AutosaveController {
public:
  /// Messages and questions go through `window`; `interactive` allows dialogs.
  AutosaveController(MainWindow& window, Network& network, bool interactive);
  ~AutosaveController();
  AutosaveController(const AutosaveController&) = delete;
  AutosaveController& operator=(const AutosaveController&) = delete;

  /// Offers the recovery of `dir` (restores it without asking when `restoreWithoutAsking`), then
  /// saves now and every 2 s. False, with the error shown, when the folder cannot be used.
  bool start(const QString& dir, bool restoreWithoutAsking);
  /// A clean end: nothing to offer at the next start.
  void finish();

private:
  void saveNow();
  void restore();

  MainWindow& window_;
  Network& network_;
  bool interactive_;
  std::unique_ptr<ShapeTF::SessionAutosave> autosave_;
  std::unique_ptr<QTimer> timer_;
};

} // namespace shapetf::view
