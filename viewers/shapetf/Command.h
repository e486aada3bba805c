#pragma once
// The subcommands of the `shapetf` program. Each lives in its own file and is listed in main.cpp.
// Exit codes: 0 success, 1 the command's own "found a problem" answer (e.g. check), 2 bad input.

#include <string>
#include <vector>

class SoTFParams1D;

namespace shapetf::cli {

constexpr int kExitOk = 0;
constexpr int kExitFound = 1;
constexpr int kExitBadInput = 2;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

/// Thrown for bad input; main prints "shapetf: MESSAGE" and exits 2.
struct UsageError {
  std::string message;
};

/// Reads `path` and returns its first SoTFParams1D, referenced (unref it when done). Throws
/// UsageError naming the file (and the line, where Coin gives it) for a missing file, an .iv
/// syntax error, an unknown node or field, a wrong field type, or a file with no SoTFParams1D.
SoTFParams1D* loadTransferFunction(const std::string& path);

/// True when args holds -h or --help.
bool wantsHelp(const std::vector<std::string>& args);

int runLut(const std::vector<std::string>& args);
int runCheck(const std::vector<std::string>& args);
int runPca(const std::vector<std::string>& args);
int runVolume(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runImport(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);
int runTf(const std::vector<std::string>& args);
int runConvert(const std::vector<std::string>& args);

/// Whether `path` reads and holds an SoTFParams2D (a 2D TF); false for a file that does not read.
bool holds2DTransferFunction(const std::string& path);

} // namespace shapetf::cli
