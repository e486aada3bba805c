#pragma once
// Runs of the built `shapetf` command that share their leading arguments and each write one file
// (e.g. `render --phantom ... -o out.png`), for tests that compare what the runs wrote.

#include <string>
#include <vector>

namespace shapetf::test {

class ShapetfRunner {
public:
  /// `common`: the arguments every run starts with (the command first).
  explicit ShapetfRunner(std::vector<std::string> common);

  /// Runs `shapetf` with the common arguments, then `extra`, then `-o out`; REQUIREs exit code 0
  /// (the run's standard error in the failure message) and returns the bytes written to `out`.
  std::string operator()(const std::vector<std::string>& extra, const std::string& out) const;

private:
  std::vector<std::string> common_;
};

} // namespace shapetf::test
