#include <ShapeTF/nodes/SoLoadRaw.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/Histogram.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/io/AsyncVolumeLoad.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoPickAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/misc/SoNotification.h>
#include <Inventor/sensors/SoTimerSensor.h>

#include <Inventor/SoInput.h>

#include <filesystem>
#include <sstream>
#include <vector>

SO_NODE_SOURCE(SoLoadRaw);

void SoLoadRaw::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_NODE_INIT_CLASS(SoLoadRaw, SoNode, "Node");
  SoLoadedVolumeElement::initClass();
  SO_ENABLE(SoGLRenderAction, SoLoadedVolumeElement);
  SO_ENABLE(SoCallbackAction, SoLoadedVolumeElement);
  SO_ENABLE(SoGetBoundingBoxAction, SoLoadedVolumeElement);
  SO_ENABLE(SoPickAction, SoLoadedVolumeElement);
}

SoLoadRaw::SoLoadRaw() {
  SO_NODE_CONSTRUCTOR(SoLoadRaw);
  SO_NODE_ADD_FIELD(fileName, (""));
  SO_NODE_ADD_FIELD(format, (AUTO));
  SO_NODE_ADD_FIELD(voxelType, (UNSIGNED_SHORT));
  SO_NODE_ADD_FIELD(bitsUsed, (0));
  SO_NODE_ADD_FIELD(dimensions, (0, 0, 0));
  SO_NODE_ADD_FIELD(spacing, (1.0f, 1.0f, 1.0f));
  SO_NODE_ADD_FIELD(byteOrder, (LITTLE));
  SO_NODE_ADD_FIELD(headerSize, (0));
  SO_NODE_ADD_FIELD(rescaleSlope, (1.0f));
  SO_NODE_ADD_FIELD(rescaleIntercept, (0.0f));
  SO_NODE_ADD_FIELD(phantomSize, (128));
  SO_NODE_ADD_FIELD(phantomCoverage, (CTA));
  SO_NODE_ADD_FIELD(phantomPointSpread, (1.0f));
  SO_NODE_ADD_FIELD(histogramBins, (256));
  SO_NODE_ADD_FIELD(asynchronous, (FALSE));
  SO_NODE_ADD_FIELD(cancel, ());
  SO_NODE_ADD_FIELD(status, ("NONE"));
  SO_NODE_ADD_FIELD(errorMessage, (""));
  SO_NODE_ADD_FIELD(dataRange, (0.0f, 0.0f));
  SO_NODE_ADD_FIELD(dataUnit, (""));
  SO_NODE_ADD_FIELD(histogram, (0.0f));
  SO_NODE_ADD_FIELD(histogramRange, (0.0f, 0.0f));
  SO_NODE_ADD_FIELD(modelMatrix, (SbMatrix::identity()));
  SO_NODE_ADD_FIELD(patientMatrix, (SbMatrix::identity()));
  SO_NODE_ADD_FIELD(loadedDimensions, (0, 0, 0));
  SO_NODE_ADD_FIELD(loadedSpacing, (1.0f, 1.0f, 1.0f));
  SO_NODE_ADD_FIELD(progress, (0.0f));
  histogram.setNum(0);
  histogram.setDefault(TRUE);

  SO_NODE_DEFINE_ENUM_VALUE(Format, AUTO);
  SO_NODE_DEFINE_ENUM_VALUE(Format, RAW);
  SO_NODE_DEFINE_ENUM_VALUE(Format, NRRD);
  SO_NODE_DEFINE_ENUM_VALUE(Format, NIFTI);
  SO_NODE_DEFINE_ENUM_VALUE(Format, DICOM);
  SO_NODE_SET_SF_ENUM_TYPE(format, Format);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, UNSIGNED_BYTE);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, SIGNED_BYTE);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, UNSIGNED_SHORT);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, SHORT);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, INT);
  SO_NODE_DEFINE_ENUM_VALUE(VoxelType, FLOAT);
  SO_NODE_SET_SF_ENUM_TYPE(voxelType, VoxelType);
  SO_NODE_DEFINE_ENUM_VALUE(ByteOrder, LITTLE);
  SO_NODE_DEFINE_ENUM_VALUE(ByteOrder, BIG);
  SO_NODE_SET_SF_ENUM_TYPE(byteOrder, ByteOrder);
  SO_NODE_DEFINE_ENUM_VALUE(PhantomCoverage, CTA);
  SO_NODE_DEFINE_ENUM_VALUE(PhantomCoverage, FULL_HEAD);
  SO_NODE_SET_SF_ENUM_TYPE(phantomCoverage, PhantomCoverage);
}

