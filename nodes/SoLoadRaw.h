#pragma once
/// \file
/// SoLoadRaw: loads a volume (thesis 6.4, SoRadLoadRaw) and hands it to the volume nodes after it.
///
/// With an empty fileName it provides the built-in CT-angiography head phantom
/// (shapetf::makeHeadPhantom with phantomSize and phantomCoverage); otherwise it reads fileName with shapetf::loadVolume():
/// RAW/raw.gz, NRRD (.nrrd, .nhdr, multi-file), NIfTI-1 (.nii, .nii.gz) or a DICOM series (a
/// directory or a file), see docs/volumes.md. The voxels exist once: every renderer shares the
/// node's `std::shared_ptr<const shapetf::Volume>`.
///
/// Loading is lazy: a change of an input field marks the node stale, and the load happens at the
/// next traversal (GLRender, callback, getBoundingBox, pick) or at getVolume()/update(). So fields
/// set one after another (as when a file is read) load once, with all of them. A load whose inputs
/// equal the last attempt's is not repeated. On failure the node keeps its previous volume and
/// outputs, sets status FAILED and errorMessage, and posts an SoDebugError warning naming the file.
/// In every traversal it sets SoLoadedVolumeElement to (volume, revision); revision counts the
/// node's successful loads (renderers compare the volume pointer and the revision).
///
/// With `asynchronous` TRUE a traversal does not wait: it starts the load on a worker thread
/// (shapetf::AsyncVolumeLoad; the thread runs only the plain C++ reader, never Coin) and goes on
/// setting the previous volume (NULL before the first), so the renderers keep drawing it. While the
/// worker runs, status is "LOADING" and `progress` rises; an SoTimerSensor of the node (every 1/30 s,
/// on the thread that processes Coin's sensor queue, e.g. SoQt's main loop) calls pollLoading(),
/// which copies the progress and, once the worker is done, sets the new volume and every output, or
/// FAILED and errorMessage exactly as a synchronous load would. A program without a sensor loop calls
/// pollLoading() itself, or update()/getVolume(), which wait for the worker. Changing an input (say
/// fileName) while a load runs cancels that load when the next one starts, and its result is never
/// published; `cancel` stops it and keeps the previous volume (status FAILED, errorMessage "<file>:
/// loading cancelled") without waiting; destroying the node cancels it. The next load and the
/// destruction wait for the old worker, which stops at the reader's next progress report (between
/// chunks or DICOM files).
///
/// Input fields:
///   - fileName (SoSFString): file or DICOM directory; empty = the phantom. A relative name is tried
///     as given (from the working directory), then from the folder of the .iv file the node was read
///     from. Default "".
///   - format (SoSFEnum Format): AUTO (detect, see VolumeLoader.h), RAW, NRRD, NIFTI, DICOM. Default AUTO.
///   - voxelType (SoSFEnum VoxelType, RAW only): UNSIGNED_BYTE, SIGNED_BYTE, UNSIGNED_SHORT, SHORT,
///     INT, FLOAT. Default UNSIGNED_SHORT.
///   - bitsUsed (SoSFInt32): bits the data uses, 1..16; 0 = from the data (bits needed by the largest
///     stored value, at least 8). A value that needs more bits is an error. Default 0.
///   - dimensions (SoSFVec3i32, RAW only): voxels along x, y, z, each 1..65536, at most 2^31 in all.
///     Default 0 0 0.
///   - spacing (SoSFVec3f, RAW only): voxel size in mm (pixel size x, y and slice distance z), > 0.
///     Default 1 1 1.
///   - byteOrder (SoSFEnum ByteOrder, RAW only): LITTLE or BIG (endian). Default LITTLE.
///   - headerSize (SoSFInt32, RAW only): bytes skipped before the voxels (of the uncompressed
///     stream for .gz), >= 0. Default 0.
///   - rescaleSlope, rescaleIntercept (SoSFFloat, RAW only): data value = slope * sample +
///     intercept (to HU for CT: typically 1 and -1024). slope > 0. Defaults 1 and 0.
///   - phantomSize (SoSFInt32): phantom voxels per axis, 8..512 (spacing 250 mm / size). Default 128.
///   - phantomCoverage (SoSFEnum PhantomCoverage): CTA (a clinical aneurysm CTA's scan range, skull
///     base to just above the circle of Willis, the skull cap outside it) or FULL_HEAD. Default CTA.
///   - phantomPointSpread (SoSFFloat): the phantom's Gaussian point spread, FWHM in voxels, in
///     [0, 4] (outside, or NaN: the load fails naming the field); 0 = none. Default 1 (about a
///     scanner's). At 128^3 (1.95 mm voxels) one voxel leaves the skull's bone edge under-sampled,
///     which draws fine voxel-grid rings where a narrow TF band meets it; 256^3 with 2 voxels has
///     the same spread in mm and no rings (iv/networks/pca.iv uses that).
///   - histogramBins (SoSFInt32): bins of the histogram output, 1..65536. Default 256.
///   - asynchronous (SoSFBool): TRUE loads on a worker thread (see above); FALSE loads in the
///     traversal that finds the node stale, as programs without a main loop (the `shapetf` command,
///     tests) need. Default FALSE (shapetf-view sets TRUE on its networks' loaders).
///   - cancel (SoSFTrigger): stops a running asynchronous load (nothing happens when none runs).
///
/// Output fields, set by the node (read-only: a value set by hand is overwritten by the next load;
/// they are flagged default, so an .iv file written from the node holds only the inputs):
///   - status (SoSFString): one word: "NONE" (nothing loaded yet), "PHANTOM", "LOADED", "LOADING" (an
///     asynchronous load runs; the previous volume is still the current one) or "FAILED" (the last
///     attempt failed or was cancelled; the previous volume, if any, is kept).
///   - errorMessage (SoSFString): why the last attempt failed, "" after a success.
///   - dataRange (SoSFVec2f): smallest and largest data value present (e.g. HU).
///   - dataUnit (SoSFString): "HU" when the values are Hounsfield units (phantom, CT DICOM), else "".
///   - histogram (SoMFFloat): voxel counts per bin (connect the TF editor's histogram to it).
///   - histogramRange (SoSFVec2f): the data values the bins span (= dataRange, or [min, min + 1] for
///     a constant volume); bin b covers [lo + b w, lo + (b + 1) w), w = (hi - lo) / bins.
///   - modelMatrix (SoSFMatrix): maps texture coordinates [0,1]^3 to mm in the patient frame (LPS:
///     +x left, +y posterior, +z superior), the volume centred at the origin and turned by the
///     file's orientation, as the renderer draws it (shapetf::orientedModelMatrix; without an
///     orientation in the file, shapetf::volumeModelMatrix).
///   - patientMatrix (SoSFMatrix): texture coordinates to LPS mm with the file's origin (the full
///     affine, shapetf::volumePatientMatrix; the renderer keeps the volume centred instead).
///   - loadedDimensions (SoSFVec3i32), loadedSpacing (SoSFVec3f, mm): of the current volume.
///   - progress (SoSFFloat): fraction done of the running or last load, 0..1: 0 when a load starts, 1
///     after a success; a failed or cancelled load leaves the fraction it reached. Asynchronous loads
///     update it at each poll; its changes notify its own field sensors and connections but not the
///     scene above the node (a progress tick is no reason to redraw). Default 0.
///
/// File format / defaults:
/// \code
/// SoLoadRaw {
///   fileName ""
///   format AUTO
///   voxelType UNSIGNED_SHORT
///   bitsUsed 0
///   dimensions 0 0 0
///   spacing 1 1 1
///   byteOrder LITTLE
///   headerSize 0
///   rescaleSlope 1
///   rescaleIntercept 0
///   phantomSize 128
///   phantomCoverage CTA
///   phantomPointSpread 1
///   histogramBins 256
///   asynchronous FALSE
///   status "NONE"
///   errorMessage ""
///   dataRange 0 0
///   dataUnit ""
///   histogram [ ]
///   histogramRange 0 0
///   modelMatrix 1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1
///   patientMatrix 1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1
///   loadedDimensions 0 0 0
///   loadedSpacing 1 1 1
///   progress 0
/// }
/// \endcode
/// (The trigger `cancel` is not written.)

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFMatrix.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/fields/SoSFTrigger.h>
#include <Inventor/fields/SoSFVec2f.h>
#include <Inventor/fields/SoSFVec3f.h>
#include <Inventor/fields/SoSFVec3i32.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

