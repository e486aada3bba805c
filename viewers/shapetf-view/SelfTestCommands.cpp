#include "SelfTestCommands.h"

#include "CommandPanel.h"
#include "MainWindow.h"
#include "SelfTestSupport.h"

#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSlider>
#include <QTabWidget>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace shapetf::view {
namespace {

/// The Edit menu's action called `text`; a do-nothing action (whose trigger changes nothing, so
/// the check after it fails) when the menu lacks it.
QAction* editAction(MainWindow& window, const QString& text) {
  for (QAction* menu : window.menuBar()->actions()) {
    if (!menu->menu()) continue;
    for (QAction* a : menu->menu()->actions())
      if (a->text() == text) return a;
  }
  static QAction missing(nullptr);
  return &missing;
}

} // namespace

void checkCommands(MainWindow& window, const QString& outDir, Checks& check) {
  Network& net = window.network();
  SoPCA* pca = net.pca();
  // The Commands tab: a typed command changes the named tissue and the image; history; buttons.
  check(window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/cta_05.iv"),
        "Open TF loads the named cta_05.iv for the commands");
  settle();
  CommandPanel* commands = window.commandPanel();
  window.tabs()->setCurrentWidget(commands);
  settle();
  check(commands->tissues() == std::vector<std::string>{"bone", "vessels"},
        "the Commands tab lists the tissues of the TF (bone, vessels)");
  check(commands->perTissueBox()->isChecked() && commands->tissueSlider("vessels") != nullptr &&
            commands->tissueSlider("bone") == nullptr,
        "the network's own per-tissue models (pca.iv names its TFs' tissues) give the vessels a slider (" +
            std::string(pca->tissueStatus.getValue().getString()) + ")");
  SoTrapezoid* vessels = net.description()->getTrapezoid(1);
  const float heightBefore = vessels ? vessels->height.getValue() : -1.0f;
  const QImage beforeCommand = window.grabView();
  const std::vector<float> beforeParameters = net.description()->getParameterVector();
  QLineEdit* line = commands->commandLine();
  line->setFocus();
  line->setText("make the arteries much more opaque");
  QKeyEvent enter(QEvent::KeyPress, Qt::Key_Return, Qt::NoModifier);
  QApplication::sendEvent(line, &enter);
  settle();
  const float expected = heightBefore + 0.5f * (1.0f - heightBefore);
  check(vessels && std::fabs(vessels->height.getValue() - expected) < 1e-5f,
        "typing \"make the arteries much more opaque\" raises the vessel height " + std::to_string(heightBefore) +
            " -> " + std::to_string(vessels ? vessels->height.getValue() : -1.0f) + " (expected " +
            std::to_string(expected) + ")");
  const QImage afterCommand = window.grabView();
  const double commandDiff = meanDifference(beforeCommand, afterCommand);
  check(commandDiff > 0.2, "the command changes the rendered image (mean difference " + std::to_string(commandDiff) + " of 255)");
  check(line->text().isEmpty() && commands->history().size() == 1, "the command line clears and keeps the command in its history");
  // The command is one step of the editor's history: Edit > Undo (Ctrl+Z) restores the whole TF.
  const std::vector<float> commanded = net.description()->getParameterVector();
  editAction(window, "&Undo")->trigger();
  settle();
  check(net.description()->getParameterVector() == beforeParameters,
        "one Edit > Undo restores the whole TF before the command");
  editAction(window, "&Redo")->trigger();
  settle();
  check(net.description()->getParameterVector() == commanded, "Edit > Redo applies the command again");
  QKeyEvent up(QEvent::KeyPress, Qt::Key_Up, Qt::NoModifier);
  QApplication::sendEvent(line, &up);
  check(line->text() == "make the arteries much more opaque", "Up recalls the last command");
  line->setText("make the vessels glow");
  QApplication::sendEvent(line, &enter);
  settle();
  check(vessels && vessels->height.getValue() == expected && commands->statusLabel()->text().contains("not understood"),
        "a command that is not understood changes nothing and says so");
  QPushButton* sharper = commands->button("vessels", "Sharper");
  const float slopeBefore = vessels ? vessels->upperLeft.getValue() - vessels->lowerLeft.getValue() : 0.0f;
  if (sharper) sharper->click();
  settle();
  check(sharper && vessels && vessels->upperLeft.getValue() - vessels->lowerLeft.getValue() < slopeBefore,
        "the vessels' Sharper button narrows their slopes");
  // Per-tissue sliders: store three named TFs, fit per-tissue models, move the vessels' slider.
  pca->clearAll.touch();
  for (const char* file : {"cta_01.iv", "cta_02.iv", "cta_07.iv"}) {
    window.openTransferFunction(QString(SHAPETF_VIEW_SOURCE_NETWORKS) + "/../tf/" + file);
    pca->save.touch();
  }
  settle();
  commands->perTissueBox()->setChecked(true);
  settle();
  QSlider* vesselSlider = commands->tissueSlider("vessels");
  check(vesselSlider != nullptr && commands->tissueSlider("bone") == nullptr,
        "with per-tissue models the vessels get a slider, the constant bone none (" +
            std::string(pca->tissueStatus.getValue().getString()) + ")");
  if (vesselSlider) {
    const std::vector<float> beforeSlider = net.description()->getParameterVector();
    vesselSlider->setValue(vesselSlider->maximum());
    settle();
    const std::vector<float> afterSlider = net.description()->getParameterVector();
    check(afterSlider.size() == 10 && std::equal(afterSlider.begin(), afterSlider.begin() + 5, beforeSlider.begin()) &&
              !std::equal(afterSlider.begin() + 5, afterSlider.end(), beforeSlider.begin() + 5),
          "the vessels' model slider moves the vessel trapezoid only");
  }
  if (!outDir.isEmpty()) {
    beforeCommand.save(outDir + "/selftest-command-before.png");
    afterCommand.save(outDir + "/selftest-command-after.png");
  }
}

} // namespace shapetf::view
