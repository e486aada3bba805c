#pragma once
// What the parts of `shapetf-view --self-test` share: the check counter that prints each check,
// image comparisons over the 3D region, and letting queued Qt and Coin work run.

#include <QImage>

#include <string>

namespace shapetf {
struct TransferFunction;
struct VolumePropertyPreset;
} // namespace shapetf

namespace shapetf::view {

/// Prints each check ("ok" / "FAIL" and what was checked) and counts the failures.
struct Checks {
  int failed = 0;
  void operator()(bool ok, const std::string& what);
};

/// Mean absolute difference per channel (0..255) over the left half of the view, the 3D region of
/// the shipped networks; -1 when the images differ in size or are empty.
double meanDifference(const QImage& a, const QImage& b);
/// The share of the left half's pixels brighter than the background.
double litShare(const QImage& a);
/// The largest difference between the opacity of tf's LUT and of `preset` at the LUT's entries.
double presetDistance(const shapetf::TransferFunction& tf, const shapetf::VolumePropertyPreset& preset);
/// Runs pending events a few times (Coin's delay queue runs from Qt's event loop).
void settle();

} // namespace shapetf::view
