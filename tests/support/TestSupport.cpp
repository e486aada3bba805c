#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/errors/SoReadError.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace shapetf::test {

std::string sourcePath(const std::string& relative) { return std::string(SHAPETF_SOURCE_DIR) + "/" + relative; }

std::string dataPath(const std::string& relative) {
  const char* env = std::getenv("SHAPETF_DATA_DIR");
  const std::string root = env && *env ? env : SHAPETF_DATA_DIR;
  return root + "/" + relative;
}

void requireDataOrSkip(const std::string& path) {
  if (std::filesystem::exists(path)) return;
  std::printf("SKIPPED: real data \"%s\" is not there (set SHAPETF_DATA_DIR or the CMake option "
              "SHAPETF_DATA_DIR to the shared data folder)\n", path.c_str());
  std::fflush(stdout);
  std::_Exit(kSkipExitCode);
}

std::string ctaPath(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "iv/tf/cta_%02d.iv", i);
  return sourcePath(name);
}

SoTFParams1D* loadTransferFunction(const std::string& path, std::string* error) {
  std::string readError;
  SoSeparator* root = ShapeTF::readIvFile(path, &readError);
  if (!root) {
    if (error) *error = readError;
    return nullptr;
  }
  root->ref();
  auto* tf = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  if (tf) tf->ref();
  else if (error) *error = path + ": holds no SoTFParams1D";
  root->unref();
  return tf;
}

std::string makeTempDir(const std::string& name) {
  const auto dir = std::filesystem::path(SHAPETF_BINARY_DIR) / "test-tmp" /
                   (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {
std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
} // namespace

CommandResult runShapetf(const std::vector<std::string>& args) {
  static int counter = 0;
  const std::string dir = makeTempDir("cli-" + std::to_string(counter++));
  std::string command = shellQuote(SHAPETF_CLI);
  for (const auto& a : args) command += " " + shellQuote(a);
  command += " < /dev/null > " + shellQuote(dir + "/out") + " 2> " + shellQuote(dir + "/err");
  const int status = std::system(command.c_str());
  CommandResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readTextFile(dir + "/out");
  r.err = readTextFile(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

CoinMessages::CoinMessages()
    : oldDebug_(SoDebugError::getHandlerCallback()), oldDebugData_(SoDebugError::getHandlerData()),
      oldRead_(SoReadError::getHandlerCallback()), oldReadData_(SoReadError::getHandlerData()) {
  SoDebugError::setHandlerCallback(collect, this);
  SoReadError::setHandlerCallback(collect, this);
}

CoinMessages::~CoinMessages() {
  SoDebugError::setHandlerCallback(oldDebug_, oldDebugData_);
  SoReadError::setHandlerCallback(oldRead_, oldReadData_);
}

void CoinMessages::collect(const SoError* error, void* data) {
  static_cast<CoinMessages*>(data)->messages_.emplace_back(error->getDebugString().getString());
}

bool CoinMessages::contains(const std::string& text) const { return count(text) > 0; }

int CoinMessages::count(const std::string& text) const {
  int n = 0;
  for (const auto& m : messages_)
    if (m.find(text) != std::string::npos) ++n;
  return n;
}

} // namespace shapetf::test
