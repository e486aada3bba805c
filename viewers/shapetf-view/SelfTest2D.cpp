#include "SelfTest2D.h"

#include "AutosaveController.h"
#include "CommandPanel.h"
#include "MainWindow.h"
#include "PresetMenu.h"
#include "SelfTestSupport.h"

#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QTabWidget>

#include <cmath>
#include <string>
#include <vector>

namespace shapetf::view {
namespace {

SoTFParams2D* description2D(MainWindow& window) {
  SoTFParams* d = window.network().description();
  return d && d->isOfType(SoTFParams2D::getClassTypeId()) ? static_cast<SoTFParams2D*>(d) : nullptr;
}

void checkPresets2D(MainWindow& window, SoTFParams2D* d, const QString& dir, Checks& check) {
  QMenu* apply = nullptr;
  for (QAction* a : window.menuBar()->actions())
    if (a->menu() && a->text() == QObject::tr("&Presets")) apply = a->menu()->findChild<QMenu*>("applyPreset");
  check(apply != nullptr, "the 2D network has the Presets menu");
  if (!apply || !window.presets()) return;
  d->gradientRange.setValue(0.0f, 800.0f);
  const QImage before = window.grabView();
  for (QAction* a : apply->actions())
    if (a->text() == "CT-Bone") a->trigger();
  settle();
  const SbVec2f range = d->dataRange.getValue();
  check(d->getNumTrapezoids() == 2 && range[0] == -3024.0f && range[1] == 3071.0f &&
            d->getNumGradientRestricted() == 0 && d->gradientRange.getValue() == SbVec2f(0.0f, 800.0f),
        "Apply preset CT-Bone on the 2D TF: 2 primitives over -3024 .. 3071 HU, each over the whole gradient "
        "axis, the gradient range 0 .. 800 HU/mm kept");
  const double changed = meanDifference(before, window.grabView());
  check(changed > 0.5, "the preset applied to the 2D TF changes the image (mean difference " + std::to_string(changed) + ")");

  const QString json = dir + "/preset2d.json";
  QFile::remove(json);
  const bool exported = window.presets()->exportCurrent("paraview", json);
  double distance = 1.0;
  if (exported) {
    const auto presets = shapetf::readParaviewPresets(json.toStdString());
    if (presets.size() == 1) distance = presetDistance(d->toModel1D(), presets[0]);
  }
  check(exported && distance < 1e-5, "a 2D TF with no gradient limits exports as its value axis (ParaView JSON, "
                                     "opacity within " + std::to_string(distance) + " of the LUT's)");

  window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/2d/cta_07_2d.iv");
  const QString refused = dir + "/refused.json";
  QFile::remove(refused);
  check(d->getNumGradientRestricted() == 1 && !window.presets()->exportCurrent("paraview", refused) &&
            !QFile::exists(refused),
        "exporting cta_07_2d.iv (its vessel primitive limited on the gradient axis) is refused, no file written");

  const QString xml = dir + "/box2d.xml";
  QFile f(xml);
  f.open(QIODevice::WriteOnly);
  f.write("<MRML><VolumeProperty name='CT-Box' shade='0' scalarOpacity='8 -1000 0 0 0 0 0.5 1000 0.5'"
          " colorTransfer='8 -1000 1 0 0 1000 1 1 0'/></MRML>\n");
  f.close();
  check(window.presets()->importFile(xml) && d->getNumTrapezoids() == 1 && d->dataRange.getValue()[0] == -1000.0f &&
            d->getNumGradientRestricted() == 0,
        "Import from a Slicer file into the 2D TF: 1 primitive over -1000 .. 1000 HU and the whole gradient axis");
}

void checkCommands2D(MainWindow& window, SoTFParams2D* d, Checks& check) {
  CommandPanel* panel = window.commandPanel();
  const int tab = window.tabs()->indexOf(panel);
  const QString reason = panel->unavailableReason();
  check(!window.tabs()->isTabEnabled(tab) && reason.contains("SoTFParams2D") && window.tabs()->tabToolTip(tab) == reason &&
            !panel->commandLine()->isEnabled(),
        "the Commands tab is off on the 2D TF and says why (" + reason.toStdString() + ")");
  const std::vector<float> before = d->getParameterVector();
  check(!panel->run("make the bone more opaque") && d->getParameterVector() == before,
        "a command on the 2D TF is refused and changes nothing");
}

void checkAutosave2D(MainWindow& window, SoTFParams2D* d, const QString& dir, Checks& check) {
  const QString state = dir + "/autosave2d";
  QDir(state).removeRecursively();
  d->gradientRange.setValue(0.0f, 600.0f);
  const std::vector<float> saved = d->getParameterVector();
  {
    // A session that ends without finish(): as after a crash, its autosave stays.
    AutosaveController first(window, window.network(), false);
    check(first.start(state, false), "the autosave starts on the 2D network");
  }
  QFile file(state + "/autosave.iv");
  const bool holds2D = file.open(QIODevice::ReadOnly) && file.readAll().contains("SoTFParams2D");
  check(holds2D, "the autosave holds the SoTFParams2D");
  window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/2d/cta_01_2d.iv");
  d->gradientRange.setValue(0.0f, 1000.0f);
  check(d->getParameterVector() != saved, "another 2D TF is loaded before the restore");
  AutosaveController second(window, window.network(), false);
  second.start(state, true);
  check(d->getParameterVector() == saved && d->gradientRange.getValue() == SbVec2f(0.0f, 600.0f),
        "restoring the autosave gives the saved 2D TF back, gradient range included");
  second.finish();
  check(!QFile::exists(state + "/autosave.iv"), "a clean end removes the 2D autosave");
}

} // namespace

void checkNetwork2D(MainWindow& window, const QString& dir, Checks& check) {
  SoTFParams2D* d = description2D(window);
  check(d != nullptr, "the network's description is an SoTFParams2D");
  if (!d) return;
  checkPresets2D(window, d, dir, check);
  checkCommands2D(window, d, check);
  checkAutosave2D(window, d, dir, check);
}

} // namespace shapetf::view
