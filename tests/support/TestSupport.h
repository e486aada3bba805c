#pragma once
// Shared helpers of the test layers: paths, real-data skipping, capturing Coin's messages.

#include <Inventor/errors/SoError.h>

class SoTFParams1D;

#include <string>
#include <vector>

namespace shapetf::test {

/// Exit code that ctest reports as "skipped" (SKIP_RETURN_CODE of every test layer).
constexpr int kSkipExitCode = 77;

/// A path inside the source tree.
std::string sourcePath(const std::string& relative);

/// The real-data folder (CMake option SHAPETF_DATA_DIR, overridden by the SHAPETF_DATA_DIR
/// environment variable), joined with `relative`.
std::string dataPath(const std::string& relative);

/// Ends this test process with kSkipExitCode and a message naming the missing path when `path`
/// does not exist. Call it first in every test that reads ../shared/data.
void requireDataOrSkip(const std::string& path);

/// iv/tf/cta_NN.iv in the source tree, i in 1..12 (the thesis's CTA transfer functions).
std::string ctaPath(int i);

/// The first SoTFParams1D in an .iv file, referenced (unref it when done); NULL with `error` set
/// when the file does not read or holds none.
SoTFParams1D* loadTransferFunction(const std::string& path, std::string* error = nullptr);

/// A fresh empty folder under the build tree, unique to this process and `name`.
std::string makeTempDir(const std::string& name);

std::string readTextFile(const std::string& path);

/// Result of running a program: exit code, standard output, standard error.
struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

/// Runs the built `shapetf` command with `args` (each quoted for the shell) and returns what it
/// printed. Standard input is /dev/null.
CommandResult runShapetf(const std::vector<std::string>& args);

/// Collects SoDebugError and SoReadError messages while alive (restores the old handlers after).
class CoinMessages {
public:
  CoinMessages();
  ~CoinMessages();
  CoinMessages(const CoinMessages&) = delete;
  CoinMessages& operator=(const CoinMessages&) = delete;

  const std::vector<std::string>& all() const { return messages_; }
  /// True when some message contains `text`.
  bool contains(const std::string& text) const;
  int count(const std::string& text) const;
  void clear() { messages_.clear(); }

private:
  static void collect(const SoError* error, void* data);
  std::vector<std::string> messages_;
  SoErrorCB* oldDebug_;
  void* oldDebugData_;
  SoErrorCB* oldRead_;
  void* oldReadData_;
};

} // namespace shapetf::test
