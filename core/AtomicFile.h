#pragma once
/// \file
/// Writing a file so that a failure never leaves a half-written target: the contents go to a
/// temporary file in the same folder, are flushed to disk, and the temporary is renamed over the
/// target (an atomic replace on POSIX file systems). On any failure the temporary is removed, the
/// old target is left as it was, and shapetf::Error names the file and the reason.

#include <ShapeTF/ShapeTFExport.h>

#include <string>

namespace shapetf {

/// Replaces `path` by `contents` through a temporary file in the same folder (see above); throws
/// shapetf::Error naming the file and the reason, leaving the old file as it was.
SHAPETF_EXPORT void writeFileAtomically(const std::string& path, const std::string& contents);

} // namespace shapetf