class SoSensor;
class SoTimerSensor;

namespace shapetf {
class AsyncVolumeLoad;
struct Histogram;
}

/// Loads a volume (or makes the phantom) and sets it for the volume nodes after it; see the file
/// description. Used from Coin's thread only; the worker of an asynchronous load never touches
/// the node.
class SHAPETF_EXPORT SoLoadRaw : public SoNode {
  SO_NODE_HEADER(SoLoadRaw);

public:
  /// Values of `format` (shapetf::VolumeFormat).
  enum Format {
    AUTO,  ///< Detect from the path and content (shapetf::detectVolumeFormat()).
    RAW,   ///< Headerless, described by the RAW fields.
    NRRD,  ///< NRRD (.nrrd, .nhdr).
    NIFTI, ///< NIfTI-1 (.nii, .nii.gz, .hdr/.img).
    DICOM  ///< A DICOM series directory or file.
  };
  /// Values of `voxelType` (shapetf::VoxelType), for RAW files.
  enum VoxelType {
    UNSIGNED_BYTE,  ///< 8-bit unsigned.
    SIGNED_BYTE,    ///< 8-bit signed.
    UNSIGNED_SHORT, ///< 16-bit unsigned.
    SHORT,          ///< 16-bit signed (common for CT).
    INT,            ///< 32-bit signed.
    FLOAT           ///< 32-bit float (NaN and infinities refused).
  };
  /// Values of `byteOrder`, for RAW files.
  enum ByteOrder {
    LITTLE, ///< Least significant byte first.
    BIG     ///< Most significant byte first.
  };
  /// Values of `phantomCoverage` (shapetf::HeadPhantomCoverage).
  enum PhantomCoverage {
    CTA,      ///< A clinical aneurysm CTA's scan range: the skull cap is outside it (-1000 HU).
    FULL_HEAD ///< The whole head, skull cap included.
  };

