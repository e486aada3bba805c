// shapetf-view: the interactive ShapeTF application (SoQt). Opens a network (default pca.iv on the
// built-in phantom), optionally a volume, and shows the 3D view, the 2D editor and the panels.

#include "MainWindow.h"
#include "PcaPanel.h"
#include "SelfTest.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/nodes/SoPCA.h>

#include <Inventor/Qt/SoQt.h>

#include <QApplication>
#include <QFileInfo>
#include <QTabWidget>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

const char* const kUsage =
    "usage: shapetf-view [NETWORK.iv] [--volume FILE] [--tab editor|pca|pca-list] [--size WxH]\n"
    "                    [--screenshot FILE] [--self-test [--out DIR]] [--autosave-dir DIR] [--recover]\n"
    "\n"
    "Opens NETWORK.iv (default: pca.iv, the PCA network on the built-in CT-angiography phantom) and\n"
    "shows its 3D view and 2D transfer-function editor with the editor and PCA panels.\n"
    "  --volume FILE      load FILE (RAW, NRRD, NIfTI, DICOM directory) into the network's SoLoadRaw\n"
    "  --tab editor|pca|pca-list  the panel shown first: the editor, the PCA sliders (default), or\n"
    "                     the PCA list of stored TFs\n"
    "  --size WxH         window size in pixels (default 1280x860)\n"
    "  --screenshot FILE  save a picture of the window to FILE (PNG) and exit\n"
    "  --self-test        drive the application through its GUI and PCA fields, check that a slider\n"
    "                     move changes the image, print the checks, exit 0 (passed) or 1\n"
    "  --out DIR          with --self-test: save the before/after views and the window there\n"
    "  --autosave-dir DIR keep the TF and PCA set autosaved in DIR (interactive default:\n"
    "                     $XDG_STATE_HOME/shapetf or ~/.local/state/shapetf); after a crash the next\n"
    "                     start offers them back\n"
    "  --recover          restore an autosave left by a crashed session without asking\n";

QString defaultNetwork() {
  for (const char* dir : {SHAPETF_VIEW_SOURCE_NETWORKS, SHAPETF_VIEW_INSTALLED_NETWORKS}) {
    const QString path = QString(dir) + "/pca.iv";
    if (QFileInfo::exists(path)) return path;
  }
  return QString(SHAPETF_VIEW_INSTALLED_NETWORKS) + "/pca.iv";
}

int usageError(const char* text) {
  std::fprintf(stderr, "shapetf-view: %s\n%s", text, kUsage);
  return 2;
}

} // namespace

QString defaultAutosaveDir() {
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (state && *state) return QString::fromLocal8Bit(state) + "/shapetf";
  return QString::fromLocal8Bit(home && *home ? home : "/tmp") + "/.local/state/shapetf";
}

int main(int argc, char* argv[]) {
  QString network, volume, screenshot, outDir, tab = "pca";
  QString autosaveDir;
  bool selfTest = false, haveVolume = false, recover = false;
  int width = 1280, height = 860;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    auto value = [&](const char* option) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)option;
      return argv[++i];
    };
    if (!std::strcmp(a, "--help") || !std::strcmp(a, "-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (!std::strcmp(a, "--volume")) {
      const char* v = value(a);
      if (!v) return usageError("--volume needs a file");
      volume = v;
      haveVolume = true;
    } else if (!std::strcmp(a, "--screenshot")) {
      const char* v = value(a);
      if (!v) return usageError("--screenshot needs a file");
      screenshot = v;
    } else if (!std::strcmp(a, "--out")) {
      const char* v = value(a);
      if (!v) return usageError("--out needs a directory");
      outDir = v;
    } else if (!std::strcmp(a, "--tab")) {
      const char* v = value(a);
      if (!v || (std::strcmp(v, "editor") && std::strcmp(v, "pca") && std::strcmp(v, "pca-list"))) {
        return usageError("--tab takes editor, pca or pca-list");
      }
      tab = v;
    } else if (!std::strcmp(a, "--size")) {
      const char* v = value(a);
      if (!v || std::sscanf(v, "%dx%d", &width, &height) != 2 || width < 320 || height < 240 || width > 8192 ||
          height > 8192) {
        return usageError("--size takes WxH, each from 320x240 to 8192x8192");
      }
    } else if (!std::strcmp(a, "--autosave-dir")) {
      const char* v = value(a);
      if (!v) return usageError("--autosave-dir needs a directory");
      autosaveDir = v;
    } else if (!std::strcmp(a, "--recover")) {
      recover = true;
    } else if (!std::strcmp(a, "--self-test")) {
      selfTest = true;
    } else if (a[0] == '-') {
      std::fprintf(stderr, "shapetf-view: unknown option \"%s\"\n", a);
      return usageError("see --help");
    } else if (network.isEmpty()) {
      network = a;
    } else {
      return usageError("only one network file can be opened");
    }
  }
  if (network.isEmpty()) network = defaultNetwork();

  QApplication app(argc, argv);
  app.setApplicationName("shapetf-view");
  const bool interactive = !selfTest && screenshot.isEmpty();
  // SoQt uses the running QApplication; its own top-level widget stays hidden.
  SoQt::init(argc, argv, "shapetf-view");
  ShapeTF::init();
  auto* window = new shapetf::view::MainWindow(interactive);
  window->resize(width, height);
  window->show();
  if (!window->openNetwork(network)) {
    if (!interactive) return 3;
  } else if (haveVolume && !window->openVolume(volume) && !interactive) {
    return 3;
  }
  // Interactive sessions autosave by default; scripted runs only into a folder they name.
  if (autosaveDir.isEmpty() && interactive) autosaveDir = defaultAutosaveDir();
  if (!autosaveDir.isEmpty()) window->startAutosave(autosaveDir, recover);
  // A network without SoPCA (basic.iv, advanced.iv) opens on the editor panel.
  const bool pcaFirst = tab != "editor" && window->network().pca();
  window->tabs()->setCurrentIndex(pcaFirst ? 1 : 0);
  if (pcaFirst && tab == "pca" && window->network().pca()->numEigenvectors.getValue() > 0) window->pcaPanel()->openSliders();

  int code = 0;
  if (selfTest || !screenshot.isEmpty()) {
    QTimer::singleShot(300, [&] {
      if (selfTest) code = shapetf::view::runSelfTest(*window, outDir);
      if (!screenshot.isEmpty() && !window->saveWindowShot(screenshot)) {
        std::fprintf(stderr, "shapetf-view: could not write %s\n", screenshot.toUtf8().constData());
        code = code ? code : 1;
      }
      app.quit();
    });
  }
  const int loop = app.exec();
  delete window;
  return code ? code : loop;
}
