#pragma once
// What the first bytes of a would-be scene file say it is, before Coin sees it. Internal: used by
// nodes/IvFile.cpp only.
//
// Why: SoDB::readAll does not only read Inventor. A stream without a valid header that starts with
// "MM" goes to Coin 4.0.0's 3D Studio importer, which loops forever on a truncated file (the three
// bytes "MM\x02" stop any Coin program); a file named *.stl goes to its STL reader; "BZ" and gzip
// streams are inflated first; the Inventor binary reader loops on a damaged array count. ShapeTF's
// readers take Inventor ASCII only, so anything else is refused here with what it looks like.

#include <cstddef>
#include <string>

namespace ShapeTF::internal {

class SceneFileSniffer {
public:
  enum class Kind {
    INVENTOR_ASCII,  ///< "#Inventor V1.0/V2.0/V2.1/V2.4/V2.5 ascii": the only kind that is read
    NO_HEADER,       ///< no recognised header and no other format: text for a memory buffer
    INVENTOR_BINARY, ///< refused: Coin's binary reader loops on a damaged array count
    VRML1,
    VRML2,
    THREE_DS,
    STL,
    BZIP2,
    GZIP_DAMAGED,
    EMPTY,
    OTHER            ///< a known non-scene format (DICOM, NIfTI, NRRD, PNG, ...)
  };

  struct Verdict {
    Kind kind = Kind::NO_HEADER;
    bool gzipped = false;
    /// For refusals: "a 3D Studio (.3ds) file", "an Inventor binary file", ...; empty otherwise.
    std::string looksLike;
  };

  /// Looks at `bytes` (the start of the file or all of it; gzip is inflated here, at most the
  /// first few hundred bytes). `name` only matters for STL, which Coin recognises by its suffix.
  static Verdict sniff(const std::string& bytes, const std::string& name);

  /// True when `bytes` start with the gzip magic number.
  static bool isGzip(const std::string& bytes);

  /// Inflates gzip `bytes` into `out`, at most `limit` bytes of output. False (with `out` holding
  /// what was inflated) on a damaged stream, or when the output would exceed `limit`; `complete`
  /// says whether the stream ended within the limit.
  static bool inflate(const std::string& bytes, std::size_t limit, std::string* out, bool* complete);

  /// The refusal text for a verdict: "a 3D Studio (.3ds) file, not an Inventor file (ShapeTF reads
  /// Inventor ASCII scenes, \"#Inventor V2.1 ascii\")"; empty for INVENTOR_ASCII and NO_HEADER.
  static std::string refusal(const Verdict& verdict);
};

} // namespace ShapeTF::internal
