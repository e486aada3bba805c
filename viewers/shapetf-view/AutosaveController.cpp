#include "AutosaveController.h"

#include "MainWindow.h"

#include <ShapeTF/nodes/SessionAutosave.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <QMessageBox>
#include <QTimer>

#include <cstdio>

namespace shapetf::view {

AutosaveController::AutosaveController(MainWindow& window, Network& network, bool interactive)
    : window_(window), network_(network), interactive_(interactive) {}

AutosaveController::~AutosaveController() = default;

bool AutosaveController::start(const QString& dir, bool restoreWithoutAsking) {
  autosave_ = std::make_unique<ShapeTF::SessionAutosave>(dir.toStdString());
  if (autosave_->hasRecovery()) {
    const bool restoreIt =
        restoreWithoutAsking ||
        (interactive_ &&
         QMessageBox::question(&window_, MainWindow::tr("Restore the autosave?"),
                               MainWindow::tr("ShapeTF did not end cleanly last time. Restore the transfer "
                                              "function and the PCA set it was working on?")) == QMessageBox::Yes);
    if (restoreIt) restore();
  }
  std::string error;
  if (!autosave_->begin(&error)) {
    window_.showError(MainWindow::tr("Autosave is off: %1").arg(QString::fromStdString(error)));
    autosave_.reset();
    return false;
  }
  timer_ = std::make_unique<QTimer>();
  QObject::connect(timer_.get(), &QTimer::timeout, &window_, [this] { saveNow(); });
  timer_->start(2000);
  saveNow();
  return true;
}

void AutosaveController::finish() {
  timer_.reset();
  if (autosave_) autosave_->finish();
}

void AutosaveController::saveNow() {
  std::string error;
  if (autosave_ && !autosave_->save(network_.description(), network_.pca(), &error)) {
    window_.showMessage(MainWindow::tr("Autosave failed: %1").arg(QString::fromStdString(error)));
  }
}

void AutosaveController::restore() {
  SoTFParams* tf = nullptr;
  SoPCA* pca = nullptr;
  std::string error;
  if (!autosave_->readRecovery(&tf, &pca, &error)) {
    window_.showError(MainWindow::tr("The autosave could not be read: %1").arg(QString::fromStdString(error)));
    return;
  }
  SoTFParams* description = network_.description();
  if (pca && network_.pca()) {
    // The PCA's stored TFs and model; it keeps pointing at the network's own description, into
    // which the saved one is copied below.
    SoNode* own = network_.pca()->params.getValue();
    if (own) own->ref();
    network_.pca()->copyFieldValues(pca);
    network_.pca()->params = own;
    if (own) own->unrefNoDelete();
  }
  // A saved description of the other kind (another network) is converted: a 2D one gives its value
  // axis, a 1D one its 2D form over the network's gradient range.
  if (tf && description) description->copyValuesFrom(*tf);
  if (tf) tf->unref();
  if (pca) pca->unref();
  window_.showMessage(MainWindow::tr("Restored the autosave of the last session"));
  std::fprintf(stderr, "shapetf-view: Restored the autosave of the last session (%s)\n",
               autosave_->autosavePath().c_str());
}

} // namespace shapetf::view
