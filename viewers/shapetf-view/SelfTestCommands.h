#pragma once
// The Commands tab's part of `shapetf-view --self-test` (issue 17): the tab lists the tissues of
// the current TF, a typed command changes the named tissue and the image and is one step of the
// editor's undo history, Up recalls it, a command not understood changes nothing, the tissue
// buttons and the per-tissue model sliders act on their tissue only.

#include <QString>

namespace shapetf::view {

class MainWindow;
struct Checks;

/// Runs the checks on `window` (its network must have an SoPCA node); images into `outDir` when set.
void checkCommands(MainWindow& window, const QString& outDir, Checks& check);

} // namespace shapetf::view
