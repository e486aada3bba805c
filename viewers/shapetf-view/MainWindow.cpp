#include "MainWindow.h"

#include "AutosaveController.h"
#include "EditorPanel.h"
#include "CommandPanel.h"
#include "PcaPanel.h"
#include "PresetMenu.h"
#include "VolumeReadout.h"

#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams.h>

#include <Inventor/Qt/SoQtRenderArea.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>

#include <QApplication>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QUrl>
#include <QDockWidget>
#include <QFileDialog>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>
#include <QGLWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QScrollArea>
#include <QStatusBar>
#include <QTabWidget>

#include <cstdio>

namespace shapetf::view {

MainWindow::MainWindow(bool interactive) : interactive_(interactive) {
  setWindowTitle("ShapeTF");
  auto* central = new QWidget;
  setCentralWidget(central);
  area_ = new SoQtRenderArea(central, "view", TRUE);
  area_->setBackgroundColor(SbColor(0.08f, 0.09f, 0.11f));
  central->setMinimumSize(640, 480);

  editorPanel_ = new EditorPanel;
  pcaPanel_ = new PcaPanel;
  tabs_ = new QTabWidget;
  auto* scroll = new QScrollArea;
  scroll->setWidget(editorPanel_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  tabs_->addTab(scroll, tr("Editor"));
  tabs_->addTab(pcaPanel_, tr("PCA"));
  commandPanel_ = new CommandPanel;
  tabs_->addTab(commandPanel_, tr("Commands"));
  connect(commandPanel_, &CommandPanel::message, this, &MainWindow::showMessage);
  auto* dock = new QDockWidget(tr("Transfer function"));
  dock->setObjectName("panels");
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  dock->setWidget(tabs_);
  tabs_->setMaximumHeight(290); // the view gets the rest of the height
  addDockWidget(Qt::BottomDockWidgetArea, dock);
  connect(editorPanel_, &EditorPanel::problem, this, &MainWindow::showError);
  connect(editorPanel_, &EditorPanel::message, this, &MainWindow::showMessage);
  connect(pcaPanel_, &PcaPanel::problem, this, &MainWindow::showError);
  connect(pcaPanel_, &PcaPanel::message, this, &MainWindow::showMessage);

  progress_ = new QProgressBar;
  progress_->setMaximumWidth(180);
  progress_->setRange(0, 100);
  progress_->setVisible(false);
  volumeLabel_ = new QLabel;
  pickLabel_ = new QLabel;
  pickLabel_->setObjectName("pickReadout");
  statusBar()->addPermanentWidget(pickLabel_);
  statusBar()->addPermanentWidget(volumeLabel_);
  statusBar()->addPermanentWidget(progress_);
  area_->setEventCallback(&MainWindow::viewEvent, this);
  buildMenus();
  buildPresetsMenu();
  oldHandler_ = SoDebugError::getHandlerCallback();
  oldHandlerData_ = SoDebugError::getHandlerData();
  SoDebugError::setHandlerCallback(&MainWindow::coinMessage, this);
  resize(1280, 860);
}

MainWindow::~MainWindow() {
  // A clean end: nothing to offer at the next start.
  if (autosave_) autosave_->finish();
  SoDebugError::setHandlerCallback(oldHandler_, oldHandlerData_);
  area_->setSceneGraph(nullptr);
  delete area_;
}

void MainWindow::coinMessage(const SoError* error, void* data) {
  const QString text = QString::fromUtf8(error->getDebugString().getString());
  std::fprintf(stderr, "%s\n", text.toUtf8().constData());
  static_cast<MainWindow*>(data)->statusBar()->showMessage(text.section('\n', 0, 0).left(200), 8000);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("Open &network..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open network"), QString(), tr("Inventor files (*.iv)"));
    if (!f.isEmpty() && confirmDiscard(tr("open another network"))) openNetwork(f);
  }, QKeySequence::Open);
  file->addAction(tr("Save network &as..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save network"), QString(), tr("Inventor files (*.iv)"));
    if (!f.isEmpty()) saveNetwork(f);
  });
  file->addSeparator();
  file->addAction(tr("Open &volume..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open volume"), QString(),
                                                   tr("Volumes (*.raw *.gz *.nrrd *.nhdr *.nii *.dcm);;All files (*)"));
    if (!f.isEmpty()) openVolume(f);
  });
  file->addAction(tr("Use the built-in &phantom"), this, [this] { openVolume(QString()); });
  file->addAction(tr("&Cancel loading"), this, [this] { if (network_.loader()) network_.loader()->cancel.touch(); });
  file->addSeparator();
  file->addAction(tr("Open &TF..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open transfer function"), QString(), tr("Inventor files (*.iv)"));
    if (!f.isEmpty() && confirmDiscard(tr("load another TF"))) openTransferFunction(f);
  });
  file->addAction(tr("&Save TF..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save transfer function"), QString(), tr("Inventor files (*.iv)"));
    if (!f.isEmpty()) saveTransferFunction(f);
  }, QKeySequence::Save);
  file->addAction(tr("&Export PNG..."), this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Export image"), QString(), tr("PNG images (*.png)"));
    if (!f.isEmpty()) exportPng(f);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(tr("&Undo"), this, [this] { if (network_.gui()) network_.gui()->undo.touch(); }, QKeySequence::Undo);
  edit->addAction(tr("&Redo"), this, [this] { if (network_.gui()) network_.gui()->redo.touch(); }, QKeySequence::Redo);
  edit->addAction(tr("&Add trapezoid"), this, [this] { if (network_.gui()) network_.gui()->addTrapezoid.touch(); });
}

