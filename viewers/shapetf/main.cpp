// shapetf: the command-line face of the library. `shapetf --help` lists the subcommands.
#include "Command.h"

#include <ShapeTF/ShapeTF.h>

#include <cstdio>
#include <cstring>

namespace {

using shapetf::cli::Command;

const Command kCommands[] = {
    {"lut", "print the lookup table of a TF file", shapetf::cli::runLut},
    {"check", "list the broken restrictions of a TF file", shapetf::cli::runCheck},
    {"pca", "train, apply and validate the statistical TF model (SoPCA)", shapetf::cli::runPca},
    {"volume", "load a volume file or the phantom and describe it", shapetf::cli::runVolume},
    {"render", "render a volume offscreen to a PNG", shapetf::cli::runRender},
    {"import", "turn Slicer/ParaView presets into TF files", shapetf::cli::runImport},
    {"export", "write a TF file as a Slicer, ParaView or VTK preset", shapetf::cli::runExport},
    {"tf", "apply English commands to a TF's tissues (\"sharpen the vessels\")", shapetf::cli::runTf},
    {"convert", "convert a 1D TF file to a 2D (value x gradient) one", shapetf::cli::runConvert},
};

void printUsage(std::FILE* out) {
  std::fprintf(out, "usage: shapetf COMMAND [ARGS...]\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-8s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`shapetf COMMAND --help` describes one command.\n");
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(stderr);
    return shapetf::cli::kExitBadInput;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    printUsage(stdout);
    return shapetf::cli::kExitOk;
  }
  for (const auto& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    ShapeTF::init();
    std::vector<std::string> args(argv + 2, argv + argc);
    try {
      return c.run(args);
    } catch (const shapetf::cli::UsageError& e) {
      std::fprintf(stderr, "shapetf %s: %s\n", c.name, e.message.c_str());
      return shapetf::cli::kExitBadInput;
    }
  }
  std::fprintf(stderr, "shapetf: unknown command \"%s\"\n\n", argv[1]);
  printUsage(stderr);
  return shapetf::cli::kExitBadInput;
}