SoLoadRaw::~SoLoadRaw() {
  // The sensor goes first, so that nothing polls a job being torn down; the job's destructor
  // cancels the worker and joins it (it only ever touched the job, never this node).
  poll_.reset();
  job_.reset();
}

bool SoLoadRaw::isOutput(const SoField* f) const {
  return f == &status || f == &errorMessage || f == &dataRange || f == &dataUnit || f == &histogram ||
         f == &histogramRange || f == &modelMatrix || f == &patientMatrix || f == &loadedDimensions ||
         f == &loadedSpacing || f == &progress;
}

void SoLoadRaw::notify(SoNotList* list) {
  const SoField* f = list ? list->getLastField() : nullptr;
  if (f == &cancel) {
    if (job_) job_->cancel();
    cancel.setDefault(TRUE); // a touched trigger would be written, and cancel again when read
  } else if (!publishing_ && f && !isOutput(f)) {
    stale_ = true;
  }
  // A progress tick reaches the field's own sensors and connections (SoField notifies those itself)
  // but not the scene above: redrawing the volume 30 times a second would slow the load it reports.
  if (f == &progress) return;
  SoNode::notify(list);
}

SbBool SoLoadRaw::readInstance(SoInput* in, unsigned short flags) {
  const SbBool ok = SoNode::readInstance(in, flags);
  const char* current = in ? in->getCurFileName() : nullptr;
  std::error_code ec;
  if (current && *current && std::filesystem::is_regular_file(current, ec))
    baseDir_ = std::filesystem::absolute(current, ec).parent_path().string();
  return ok;
}

void SoLoadRaw::copyContents(const SoFieldContainer* from, SbBool copyConnections) {
  SoNode::copyContents(from, copyConnections);
  // A relative fileName of the copy resolves from the same .iv file's folder.
  if (from && from->isOfType(SoLoadRaw::getClassTypeId())) baseDir_ = static_cast<const SoLoadRaw*>(from)->baseDir_;
}

std::string SoLoadRaw::resolvedFileName() const {
  const std::string name = fileName.getValue().getString();
  std::error_code ec;
  if (name.empty() || baseDir_.empty() || std::filesystem::path(name).is_absolute() ||
      std::filesystem::exists(name, ec))
    return name;
  const std::string beside = (std::filesystem::path(baseDir_) / name).string();
  return std::filesystem::exists(beside, ec) ? beside : name;
}

// Everything a load depends on, as text: equal keys give equal volumes.
std::string SoLoadRaw::inputKey() const {
  std::ostringstream k;
  k.precision(9);
  const std::string name = fileName.getValue().getString();
  if (name.empty()) {
    k << "phantom " << phantomSize.getValue() << ' ' << phantomCoverage.getValue() << ' ' << phantomPointSpread.getValue();
    return k.str();
  }
  const SbVec3i32& d = dimensions.getValue();
  const SbVec3f& s = spacing.getValue();
  k << name << '\n' << format.getValue() << ' ' << voxelType.getValue() << ' ' << bitsUsed.getValue() << ' ' << d[0]
    << ' ' << d[1] << ' ' << d[2] << ' ' << s[0] << ' ' << s[1] << ' ' << s[2] << ' ' << byteOrder.getValue() << ' '
    << headerSize.getValue() << ' ' << rescaleSlope.getValue() << ' ' << rescaleIntercept.getValue();
  return k.str();
}

bool SoLoadRaw::update() {
  if (stale_) {
    stale_ = false;
    begin(false);
  }
  if (job_) {
    job_->wait();
    pollLoading();
  }
  return volume_ != nullptr;
}

std::shared_ptr<const shapetf::Volume> SoLoadRaw::getVolume() {
  update();
  return volume_;
}

