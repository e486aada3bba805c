#include "PresetMenu.h"

#include "MainWindow.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/io/VtkScriptWriter.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>

#include <cmath>

namespace shapetf::view {
namespace {

SoVolumeSlicer* findSlicer(SoNode* root) {
  return root ? static_cast<SoVolumeSlicer*>(ShapeTF::findFirstNode(root, SoVolumeSlicer::getClassTypeId())) : nullptr;
}

bool looksLikeJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return false;
  const QByteArray head = f.read(256).trimmed();
  return !head.isEmpty() && (head[0] == '[' || head[0] == '{');
}

} // namespace

PresetMenu::PresetMenu(MainWindow& window, QMenu* menu, const QString& presetsDir, bool interactive)
    : QObject(&window), window_(window), presetsDir_(presetsDir), interactive_(interactive) {
  menu->addAction(tr("&Import from Slicer or ParaView file..."), this, [this] {
    const QString f = QFileDialog::getOpenFileName(&window_, tr("Import preset"), QString(),
                                                   tr("Presets (*.xml *.vp *.json *.mrml);;All files (*)"));
    if (!f.isEmpty()) importFile(f);
  });
  QMenu* apply = menu->addMenu(tr("&Apply preset"));
  apply->setObjectName("applyPreset");
  const QStringList files = QDir(presetsDir_).entryList({"*.iv"}, QDir::Files, QDir::Name);
  if (files.isEmpty()) apply->addAction(tr("(no presets in %1)").arg(presetsDir_))->setEnabled(false);
  for (const QString& f : files) {
    const QString path = QDir(presetsDir_).filePath(f);
    apply->addAction(QFileInfo(f).completeBaseName(), this, [this, path] { applyPresetFile(path); });
  }
  menu->addSeparator();
  const struct {
    const char* format;
    const char* label;
    const char* filter;
  } exports[] = {{"slicer", "Export as &Slicer preset...", "Slicer volume property (*.vp);;Slicer XML (*.xml)"},
                 {"paraview", "Export as &ParaView preset...", "ParaView presets (*.json)"},
                 {"vtk", "Export as &VTK script...", "Python (*.py)"}};
  for (const auto& e : exports) {
    const QString format = e.format;
    const QString filter = tr(e.filter);
    menu->addAction(tr(e.label), this, [this, format, filter] {
      const QString f = QFileDialog::getSaveFileName(&window_, tr("Export TF"), QString(), filter);
      if (!f.isEmpty()) exportCurrent(format, f);
    });
  }
}

bool PresetMenu::isPresetFile(const QString& path) {
  const QString ext = QFileInfo(path).suffix().toLower();
  return ext == "vp" || ext == "xml" || ext == "json" || ext == "mrml";
}

SoSFBool* PresetMenu::volumeShading(SoNode* root) {
  if (SoVolumeSlicer* slicer = findSlicer(root)) return &slicer->shading;
  auto* caster = root ? static_cast<SoVolumeRaycaster*>(ShapeTF::findFirstNode(root, SoVolumeRaycaster::getClassTypeId()))
                      : nullptr;
  return caster ? &caster->shading : nullptr;
}

bool PresetMenu::networkShading() const {
  const SoSFBool* shading = volumeShading(window_.network().root());
  return shading && shading->getValue();
}

void PresetMenu::apply(const shapetf::TransferFunction& tf, bool shade, const QString& what) {
  // A 2D description takes the preset's lossless 2D form over its own gradient range, as
  // `shapetf convert --to 2d` makes it: every primitive over the whole gradient axis.
  window_.network().description()->setFromModel1D(tf);
  if (SoSFBool* shading = volumeShading(window_.network().root())) shading->setValue(shade);
  window_.showMessage(what);
}

