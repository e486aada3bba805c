#pragma once
// Helpers shared by the `shapetf pca` subcommands (PcaCommand.cpp, PcaLoo.cpp, PcaExpert2D.cpp,
// PcaShared.cpp): option parsing, quiet Coin, and loading a set of 1D or 2D TF files.

#include "Command.h"

#include <Inventor/errors/SoDebugError.h>

#include <string>
#include <vector>

class SoNode;

namespace shapetf::cli::pca {

// Swallows SoDebugError messages (the node's refusals) while alive; the command reports them itself.
class QuietCoin {
public:
  QuietCoin() : cb_(SoDebugError::getHandlerCallback()), data_(SoDebugError::getHandlerData()) {
    SoDebugError::setHandlerCallback([](const SoError*, void*) {}, nullptr);
  }
  ~QuietCoin() { SoDebugError::setHandlerCallback(cb_, data_); }
  QuietCoin(const QuietCoin&) = delete;
  QuietCoin& operator=(const QuietCoin&) = delete;

private:
  SoErrorCB* cb_;
  void* data_;
};

double parseNumber(const std::string& option, const std::string& text);
const std::string& optionValue(const std::vector<std::string>& args, size_t& i);
std::string jsonString(const std::string& s);
void printList(const char* name, const std::vector<double>& values, bool last = false);
// "dir/cta_01.iv" -> "cta_01".
std::string fileStem(const std::string& path);

// The descriptions of a set of TF files, all of one dimension, referenced while the set lives.
class DescriptionSet {
public:
  DescriptionSet() = default;
  ~DescriptionSet();
  DescriptionSet(const DescriptionSet&) = delete;
  DescriptionSet& operator=(const DescriptionSet&) = delete;

  std::vector<SoNode*> tfs; // SoTFParams1D or, with twoD, SoTFParams2D nodes
  bool twoD = false;
  int stride() const { return twoD ? 9 : 5; }
  std::vector<float> parameters(size_t i) const;
  // One flag per trapezoid (1D) or isSimple, gradientIsSimple per primitive (2D).
  std::vector<bool> ramps(size_t i) const;
  std::vector<std::string> tissues(size_t i) const;
  double dataMin(size_t i) const;
  double dataMax(size_t i) const;
  double gradientMin(size_t i) const; // 2D only
  double gradientMax(size_t i) const; // 2D only
};

// Loads every file with the first file's dimension and parameter count; a file of the other
// dimension or another count is refused, naming both files and counts. 1D files are read as
// `loadTransferFunction` does, 2D files strictly (SoTFParams2D::readFile()).
void loadDescriptions(const std::vector<std::string>& files, DescriptionSet& set);

int runLoo(const std::vector<std::string>& args);
int runExpert2D(const std::vector<std::string>& args);

} // namespace shapetf::cli::pca