  /// Registers the class and SoLoadedVolumeElement, enabled in SoGLRenderAction,
  /// SoCallbackAction, SoGetBoundingBoxAction and SoPickAction (ShapeTF::init() calls it; further
  /// calls return at once).
  static void initClass();
  /// A node with the defaults of the File format block; stale, so the first traversal loads (the
  /// phantom, with an empty fileName).
  SoLoadRaw();
  SoLoadRaw(const SoLoadRaw&) = delete;
  SoLoadRaw& operator=(const SoLoadRaw&) = delete;

  // Inputs.
  /// File or DICOM directory; "" = the phantom. Relative: tried from the working directory, then
  /// from the folder of the .iv file the node was read from. Default "".
  SoSFString fileName;
  /// Format enum: the reader (AUTO detects). Default AUTO.
  SoSFEnum format;
  /// VoxelType enum: the sample type of a RAW file. Default UNSIGNED_SHORT.
  SoSFEnum voxelType;
  /// Bits the data uses, 1..16; 0 = from the data (at least 8). Outside [0, 16], or a stored value
  /// needing more bits: the load fails (status FAILED). Default 0.
  SoSFInt32 bitsUsed;
  /// RAW: voxels along x, y, z, each 1..65536, at most 2^31 in all (else the load fails). Default
  /// 0 0 0.
  SoSFVec3i32 dimensions;
  /// RAW: voxel size in mm along x, y, z, each finite and > 0 (else the load fails). Default 1 1 1.
  SoSFVec3f spacing;
  /// ByteOrder enum: RAW byte order. Default LITTLE.
  SoSFEnum byteOrder;
  /// RAW: bytes before the voxels (of the uncompressed stream for .gz), >= 0 (negative: the load
  /// fails). Default 0.
  SoSFInt32 headerSize;
  /// RAW: data value = rescaleSlope * sample + rescaleIntercept; finite and > 0 (else the load
  /// fails). Default 1.
  SoSFFloat rescaleSlope;
  /// RAW: the intercept of that rescale, data units (-1024 for CT stored unsigned), finite.
  /// Default 0.
  SoSFFloat rescaleIntercept;
  /// Phantom voxels per axis, 8..512 (spacing 250 mm / size; outside: the load fails). Default
  /// 128.
  SoSFInt32 phantomSize;
  /// PhantomCoverage enum: what the phantom's scan covers. Default CTA.
  SoSFEnum phantomCoverage;
  /// The phantom's point spread, FWHM in voxels, [0, 4] (outside or NaN: the load fails). Default 1.
  SoSFFloat phantomPointSpread;
  /// Bins of `histogram`, 1..65536. Outside: in a new load the load fails (the previous volume
  /// stays); when only the bins changed, errorMessage names the problem, a warning is posted and
  /// the previous histogram stays (status unchanged). Default 256.
  SoSFInt32 histogramBins;
  SoSFBool asynchronous; ///< TRUE: load on a worker thread, the traversal does not wait. Default FALSE.
  SoSFTrigger cancel;    ///< Stops a running asynchronous load (status FAILED, previous volume kept).

