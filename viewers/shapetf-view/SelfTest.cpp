#include "SelfTest.h"

#include "MainWindow.h"
#include "PcaPanel.h"
#include "PresetMenu.h"
#include "SelfTest2D.h"
#include "SelfTestCommands.h"
#include "SelfTestLoading.h"
#include "SelfTestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFExaminer.h>
#include <ShapeTF/nodes/SoTFViewportGroup.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoOrthographicCamera.h>

#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMimeData>
#include <QUrl>
#include <QCheckBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QMouseEvent>
#include <QDir>
#include <QSlider>
#include <QTabWidget>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace shapetf::view {

namespace {

// Largest |LUT alpha - the preset's opacity| over the LUT of `tf`.
bool dropFile(MainWindow& window, const QString& path) {
  QMimeData data;
  data.setUrls({QUrl::fromLocalFile(path)});
  const QPoint at(window.width() / 2, window.height() / 2);
  QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  if (!enter.isAccepted()) return false;
  QDropEvent drop(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  settle();
  return true;
}

// The Presets menu (issue 15): apply a shipped preset, import from a Slicer file, export as
// Slicer/ParaView/VTK, and drops of preset files on the window.
// The parameter vector of the description SoPCA writes (either kind: iv/networks/pca2d.iv's is 2D).
std::vector<float> pcaDescriptionParameters(SoPCA* pca) {
  SoNode* node = pca ? pca->params.getValue() : nullptr;
  if (node && node->isOfType(SoTFParams::getClassTypeId())) return static_cast<SoTFParams*>(node)->getParameterVector();
  return {};
}

void checkPresets(MainWindow& window, const QString& dir, Checks& check) {
  Network& net = window.network();
  SoTFParams* description = net.description();
  SoSFBool* shading = PresetMenu::volumeShading(net.root());
  QMenu* presets = nullptr;
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && a->text() == QObject::tr("&Presets")) presets = a->menu();
  auto* apply = presets ? presets->findChild<QMenu*>("applyPreset") : nullptr;
  check(apply && apply->actions().size() >= 20, "the Presets menu lists the shipped presets (" +
                                                      std::to_string(apply ? apply->actions().size() : 0) + ")");
  if (!apply || !description || !window.presets()) return;
  const QImage before = window.grabView();
  for (QAction* a : apply->actions())
    if (a->text() == "CT-Bone") a->trigger();
  settle();
  const SbVec2f range = description->dataRange.getValue();
  check(range[0] == -3024.0f && range[1] == 3071.0f && description->getNumTrapezoids() == 2,
        "Apply preset CT-Bone loads its 2 primitives over -3024 .. 3071 HU");
  check(shading && shading->getValue(), "CT-Bone's shade 1 turns the volume node's shading on");
  const double changed = meanDifference(before, window.grabView());
  check(changed > 0.5, "the applied preset changes the rendered image (mean difference " + std::to_string(changed) + ")");
  window.saveWindowShot(dir + "/preset-ct-bone.png");

  const QString xml = dir + "/two-presets.xml";
  QFile f(xml);
  f.open(QIODevice::WriteOnly);
  f.write("<MRML><VolumeProperty name='CT-Box' shade='0' scalarOpacity='8 -1000 0 0 0 0 0.5 1000 0.5'"
          " colorTransfer='8 -1000 1 0 0 1000 1 1 0'/><VolumeProperty name='Other' scalarOpacity='4 0 0 1 1'"
          " colorTransfer='4 0 0 0 0'/></MRML>\n");
  f.close();
  check(window.presets()->importFile(xml, "CT-Box") && description->getNumTrapezoids() == 1 &&
            description->dataRange.getValue()[0] == -1000.0f && shading && !shading->getValue(),
        "Import from a Slicer file applies the preset CT-Box (1 primitive, -1000 .. 1000, shading off)");
  check(!window.presets()->importFile(xml) && description->getNumTrapezoids() == 1,
        "importing a file of two presets without a name is refused and changes nothing");

  window.presets()->applyPresetFile(window.presets()->presetsDir() + "/CT-Cardiac3.iv");
  const shapetf::TransferFunction current = description->toModel1D();
  const bool exported = window.presets()->exportCurrent("slicer", dir + "/current.vp") &&
                        window.presets()->exportCurrent("paraview", dir + "/current.json") &&
                        window.presets()->exportCurrent("vtk", dir + "/current.py");
  check(exported, "Export writes the current TF as Slicer .vp, ParaView JSON and a VTK script");
  if (!exported) return;
  try {
    const auto vp = shapetf::readSlicerPresets((dir + "/current.vp").toStdString());
    const auto pv = shapetf::readParaviewPresets((dir + "/current.json").toStdString());
    const double dVp = presetDistance(current, vp[0]), dPv = presetDistance(current, pv[0]);
    char text[160];
    std::snprintf(text, sizeof text, "the exported opacity equals the LUT's (largest difference %.2g in .vp, %.2g in JSON)",
                  dVp, dPv);
    check(dVp < 1e-5 && dPv < 1e-5, text);
  } catch (const std::exception& e) {
    check(false, std::string("the exports read back: ") + e.what());
  }
  description->setFromModel1D(shapetf::TransferFunction{});
  const bool dropped = dropFile(window, dir + "/current.json");
  const shapetf::TransferFunction back = description->toModel1D();
  shapetf::VolumePropertyPreset original;
  for (const auto& b : shapetf::exportPreset(current, "current", {}).opacity) original.opacity.push_back(b);
  const double roundTrip = back.trapezoids.empty() ? 1.0 : presetDistance(back, original);
  check(dropped && back.dataMin == current.dataMin && roundTrip <= 1.0 / 255.0,
        "dropping the exported ParaView JSON on the window imports it (" + std::to_string(back.trapezoids.size()) +
            " primitives, opacity within " + std::to_string(roundTrip) + " of the TF before)");
  QFile bad(dir + "/broken.json");
  bad.open(QIODevice::WriteOnly);
  bad.write("[{\"Name\": \"x\", \"Points\": [0, 0, 0.5");
  bad.close();
  const std::vector<float> kept = description->getParameterVector();
  check(dropFile(window, dir + "/broken.json") && description->getParameterVector() == kept,
        "dropping a malformed JSON file is refused and leaves the TF as it was");
}

} // namespace