void MainWindow::showError(const QString& text) {
  std::fprintf(stderr, "shapetf-view: %s\n", text.toUtf8().constData());
  statusBar()->showMessage(text, 15000);
  if (interactive_) QMessageBox::warning(this, tr("ShapeTF"), text);
}

void MainWindow::showMessage(const QString& text) { statusBar()->showMessage(text, 8000); }

bool MainWindow::openNetwork(const QString& path) {
  std::string error;
  if (!network_.open(path.toStdString(), &error)) {
    showError(tr("Could not open the network: %1").arg(QString::fromStdString(error)));
    return false;
  }
  bindNetwork();
  showMessage(tr("Opened %1").arg(path));
  return true;
}

void MainWindow::bindNetwork() {
  // Start with the last primitive selected, so that the panel shows its properties at once.
  SoTFEditorGUI* gui = network_.gui();
  SoTFParams* tf = network_.description();
  if (gui && tf && gui->selected.getValue() < 0 && tf->getNumTrapezoids() > 0) gui->selected = tf->getNumTrapezoids() - 1;
  area_->setSceneGraph(network_.root());
  editorPanel_->bind(network_.gui());
  pcaPanel_->bind(network_.pca());
  commandPanel_->bind(network_.description(), network_.pca());
  // A 2D TF takes no commands: the tab is disabled, and its label and tooltip say why.
  const int commandsTab = tabs_->indexOf(commandPanel_);
  const QString reason = commandPanel_->unavailableReason();
  tabs_->setTabEnabled(commandsTab, reason.isEmpty());
  tabs_->setTabText(commandsTab, reason.isEmpty() ? tr("Commands") : tr("Commands (1D TFs only)"));
  tabs_->setTabToolTip(commandsTab, reason);
  if (SoLoadRaw* loader = network_.loader()) {
    const std::string file = loader->fileName.getValue().getString();
    volumeLabel_->setText(file.empty() ? tr("Volume: built-in phantom") : tr("Volume: %1").arg(QFileInfo(QString::fromStdString(file)).fileName()));
  } else {
    volumeLabel_->setText(tr("No volume loader"));
  }
  updateTitle();
}

void MainWindow::updateTitle() {
  setWindowTitle(tr("ShapeTF - %1").arg(QFileInfo(QString::fromStdString(network_.path())).fileName()));
}

bool MainWindow::openVolume(const QString& path) {
  SoLoadRaw* loader = network_.loader();
  // Interactive sessions load on the loader's worker thread: the view stays live meanwhile.
  if (interactive_ && loader && loader->asynchronous.getValue()) {
    progress_->setValue(0);
    progress_->setVisible(true);
    showMessage(tr("Loading %1 (File > Cancel loading stops it)").arg(path.isEmpty() ? tr("the phantom") : path));
    const auto done = [this, path](bool ok, const std::string& message) {
      // Out of Coin's sensor callback first: a message box runs an event loop of its own.
      QTimer::singleShot(0, this, [this, path, ok, message] {
        progress_->setVisible(false);
        if (!ok) {
          showError(tr("Could not load the volume: %1").arg(QString::fromStdString(message)));
          return;
        }
        bindNetwork();
        showMessage(path.isEmpty() ? tr("Showing the built-in phantom") : tr("Loaded %1").arg(path));
      });
    };
    std::string error;
    if (network_.setVolumeInBackground(path.toStdString(), [this](float f) { progress_->setValue(int(f * 100.0f)); },
                                       done, &error))
      return true;
    progress_->setVisible(false);
    showError(tr("Could not load the volume: %1").arg(QString::fromStdString(error)));
    return false;
  }
  if (loader) {
    progress_->setValue(0);
    progress_->setVisible(true);
    loader->setProgressCallback([this](float fraction) {
      progress_->setValue(int(fraction * 100.0f));
      QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
      return true;
    });
    QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  }
  std::string error;
  const bool ok = network_.setVolume(path.toStdString(), &error);
  if (loader) loader->setProgressCallback({});
  progress_->setVisible(false);
  if (!ok) {
    showError(tr("Could not load the volume: %1").arg(QString::fromStdString(error)));
    return false;
  }
  bindNetwork();
  showMessage(path.isEmpty() ? tr("Showing the built-in phantom") : tr("Loaded %1").arg(path));
  return true;
}