void SoLoadRaw::begin(bool inBackground) {
  const std::string key = inputKey();
  if (key == lastKey_) {
    // Same volume: only the histogram may need new bins (a running load's result is checked again
    // when it arrives, in finish()).
    if (volume_ && histogramBins.getValue() != lastBins_) {
      publishing_ = true;
      publishHistogram(*volume_);
      publishing_ = false;
    }
    return;
  }
  lastKey_ = key;
  if (job_) {
    // Other inputs supersede the running load: its result is never published.
    poll_->unschedule();
    job_.reset();
  }
  const std::string name = resolvedFileName();
  const int bins = histogramBins.getValue();
  shapetf::HeadPhantomOptions phantom;
  phantom.size = phantomSize.getValue();
  phantom.coverage = phantomCoverage.getValue() == FULL_HEAD ? shapetf::HeadPhantomCoverage::FULL_HEAD
                                                             : shapetf::HeadPhantomCoverage::CTA;
  phantom.psfFwhmVoxels = phantomPointSpread.getValue();
  shapetf::VolumeLoadOptions o;
  o.fileName = name;
  o.format = static_cast<shapetf::VolumeFormat>(format.getValue());
  o.voxelType = static_cast<shapetf::VoxelType>(voxelType.getValue());
  o.byteOrder = byteOrder.getValue() == BIG ? shapetf::ByteOrder::BIG : shapetf::ByteOrder::LITTLE;
  o.bitsUsed = bitsUsed.getValue();
  const SbVec3i32& d = dimensions.getValue();
  o.dimensions = {{d[0], d[1], d[2]}};
  const SbVec3f& s = spacing.getValue();
  o.spacing = {{s[0], s[1], s[2]}};
  o.headerSize = headerSize.getValue();
  o.rescaleSlope = rescaleSlope.getValue();
  o.rescaleIntercept = rescaleIntercept.getValue();
  // Everything the task needs is copied into it: on a worker thread it must not read a field.
  const VolumeReader reader = reader_ ? reader_ : VolumeReader(&shapetf::loadVolume);
  auto histogramOut = std::make_shared<shapetf::Histogram>();
  pendingHistogram_ = histogramOut;
  auto task = [name, phantom, o, reader, bins, histogramOut](const shapetf::ProgressCallback& report) {
    if (name.empty() && !(phantom.psfFwhmVoxels >= 0.0f && phantom.psfFwhmVoxels <= 4.0f))
      throw shapetf::Error("phantomPointSpread " + std::to_string(phantom.psfFwhmVoxels) + " is outside [0, 4] (FWHM in voxels)");
    shapetf::Volume v = name.empty() ? shapetf::makeHeadPhantom(phantom) : reader(o, report);
    // The histogram is made before anything changes, so a bad bin count keeps the old state too.
    *histogramOut = shapetf::computeHistogram(v, bins);
    return v;
  };
  jobName_ = name;
  publishing_ = true;
  progress.setValue(0.0f);
  progress.setDefault(TRUE);
  publishing_ = false;
  if (inBackground) {
    job_ = std::make_unique<shapetf::AsyncVolumeLoad>(name.empty() ? "the phantom" : name, task);
    publishing_ = true;
    status.setValue("LOADING");
    status.setDefault(TRUE);
    publishing_ = false;
    if (!poll_) {
      poll_ = std::make_unique<SoTimerSensor>(&SoLoadRaw::pollCB, this);
      poll_->setInterval(SbTime(1.0 / 30.0));
    }
    poll_->schedule();
    return;
  }
  std::shared_ptr<shapetf::Volume> fresh;
  std::string error;
  try {
    fresh = std::make_shared<shapetf::Volume>(task([this](float fraction) {
      setProgress(fraction);
      return !progress_ || progress_(fraction);
    }));
  } catch (const std::exception& e) {
    // std::bad_alloc included: a failed load of any kind keeps the previous volume.
    error = e.what();
  }
  finish(std::move(fresh), error, name);
}

bool SoLoadRaw::pollLoading() {
  if (!job_) return false;
  const float fraction = job_->progress();
  if (fraction != progress.getValue()) {
    setProgress(fraction);
    if (progress_ && !job_->done() && !progress_(fraction)) job_->cancel();
  }
  if (!job_->done()) return true;
  // Taken out before anything is published: a sensor of an output may start the next load.
  const std::unique_ptr<shapetf::AsyncVolumeLoad> job = std::move(job_);
  poll_->unschedule();
  // A cancel that came after the worker ended but before its result was taken still counts.
  if (job->cancelRequested() && job->volume())
    finish(nullptr, (jobName_.empty() ? std::string("the phantom") : jobName_) + ": loading cancelled", jobName_);
  else
    finish(job->volume(), job->error(), jobName_);
  return job_ != nullptr;
}

