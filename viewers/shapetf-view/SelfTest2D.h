#pragma once
// The 2D network's part of `shapetf-view --self-test` (iv/networks/pca2d.iv, an SoTFParams2D):
// the Presets menu applies and imports 1D presets as their 2D form over the description's gradient
// range and exports the TF only where that is exact, the Commands tab is off with its reason, and
// the autosave saves and restores the 2D description.

#include <QString>

namespace shapetf::view {

class MainWindow;
struct Checks;

/// Runs the checks on `window`, whose network's description must be 2D; files go into `dir`.
void checkNetwork2D(MainWindow& window, const QString& dir, Checks& check);

} // namespace shapetf::view