  // Outputs (read-only).
  /// Output: "NONE", "PHANTOM", "LOADED", "LOADING" or "FAILED" (see the file description).
  /// Default "NONE".
  SoSFString status;
  /// Output: why the last attempt failed (the reader's message, naming the file), "" after a
  /// success. Default "".
  SoSFString errorMessage;
  /// Output: smallest and largest data value present (Volume::minValue, maxValue; HU for CT).
  /// Default 0 0.
  SoSFVec2f dataRange;
  /// Output: "HU" for Hounsfield units (phantom, CT DICOM), else "". Default "".
  SoSFString dataUnit;
  /// Output: voxel counts per bin, histogramBins entries over histogramRange. Default empty.
  SoMFFloat histogram;
  /// Output: the data values the bins span: dataRange, or [min, min + 1] for a constant volume.
  /// Default 0 0.
  SoSFVec2f histogramRange;
  /// Output: texture coordinates [0, 1]^3 to the centred, oriented box in LPS mm
  /// (shapetf::orientedModelMatrix). Default identity.
  SoSFMatrix modelMatrix;
  /// Output: texture coordinates to LPS mm with the file's origin (shapetf::volumePatientMatrix).
  /// Default identity.
  SoSFMatrix patientMatrix;
  /// Output: dims of the current volume. Default 0 0 0.
  SoSFVec3i32 loadedDimensions;
  /// Output: spacing of the current volume, mm. Default 1 1 1.
  SoSFVec3f loadedSpacing;
  SoSFFloat progress; ///< Fraction done of the running or last load, 0..1 (read-only). Default 0.

  /// Reads a file for the node: shapetf::loadVolume() by default. Asynchronous loads call it on the
  /// worker thread, so it must not touch Coin; it reports progress and stops (throws) when the
  /// callback returns false, as loadVolume() does.
  using VolumeReader =
      std::function<shapetf::Volume(const shapetf::VolumeLoadOptions& options, const shapetf::ProgressCallback& progress)>;

