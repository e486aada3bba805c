#pragma once
/// \file
/// The front door for loading a volume: picks the reader by `options.format`, or for AUTO by what
/// the path is and holds:
///   1. a directory: DICOM series;
///   2. the file's content: "NRRD000" on the first line: NRRD; sizeof_hdr 348 with magic "n+1"/"ni1"
///      (also inside gzip): NIfTI-1; "DICM" at byte 128: DICOM;
///   3. the name: .nrrd/.nhdr: NRRD; .nii/.nii.gz/.hdr: NIfTI; .dcm/.dicom/.ima: DICOM (a file with
///      such a name whose content says otherwise is read by its content);
///   4. anything else: RAW, described by the options' raw fields.
/// Every failure is a shapetf::Error naming the file and the problem; nothing is allocated for
/// dimensions outside the limits of VolumeLoadOptions.h.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <string>

namespace shapetf {

/// The format AUTO resolves to for this path (never AUTO), by the rules above (content before
/// name). Reads at most the first 348 bytes (decompressed when gzip) and 132 bytes for the DICOM
/// test. Throws shapetf::Error "PATH: no such file or directory" when the path does not exist.
SHAPETF_EXPORT VolumeFormat detectVolumeFormat(const std::string& path);

/// Loads options.fileName with the reader of options.format (AUTO: detectVolumeFormat()). RAW uses
/// every option; NRRD, NIfTI and DICOM use only fileName and bitsUsed (their headers give the rest).
/// Progress: 0 at the start, the reader's own fractions, 1 at the end; a callback returning false
/// cancels ("FILE: loading cancelled"). Throws shapetf::Error for an empty file name ("loadVolume:
/// no file name given"), bitsUsed outside [0, 16], a path AUTO finds no header format in while the
/// dimensions are 0 0 0 ("FILE: not a NRRD, NIfTI or DICOM file; reading it as RAW needs its
/// dimensions, voxel type and byte order"), and every error of the chosen reader. Keeps no state of
/// its own and touches no Coin object, so it may run on a worker thread (SoLoadRaw does);
/// `progress` is called on the calling thread.
SHAPETF_EXPORT Volume loadVolume(const VolumeLoadOptions& options, const ProgressCallback& progress = {});

} // namespace shapetf
