#pragma once
// `shapetf-view --self-test`: drives the opened application through the same fields a panel or a
// script uses (SoTFEditorGUI, SoPCA) and checks what the user would see: the editor follows the GUI
// node, the PCA sliders open, and moving a slider changes the TF and the rendered image. Prints
// each check and returns the process exit code (0 all passed, 1 a check failed).

#include <QString>

namespace shapetf::view {

class MainWindow;

int runSelfTest(MainWindow& window, const QString& outDir);

} // namespace shapetf::view
