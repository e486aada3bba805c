#pragma once
// Part of `shapetf-view --self-test` (SelfTest.h): a volume loaded in the background (issue 14) in
// the app's own main loop, held at 50 % by a test reader: the loop runs, the old volume stays, the
// progress reaches the window, the result and a failure arrive through the sensor queue.

#include <QString>

#include <functional>
#include <string>

namespace shapetf::view {

class MainWindow;

/// Runs the checks in `dir` (files are written there), reporting each through `check(ok, what)`.
void checkBackgroundLoad(MainWindow& window, const QString& dir, const std::function<void(bool, const std::string&)>& check);

} // namespace shapetf::view
