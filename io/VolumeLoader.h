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

/// The format AUTO resolves to for this path (never AUTO). Throws when the path does not exist.
SHAPETF_EXPORT VolumeFormat detectVolumeFormat(const std::string& path);

SHAPETF_EXPORT Volume loadVolume(const VolumeLoadOptions& options, const ProgressCallback& progress = {});

} // namespace shapetf
