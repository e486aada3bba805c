#pragma once
/// \file
/// A structural check of a DICOM Part 10 file before GDCM parses it. Debian's GDCM 3.0 is built
/// with assertions on, and some malformed files (a file meta group cut short, an element length
/// past the end of the file) end the whole process in an assert instead of an error; fuzzing
/// found them (tests/fuzz/FuzzDicom.cpp). This walk refuses such files with a reason first.
///
/// Checked: the 128-byte preamble and "DICM"; every element of the file meta group (0002) is
/// explicit VR little endian with a known VR and a length inside the file; the meta group is
/// followed by a data set; the top-level elements of the data set, in the transfer syntax the
/// meta group names (implicit or explicit VR, little or big endian; compressed syntaxes are
/// explicit little endian), have lengths inside the file. An element of undefined length (a
/// sequence or encapsulated pixel data) ends the walk: its items are left to GDCM.

#include <ShapeTF/ShapeTFExport.h>

#include <string>

namespace shapetf {

/// True when `file` passes the walk above; otherwise false with the reason in `problem`.
SHAPETF_EXPORT bool checkDicomStructure(const std::string& file, std::string* problem);

} // namespace shapetf
