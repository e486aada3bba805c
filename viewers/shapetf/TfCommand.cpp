#include "Command.h"

#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <string>

namespace shapetf::cli {
namespace {

const char* kTfHelp =
    "usage: shapetf tf apply TF.iv \"COMMAND\" -o OUT.iv [--pca MODEL.iv [--constrain]] [--vocabulary FILE]\n"
    "       shapetf tf tissues TF.iv\n"
    "\n"
    "Tissue-level control of a TF (SoTFCommand, docs/semantic.md). `apply` runs one English command\n"
    "on the first SoTFParams1D of TF.iv and writes the result to OUT.iv:\n"
    "  verbs    show, hide, make ... more/less opaque (or transparent), sharpen, soften, widen,\n"
    "           narrow, shift ... up/down, reset\n"
    "  amounts  slightly, a little, much, N%, N HU (e.g. \"shift bone up 50 HU\")\n"
    "  tissues  a tissue name or synonym of the vocabulary (iv/tissues.vocab), or \"all\"\n"
    "  --pca MODEL.iv     an SoPCA model file (shapetf pca train): reset goes to its mean\n"
    "  --constrain        with --pca, replace the result by the nearest TF the model produces\n"
    "  --vocabulary FILE  another vocabulary file (format in iv/tissues.vocab)\n"
    "A command that is not understood, or names a tissue the TF lacks, writes nothing and exits 2\n"
    "with what was not understood and the vocabulary. `tissues` lists the TF's tissue names.\n";

// Swallows SoDebugError output while alive: the command reports the node's status itself.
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

const std::string& optionValue(const std::vector<std::string>& args, size_t& i) {
  if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
  return args[++i];
}

int runApply(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  std::string output, modelFile, vocabulary;
  bool constrain = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o") output = optionValue(args, i);
    else if (a == "--pca") modelFile = optionValue(args, i);
    else if (a == "--vocabulary") vocabulary = optionValue(args, i);
    else if (a == "--constrain") constrain = true;
    else if (a.size() > 1 && a[0] == '-' && a[1] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf tf --help)"};
    else positional.push_back(a);
  }
  if (positional.size() != 2)
    throw UsageError{"needs a TF file and one command in quotes, got " + std::to_string(positional.size()) +
                     " arguments (see shapetf tf --help)"};
  if (output.empty()) throw UsageError{"no output file given (-o OUT.iv)"};
  if (constrain && modelFile.empty()) throw UsageError{"--constrain needs --pca MODEL.iv"};
  SoTFParams1D* tf = loadTransferFunction(positional[0]);
  SoSeparator* modelRoot = nullptr;
  SoTFCommand* node = new SoTFCommand;
  node->ref();
  auto release = [&] {
    node->unref();
    if (modelRoot) modelRoot->unref();
    tf->unref();
  };
  if (!modelFile.empty()) {
    std::string error;
    modelRoot = ShapeTF::readIvFile(modelFile, &error);
    if (!modelRoot) {
      release();
      throw UsageError{error};
    }
    modelRoot->ref();
    SoNode* pca = ShapeTF::findFirstNode(modelRoot, SoPCA::getClassTypeId());
    if (!pca) {
      release();
      throw UsageError{modelFile + ": holds no SoPCA node"};
    }
    node->pca.setValue(pca);
  }
  node->params.setValue(tf);
  node->constrain.setValue(constrain ? TRUE : FALSE);
  node->vocabulary.setValue(vocabulary.c_str());
  bool ok = false;
  {
    QuietCoin quiet;
    ok = node->apply(positional[1]);
  }
  const std::string status = node->status.getValue().getString();
  if (!ok) {
    release();
    throw UsageError{status};
  }
  std::string error;
  if (!ShapeTF::writeIvFile(output, tf, &error)) {
    release();
    throw UsageError{error};
  }
  std::printf("%s: %s\n", output.c_str(), status.c_str());
  release();
  return kExitOk;
}

int runTissues(const std::vector<std::string>& args) {
  if (args.size() != 1) throw UsageError{"tissues needs one TF file (see shapetf tf --help)"};
  SoTFParams1D* tf = loadTransferFunction(args[0]);
  const shapetf::TransferFunction model = tf->toModel();
  tf->unref();
  for (size_t i = 0; i < model.trapezoids.size(); ++i) {
    const std::string& name = model.trapezoids[i].tissue;
    std::printf("trapezoid %zu: %s\n", i, name.empty() ? "(unnamed)" : name.c_str());
  }
  return kExitOk;
}

} // namespace

int runTf(const std::vector<std::string>& args) {
  if (args.empty() || wantsHelp(args)) {
    std::fputs(kTfHelp, args.empty() ? stderr : stdout);
    if (args.empty()) throw UsageError{"needs a subcommand: apply or tissues"};
    return kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "apply") return runApply(rest);
  if (args[0] == "tissues") return runTissues(rest);
  throw UsageError{"unknown subcommand \"" + args[0] + "\" (apply or tissues)"};
}

} // namespace shapetf::cli
