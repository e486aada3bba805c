#pragma once
// shapetf-view's Presets menu: import a preset from a 3D Slicer (.xml, .vp) or ParaView (.json)
// file into the editor, apply one of the shipped presets (iv/presets), export the current TF as a
// Slicer, ParaView or VTK preset (docs/interop.md). Files dropped on the window come here too.
// Every failure goes to the window's error report and leaves the TF as it was. Presets are 1D:
// on a 2D network (an SoTFParams2D) an applied or imported preset becomes its lossless 2D form
// over the description's gradient range (as `shapetf convert --to 2d`), and the current TF is
// exported as its value axis, refused where a primitive is limited on the gradient axis.

#include <QObject>
#include <QString>

class QMenu;

namespace shapetf {
struct TransferFunction;
struct PresetShading;
}

class SoSFBool;
class SoNode;

namespace shapetf::view {

class MainWindow;

class PresetMenu : public QObject {
  Q_OBJECT

public:
  /// Fills `menu`; `presetsDir` holds the shipped preset TF files (may be missing: then the
  /// "Apply preset" submenu says so).
  PresetMenu(MainWindow& window, QMenu* menu, const QString& presetsDir, bool interactive);

  /// Reads a Slicer or ParaView preset file (told by its contents: '[' or '{' first is ParaView
  /// JSON) and applies the preset `name`; with an empty name the file's only preset, or (when
  /// interactive) the one the user picks. The preset's shade sets the network's volume node's shading.
  bool importFile(const QString& path, const QString& name = QString());
  /// Loads a TF file of iv/presets into the editor, with its SoVolumeSlicer's shading.
  bool applyPresetFile(const QString& path);
  /// Writes the current TF: format "slicer" (.vp when the path ends so, else XML), "paraview" or
  /// "vtk".
  bool exportCurrent(const QString& format, const QString& path);

  /// True for the file kinds a drop on the window imports as presets.
  static bool isPresetFile(const QString& path);
  /// The `shading` field of the first volume node under `root` (SoVolumeSlicer, else
  /// SoVolumeRaycaster: the networks use either); NULL when there is none.
  static SoSFBool* volumeShading(SoNode* root);
  const QString& presetsDir() const { return presetsDir_; }

private:
  void apply(const shapetf::TransferFunction& tf, bool shade, const QString& what);
  bool networkShading() const;

  MainWindow& window_;
  QString presetsDir_;
  bool interactive_;
};

} // namespace shapetf::view