void SoLoadRaw::pollCB(void* data, SoSensor*) { static_cast<SoLoadRaw*>(data)->pollLoading(); }

void SoLoadRaw::setProgress(float fraction) {
  publishing_ = true;
  progress.setValue(fraction);
  progress.setDefault(TRUE);
  publishing_ = false;
}

void SoLoadRaw::finish(std::shared_ptr<shapetf::Volume> fresh, const std::string& error, const std::string& name) {
  if (!fresh) {
    publishing_ = true;
    status.setValue("FAILED");
    errorMessage.setValue(error.c_str());
    status.setDefault(TRUE);
    errorMessage.setDefault(TRUE);
    publishing_ = false;
    lastKey_.clear(); // the next input change tries again, even back to the same values
    SoDebugError::postWarning("SoLoadRaw", "cannot load %s: %s (keeping the previous volume)",
                              name.empty() ? "the phantom" : name.c_str(), error.c_str());
    return;
  }
  volume_ = std::move(fresh);
  ++revision_;
  setProgress(1.0f);
  publishing_ = true;
  status.setValue(name.empty() ? "PHANTOM" : "LOADED");
  errorMessage.setValue("");
  publish(*volume_, *pendingHistogram_);
  publishing_ = false;
  // histogramBins changed while the worker ran: the next update bins the new volume again.
  if (histogramBins.getValue() != lastBins_) stale_ = true;
}

void SoLoadRaw::publish(const shapetf::Volume& v, const shapetf::Histogram& h) {
  dataRange.setValue(v.minValue, v.maxValue);
  dataUnit.setValue(v.unit.c_str());
  const auto toSb = [](const shapetf::Matrix4& m) {
    return SbMatrix(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1], m[1][2], m[1][3], m[2][0], m[2][1], m[2][2],
                    m[2][3], m[3][0], m[3][1], m[3][2], m[3][3]);
  };
  modelMatrix.setValue(toSb(shapetf::orientedModelMatrix(v)));
  patientMatrix.setValue(toSb(shapetf::volumePatientMatrix(v)));
  loadedDimensions.setValue(v.dims[0], v.dims[1], v.dims[2]);
  loadedSpacing.setValue(v.spacing[0], v.spacing[1], v.spacing[2]);
  setHistogram(h, static_cast<int>(h.counts.size()));
  for (SoField* f : std::vector<SoField*>{&status, &errorMessage, &dataRange, &dataUnit, &modelMatrix, &patientMatrix,
                                          &loadedDimensions, &loadedSpacing})
    f->setDefault(TRUE);
}

void SoLoadRaw::publishHistogram(const shapetf::Volume& v) {
  const int bins = histogramBins.getValue();
  shapetf::Histogram h;
  try {
    h = shapetf::computeHistogram(v, bins);
  } catch (const shapetf::Error& e) {
    errorMessage.setValue(e.what());
    errorMessage.setDefault(TRUE);
    SoDebugError::postWarning("SoLoadRaw", "histogramBins: %s (keeping the previous histogram)", e.what());
    return;
  }
  setHistogram(h, bins);
}

void SoLoadRaw::setHistogram(const shapetf::Histogram& h, int bins) {
  lastBins_ = bins;
  histogram.setNum(static_cast<int>(h.counts.size()));
  histogram.setValues(0, static_cast<int>(h.counts.size()), h.counts.data());
  histogramRange.setValue(h.lo, h.hi);
  histogram.setDefault(TRUE);
  histogramRange.setDefault(TRUE);
}

void SoLoadRaw::startLoading() {
  if (!asynchronous.getValue()) {
    update();
  } else if (stale_) {
    stale_ = false;
    begin(true);
  }
}

void SoLoadRaw::doAction(SoAction* action) {
  startLoading();
  SoLoadedVolumeElement::set(action->getState(), this, volume_, revision_);
}

void SoLoadRaw::GLRender(SoGLRenderAction* action) { SoLoadRaw::doAction(action); }
void SoLoadRaw::callback(SoCallbackAction* action) { SoLoadRaw::doAction(action); }
void SoLoadRaw::getBoundingBox(SoGetBoundingBoxAction* action) { SoLoadRaw::doAction(action); }
void SoLoadRaw::pick(SoPickAction* action) { SoLoadRaw::doAction(action); }