bool PresetMenu::importFile(const QString& path, const QString& name) {
  if (!window_.network().description()) {
    window_.showError(tr("The network has no transfer function to import into"));
    return false;
  }
  try {
    const std::string file = path.toStdString();
    const auto presets = looksLikeJson(path) ? shapetf::readParaviewPresets(file) : shapetf::readSlicerPresets(file);
    const shapetf::VolumePropertyPreset* chosen = nullptr;
    if (!name.isEmpty()) {
      chosen = &shapetf::findPreset(presets, name.toStdString(), file);
    } else if (presets.size() == 1) {
      chosen = &presets[0];
    } else if (interactive_) {
      QStringList names;
      for (const auto& p : presets) names << QString::fromStdString(p.name);
      bool ok = false;
      const QString pick = QInputDialog::getItem(&window_, tr("Import preset"), tr("Preset:"), names, 0, false, &ok);
      if (!ok) return false;
      chosen = &presets[size_t(names.indexOf(pick))];
    } else {
      window_.showError(tr("%1 holds %2 presets: name the one to import").arg(path).arg(presets.size()));
      return false;
    }
    const auto imported = shapetf::importPreset(*chosen);
    const auto& r = imported.report;
    apply(imported.tf, chosen->shading.shade,
          tr("Imported %1: %2 primitives, largest opacity error %3%4")
              .arg(QString::fromStdString(chosen->name))
              .arg(r.primitives)
              .arg(r.maxOpacityError, 0, 'f', 5)
              .arg(r.withinTolerance ? QString() : tr(" (over the tolerance)")));
    return true;
  } catch (const shapetf::Error& e) {
    window_.showError(tr("Could not import the preset: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

bool PresetMenu::applyPresetFile(const QString& path) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(path.toStdString(), &error);
  if (!root) {
    window_.showError(tr("Could not read the preset: %1").arg(QString::fromStdString(error)));
    return false;
  }
  root->ref();
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  const SoVolumeSlicer* slicer = findSlicer(root);
  const bool ok = params && window_.network().description();
  if (ok) {
    apply(params->toModel(), slicer ? slicer->shading.getValue() != FALSE : networkShading(),
          tr("Applied the preset %1").arg(QFileInfo(path).completeBaseName()));
  } else {
    window_.showError(tr("%1 holds no SoTFParams1D to apply").arg(path));
  }
  root->unref();
  return ok;
}

bool PresetMenu::exportCurrent(const QString& format, const QString& path) {
  SoTFParams* description = window_.network().description();
  if (!description) {
    window_.showError(tr("The network has no transfer function to export"));
    return false;
  }
  // Presets are 1D: a 2D TF exports as its value axis only where no primitive is limited on the
  // gradient axis (the export is then exact); otherwise the export would change what it shows.
  if (const int restricted = description->getNumGradientRestricted(); restricted > 0) {
    window_.showError(tr("Could not export: %1 of the %2 primitives of the 2D TF are limited on the gradient axis, "
                         "which a 1D preset cannot hold")
                          .arg(restricted)
                          .arg(description->getNumTrapezoids()));
    return false;
  }
  shapetf::PresetShading shading;
  const shapetf::ShadingParameters renderer;
  auto decimal = [](float v) { return std::round(double(v) * 1e6) / 1e6; };
  shading.shade = networkShading();
  shading.ambient = decimal(renderer.ambient);
  shading.diffuse = decimal(renderer.diffuse);
  shading.specular = decimal(renderer.specular);
  shading.specularPower = decimal(renderer.shininess);
  try {
    const auto preset = shapetf::exportPreset(description->toModel1D(), QFileInfo(path).completeBaseName().toStdString(), shading);
    std::string text;
    if (format == "slicer") {
      text = path.endsWith(".vp", Qt::CaseInsensitive) ? shapetf::writeSlicerVp(preset) : shapetf::writeSlicerPresetXml({preset});
    } else if (format == "paraview") {
      text = shapetf::writeParaviewPresets({preset});
    } else if (format == "vtk") {
      text = shapetf::writeVtkScript(preset);
    } else {
      window_.showError(tr("Unknown export format %1").arg(format));
      return false;
    }
    shapetf::writeFileAtomically(path.toStdString(), text);
    window_.showMessage(tr("Exported %1 (%2 opacity, %3 colour points)").arg(path).arg(preset.opacity.size()).arg(preset.colors.size()));
    return true;
  } catch (const shapetf::Error& e) {
    window_.showError(tr("Could not export: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
}

} // namespace shapetf::view