int runSelfTest(MainWindow& window, const QString& outDir) {
  Checks check;
  Network& net = window.network();
  SoTFEditorGUI* gui = net.gui();
  SoPCA* pca = net.pca();
  check(gui && net.editor(), "the network has an editor and its GUI node");
  check(pca != nullptr, "the network has an SoPCA node");
  check(net.loader() && net.loader()->getVolume() != nullptr,
        "the volume is loaded (" + std::string(net.loader() ? net.loader()->status.getValue().getString() : "no loader") + ")");
  if (!gui || !pca) return 1;
  settle();

  gui->zoom = 2.0f;
  check(net.editor()->zoom.getValue() == 2.0f, "GUI zoom 2 reaches the editor");
  gui->zoom = 1.0f;
  gui->selected = 1;
  check(net.editor()->selected.getValue() == 1, "GUI selected 1 reaches the editor");
  check(gui->active.getValue() == TRUE, "the editor's state of trapezoid 1 comes back to the GUI node");

  // Keys and a mouse drag over the 3D region reach the examiner, as the user's would.
  auto* camera = dynamic_cast<SoCamera*>(SoNode::getByName("Camera3D"));
  QWidget* view = window.viewWidget();
  check(camera != nullptr && view != nullptr, "the network has a camera named Camera3D and a view");
  if (camera && view) {
    const QPoint over3D(view->width() / 5, view->height() / 2);
    const SbRotation start = camera->orientation.getValue();
    const SbVec3f startPosition = camera->position.getValue();
    QMouseEvent hover(QEvent::MouseMove, over3D, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view, &hover);
    QKeyEvent left(QEvent::KeyPress, Qt::Key_Left, Qt::NoModifier);
    QApplication::sendEvent(view, &left);
    QKeyEvent leftUp(QEvent::KeyRelease, Qt::Key_Left, Qt::NoModifier);
    QApplication::sendEvent(view, &leftUp);
    settle();
    const SbRotation afterKey = camera->orientation.getValue();
    check(!(afterKey == start), "the Left key over the 3D view turns the camera");
    QMouseEvent press(QEvent::MouseButtonPress, over3D, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &press);
    auto* examiner = dynamic_cast<SoTFExaminer*>(SoNode::getByName("Examiner"));
    check(examiner && examiner->interacting.getValue(), "pressing in the 3D view starts an interaction (lower quality)");
    QMouseEvent drag(QEvent::MouseMove, over3D + QPoint(40, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(view, &drag);
    QMouseEvent release(QEvent::MouseButtonRelease, over3D + QPoint(40, 0), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view, &release);
    settle();
    check(!(camera->orientation.getValue() == afterKey), "a mouse drag in the 3D view turns the camera");
    check(examiner && !examiner->interacting.getValue(), "releasing ends the interaction");
    camera->orientation = start; // back to the network's view for the images below
    camera->position = startPosition;

    // The status bar reads the volume under the mouse: HU, voxel and position (VolumeReadout.h).
    QString readout;
    for (int i = 1; i < 20 && !readout.contains(" HU  voxel ("); ++i) {
      QMouseEvent move(QEvent::MouseMove, QPoint(view->width() * i / 40, view->height() / 2), Qt::NoButton, Qt::NoButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view, &move);
      readout = window.pickReadout();
    }
    check(readout.contains(" HU  voxel (") && readout.endsWith(" mm"),
          "hovering the volume shows its HU, voxel and position in the status bar (" + readout.toStdString() + ")");
    QMouseEvent overEditor(QEvent::MouseMove, QPoint(view->width() * 3 / 4, view->height() / 2), Qt::NoButton, Qt::NoButton,
                           Qt::NoModifier);
    QApplication::sendEvent(view, &overEditor);
    check(window.pickReadout().isEmpty(), "over the editor the readout is empty (" + window.pickReadout().toStdString() + ")");
  }

  // A drag in the editor region moves the plateau of the selected vessel trapezoid (its draggers
  // get the events through the viewport group), and the GUI node's undo takes it back.
  auto* layout = dynamic_cast<SoTFViewportGroup*>(SoNode::getByName("Layout"));
  SoTransferEditor* editor = net.editor();
  // The 1D editor's layout: a 2D description is edited on a value x gradient plane.
  if (layout && view && net.description() && net.description()->isOfType(SoTFParams1D::getClassTypeId())) {
    const SbViewportRegion full(short(view->width()), short(view->height()));
    SbViewportRegion region;
    if (layout->getChildViewport(0, full, region)) {
      const SbVec2s origin = region.getViewportOriginPixels();
      const SbVec2s size = region.getViewportSizePixels();
      const SbViewVolume volume = editor->getCamera()->getViewVolume(float(size[0]) / float(size[1]));
      SbVec3f screen;
      volume.projectToScreen(editor->getPartGrabPoint(1, shapetf::TrapezoidPart::Plateau), screen);
      const QPoint at(origin[0] + int(std::lround(screen[0] * size[0])),
                      view->height() - 1 - (origin[1] + int(std::lround(screen[1] * size[1]))));
      const std::vector<float> before = net.description()->getParameterVector();
      QMouseEvent press(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(view, &press);
      for (int step = 1; step <= 4; ++step) {
        QMouseEvent move(QEvent::MouseMove, at + QPoint(0, -10 * step), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
      }
      QMouseEvent release(QEvent::MouseButtonRelease, at + QPoint(0, -40), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
      QApplication::sendEvent(view, &release);
      settle();
      const std::vector<float> after = net.description()->getParameterVector();
      check(after.size() == before.size() && after.size() >= 10 && after[9] > before[9],
            "dragging the vessel plateau up in the editor raises its height (" +
                std::to_string(before.size() >= 10 ? before[9] : -1.0f) + " -> " +
                std::to_string(after.size() >= 10 ? after[9] : -1.0f) + ")");
      gui->undo.touch();
      check(net.description()->getParameterVector() == before, "GUI undo takes the drag back");
    }
  }

  window.tabs()->setCurrentIndex(1);
  const bool opened = window.pcaPanel()->openSliders();
  check(opened, "Apply opens the sliders (" + std::to_string(pca->numEigenvectors.getValue()) + " kept of " +
                    std::to_string(pca->numTFs.getValue()) + " TFs)");
  QSlider* slider = window.pcaPanel()->slider(0);
  check(slider != nullptr, "there is a slider for the first eigenvector");
  if (!slider) return 1;

  slider->setValue(slider->minimum() + (slider->maximum() - slider->minimum()) / 10);
  settle();
  const std::vector<float> tfA = pcaDescriptionParameters(pca);
  const QImage a = window.grabView();
  slider->setValue(slider->minimum() + (slider->maximum() - slider->minimum()) * 9 / 10);
  settle();
  const std::vector<float> tfB = pcaDescriptionParameters(pca);
  const QImage b = window.grabView();

  check(pca->sliders.getNum() > 0 && std::fabs(pca->sliders[0] - 0.9f) < 1e-3f, "the slider widget sets SoPCA.sliders[0] = 0.9");
  check(tfA.size() == tfB.size() && tfA != tfB, "the slider move changes the TF (" + std::to_string(tfA.size()) + " parameters)");
  check(!a.isNull() && a.width() > 0, "the view renders (" + std::to_string(a.width()) + " x " + std::to_string(a.height()) + ")");
  const double lit = litShare(b);
  check(lit > 0.01, "the volume is visible in the 3D view (" + std::to_string(lit * 100.0) + "% of its pixels lit)");
  const double diff = meanDifference(a, b);
  check(diff > 0.5, "the slider move changes the rendered image (mean difference " + std::to_string(diff) + " of 255)");

  window.pcaPanel()->slider(0)->setValue(slider->maximum() / 2);
  settle();
  check(net.description() != nullptr, "the network has a TF description");
  if (!net.description()) return 1;
  if (!net.description()->isOfType(SoTFParams1D::getClassTypeId())) {
    // A 2D network (pca2d.iv): Save and Open TF, the presets (as 2D forms), the Commands tab (off)
    // and the autosave on the SoTFParams2D.
    const QString dir2D = outDir.isEmpty() ? QDir::tempPath() + "/shapetf-view-self-test-2d" : outDir;
    QDir().mkpath(dir2D);
    const std::vector<float> saved2D = pcaDescriptionParameters(pca);
    check(window.saveTransferFunction(dir2D + "/tf2d.iv") && gui->modified.getValue() == FALSE,
          "Save TF writes the 2D TF and clears the unsaved-changes flag");
    check(window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/2d/cta_07_2d.iv") &&
              pcaDescriptionParameters(pca) != saved2D,
          "Open TF loads cta_07_2d.iv into the 2D description");
    check(window.openTransferFunction(dir2D + "/tf2d.iv") && pcaDescriptionParameters(pca) == saved2D,
          "Open TF of the saved 2D file gives the saved TF back");
    checkNetwork2D(window, dir2D, check);
    std::printf("%s: %d check(s) failed\n", check.failed ? "FAILED" : "PASSED", check.failed);
    return check.failed ? 1 : 0;
  }

  // The File menu's actions: save and reopen the network, save and load a TF, export the view.
  const QString dir = outDir.isEmpty() ? QDir::tempPath() + "/shapetf-view-self-test" : outDir;
  QDir().mkpath(dir);
  check(gui->modified.getValue() == TRUE, "the slider edits count as unsaved TF changes");
  check(window.saveTransferFunction(dir + "/tf.iv") && gui->modified.getValue() == FALSE,
        "Save TF writes the TF and clears the unsaved-changes flag");
  const std::vector<float> saved = net.description()->getParameterVector();
  check(window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/cta_05.iv") &&
            net.description()->getParameterVector() != saved,
        "Open TF loads cta_05.iv into the editor");
  check(window.openTransferFunction(dir + "/tf.iv") && net.description()->getParameterVector() == saved,
        "Open TF of the saved file gives the saved TF back");
  check(!window.openTransferFunction(dir + "/no-such-tf.iv") && net.description()->getParameterVector() == saved,
        "Open TF of a missing file is refused and changes nothing");
  check(window.exportPng(dir + "/export.png") && !QImage(dir + "/export.png").isNull(), "Export PNG writes the view");
  check(window.saveNetwork(dir + "/network.iv"), "Save network writes the whole network");
  Network reopened;
  std::string error;
  const bool again = reopened.open((dir + "/network.iv").toStdString(), &error);
  check(again && reopened.pca() && reopened.pca()->numTFs.getValue() == 12 && reopened.gui() &&
            reopened.description() && reopened.description()->getParameterVector() == saved,
        "the saved network reads back with its PCA model and TF" + (again ? std::string() : ": " + error));
  checkPresets(window, dir, check);
  checkCommands(window, outDir, check);
  if (!outDir.isEmpty()) {
    QDir().mkpath(outDir);
    a.save(outDir + "/selftest-slider-0.1.png");
    b.save(outDir + "/selftest-slider-0.9.png");
    window.saveWindowShot(outDir + "/selftest-window.png");
  }
  checkBackgroundLoad(window, outDir.isEmpty() ? QDir::tempPath() + "/shapetf-view-selftest" : outDir,
                      [&](bool ok, const std::string& what) { check(ok, what); });
  std::printf("%s: %d check(s) failed\n", check.failed ? "FAILED" : "PASSED", check.failed);
  return check.failed ? 1 : 0;
}

} // namespace shapetf::view