bool MainWindow::runTfFileAction(const QString& path, bool save) {
  SoTFEditorGUI* gui = network_.gui();
  if (!gui) return false;
  gui->tfFile = path.toStdString().c_str();
  (save ? gui->saveTF : gui->loadTF).touch();
  const QString status = QString::fromUtf8(gui->status.getValue().getString());
  if (gui->failed.getValue()) {
    showError(status);
    return false;
  }
  showMessage(status);
  return true;
}

bool MainWindow::openTransferFunction(const QString& path) { return runTfFileAction(path, false); }

bool MainWindow::saveTransferFunction(const QString& path) { return runTfFileAction(path, true); }

bool MainWindow::saveNetwork(const QString& path) {
  std::string error;
  if (!network_.save(path.toStdString(), &error)) {
    showError(tr("Could not save the network: %1").arg(QString::fromStdString(error)));
    return false;
  }
  showMessage(tr("Saved the network to %1").arg(path));
  return true;
}

QWidget* MainWindow::viewWidget() const { return area_->getGLWidget(); }

QString MainWindow::pickReadout() const { return pickLabel_->text(); }

SbBool MainWindow::viewEvent(void* data, QEvent* event) {
  auto* self = static_cast<MainWindow*>(data);
  if (event->type() == QEvent::Leave) self->pickLabel_->clear();
  if (event->type() != QEvent::MouseMove) return FALSE; // the scene handles the event as well
  const QPoint at = static_cast<QMouseEvent*>(event)->pos();
  const SbViewportRegion& viewport = self->area_->getViewportRegion();
  const SbVec2s size = viewport.getWindowSize();
  const SbVec2s pixel(short(at.x()), short(size[1] - 1 - at.y()));
  self->pickLabel_->setText(QString::fromStdString(volumeReadoutAt(self->network_.root(), viewport, pixel)));
  return FALSE;
}

QImage MainWindow::grabView() {
  auto* gl = qobject_cast<QGLWidget*>(area_->getGLWidget());
  if (!gl) return QImage();
  area_->render();
  return gl->grabFrameBuffer();
}

namespace {
// PNGs go to a temporary beside the target and replace it only when complete (QSaveFile), like
// every other file ShapeTF writes: a failed export keeps the old image.
bool savePngAtomically(const QImage& image, const QString& path) {
  QSaveFile file(path);
  return file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit();
}
} // namespace

bool MainWindow::exportPng(const QString& path) {
  const QImage image = grabView();
  if (image.isNull() || !savePngAtomically(image, path)) {
    showError(tr("Could not write %1").arg(path));
    return false;
  }
  showMessage(tr("Exported %1 (%2 x %3)").arg(path).arg(image.width()).arg(image.height()));
  return true;
}

bool MainWindow::saveWindowShot(const QString& path) {
  // The GL part of a window grab comes back empty on some X servers: paint the framebuffer in.
  QPixmap shot = grab();
  const QImage view = grabView();
  if (!view.isNull()) {
    QPainter painter(&shot);
    const QPoint at = area_->getGLWidget()->mapTo(this, QPoint(0, 0));
    painter.drawImage(at, view);
  }
  return savePngAtomically(shot.toImage(), path);
}

bool MainWindow::confirmDiscard(const QString& action) {
  SoTFEditorGUI* gui = network_.gui();
  if (!interactive_ || !gui || !gui->modified.getValue()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved transfer function"),
      tr("The transfer function has changes that are not saved. Save them before you %1?").arg(action),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  const QString f = QFileDialog::getSaveFileName(this, tr("Save transfer function"), QString(), tr("Inventor files (*.iv)"));
  return !f.isEmpty() && saveTransferFunction(f);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (confirmDiscard(tr("quit"))) event->accept();
  else event->ignore();
}

void MainWindow::startAutosave(const QString& dir, bool restoreWithoutAsking) {
  autosave_ = std::make_unique<AutosaveController>(*this, network_, interactive_);
  if (!autosave_->start(dir, restoreWithoutAsking)) autosave_.reset();
}

void MainWindow::buildPresetsMenu() {
  QString dir = QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../presets";
  if (!QFileInfo::exists(dir)) dir = QString(SHAPETF_VIEW_INSTALLED_NETWORKS) + "/../presets";
  presets_ = new PresetMenu(*this, menuBar()->addMenu(tr("&Presets")), QDir::cleanPath(dir), interactive_);
  setAcceptDrops(true);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (PresetMenu::isPresetFile(path) || path.endsWith(".iv", Qt::CaseInsensitive)) {
      event->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty()) return;
  const QString path = urls.front().toLocalFile();
  if (PresetMenu::isPresetFile(path)) {
    presets_->importFile(path);
  } else if (path.endsWith(".iv", Qt::CaseInsensitive) && confirmDiscard(tr("load another TF"))) {
    openTransferFunction(path);
  } else {
    showError(tr("%1 is not a preset (.vp, .xml, .json) or TF (.iv) file").arg(path));
  }
  event->acceptProposedAction();
}

} // namespace shapetf::view
