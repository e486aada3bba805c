#pragma once
/// \file
/// A structural check of a DICOM Part 10 file before GDCM parses it.
///
/// GDCM 3.0.21 aborts the whole program (assert) on some malformed files, for example an element
/// longer than the file, in the File Meta Information or in the data set (it then retries in a
/// compatibility mode that asserts). So the file's element structure is walked first, without
/// interpreting values: a Transfer Syntax UID in the meta group, tags, VRs (one of the 34 DICOM VRs
/// in explicit VR syntaxes), lengths within
/// their parent, sequences and items of undefined length closed by their delimiters, at most 16
/// levels deep. Implicit and explicit VR little endian and explicit big endian data sets are walked;
/// a deflated data set only has its meta group checked. A file GDCM would have to "recover" from is
/// refused with a message naming the element.

#include <ShapeTF/ShapeTFExport.h>

#include <string>

namespace shapetf {

/// False when the file has no "DICM" preamble at byte 128 (not a Part 10 file). Throws
/// shapetf::Error naming the file and the element when the structure is broken.
SHAPETF_EXPORT bool checkDicomStructure(const std::string& file);

} // namespace shapetf