  /// Loads now if an input changed since the last attempt (waiting for a running asynchronous load);
  /// the current volume (NULL before the first successful load). As update(): a pending load runs
  /// on the calling thread whatever `asynchronous` says.
  std::shared_ptr<const shapetf::Volume> getVolume();
  /// Counts successful loads; 0 before the first.
  std::uint64_t getRevision() const { return revision_; }
  /// Loads now, on the calling thread, if an input changed since the last attempt (a running
  /// asynchronous load for older inputs is then cancelled and its result dropped), and waits for a
  /// running asynchronous load to end (in both modes the outputs are final on return). True when
  /// the node has a volume (a failed load keeps the previous one).
  bool update();
  /// What a traversal does first: starts the load an input change asked for now, on the worker when
  /// `asynchronous` is TRUE (returning at once), else as update().
  void startLoading();
  /// Takes what the worker of an asynchronous load has done: sets `progress`, and when the worker is
  /// done, the new volume and outputs (or FAILED). Never blocks. True while a load still runs. The
  /// node's timer sensor calls it; call it where no sensor queue is processed.
  bool pollLoading();
  /// True while an asynchronous load runs (until pollLoading() or update() takes its result).
  bool isLoading() const { return job_ != nullptr; }
  /// Called with the fraction done of file loads; returning false cancels (a failure that keeps the
  /// previous volume). Synchronous loads call it during the read; asynchronous ones from
  /// pollLoading(), on the thread of the sensor queue, when the fraction has changed. The phantom
  /// reports no fractions. Empty by default.
  void setProgressCallback(shapetf::ProgressCallback callback) { progress_ = std::move(callback); }
  /// Replaces the file reader (an empty function restores shapetf::loadVolume()); see VolumeReader.
  /// Takes effect from the next load (a running one keeps its reader). Not used for the phantom.
  void setVolumeReader(VolumeReader reader) { reader_ = std::move(reader); }

  /// startLoading(), then sets SoLoadedVolumeElement to (this node, the current volume, revision)
  /// in the action's state; with an asynchronous load running, the current volume is the previous
  /// one (NULL before the first).
  void doAction(SoAction* action) override;
  /// As doAction().
  void GLRender(SoGLRenderAction* action) override;
  /// As doAction().
  void callback(SoCallbackAction* action) override;
  /// As doAction() (the node adds no geometry of its own).
  void getBoundingBox(SoGetBoundingBoxAction* action) override;
  /// As doAction().
  void pick(SoPickAction* action) override;
  /// A change of an input field marks the node stale (outputs set by the node do not); a touch of
  /// `cancel` cancels the running asynchronous load. Every notification goes on to the parents,
  /// except one from `progress`, which only reaches that field's own sensors and connections.
  void notify(SoNotList* list) override;
  /// Reads the fields and remembers the folder of the .iv file being read (when it is a file on
  /// disk; a memory buffer gives none), from which a relative fileName is resolved.
  SbBool readInstance(SoInput* in, unsigned short flags) override;
  /// copy() keeps the folder of the .iv file the original was read from, so that a relative
  /// fileName still finds its file from the copy. The volume is not copied: the copy loads its own
  /// at its first traversal.
  void copyContents(const SoFieldContainer* from, SbBool copyConnections) override;

protected:
  /// Stops polling, then cancels a running asynchronous load and waits for its worker to stop (at
  /// the reader's next progress report).
  ~SoLoadRaw() override;

private:
  bool isOutput(const SoField* field) const;
  std::string inputKey() const;
  void begin(bool inBackground);
  void finish(std::shared_ptr<shapetf::Volume> fresh, const std::string& error, const std::string& name);
  void setProgress(float fraction);
  void publish(const shapetf::Volume& volume, const shapetf::Histogram& histogram);
  void publishHistogram(const shapetf::Volume& volume);
  void setHistogram(const shapetf::Histogram& histogram, int bins);
  static void pollCB(void* data, SoSensor* sensor);

  std::shared_ptr<const shapetf::Volume> volume_;
  std::uint64_t revision_ = 0;
  std::string resolvedFileName() const;

  std::string lastKey_;
  std::string baseDir_; // folder of the .iv file this node was read from
  int lastBins_ = 0;
  bool stale_ = true;
  bool publishing_ = false;
  shapetf::ProgressCallback progress_;
  VolumeReader reader_;
  std::unique_ptr<shapetf::AsyncVolumeLoad> job_; // the running asynchronous load, if any
  std::string jobName_;
  std::shared_ptr<shapetf::Histogram> pendingHistogram_; // made by the running or last load
  std::unique_ptr<SoTimerSensor> poll_;
};
