#pragma once
// The header of a NRRD file (io/NrrdReader.cpp): its fields, and the parsing of the fields that
// give the voxel type, spacing and patient orientation. Every error names the file and the field.
// Internal.

#include <ShapeTF/core/Volume.h>
#include <ShapeTF/io/VolumeLoadOptions.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shapetf::internal::nrrd {

/// The header's fields, keyed by lower-case name without spaces ("data file" is "datafile").
struct Header {
  std::map<std::string, std::string> fields;
  std::vector<std::string> listFiles; ///< lines after "data file: LIST"
  std::uint64_t dataStart = 0;        ///< bytes up to and including the blank line (attached data)
  bool attached = false;
};

/// Reads the header of `file` (the magic line checked; "key:=value" pairs and comments skipped).
Header parseHeader(const std::string& file);
/// The field `key`; an error when the header has none.
const std::string& need(const Header& h, const std::string& file, const std::string& key);
/// The voxel type of a "type" value (NRRD's names and aliases, case-insensitive).
VoxelType parseType(const std::string& file, const std::string& t);
/// `text` as an integer of `field`.
long parseInt(const std::string& file, const std::string& field, const std::string& text);
/// The words of `s` split at white space.
std::vector<std::string> words(const std::string& s);
std::string lower(std::string s);
/// The voxel spacing of the first `dimension` axes: "spacings" or else the lengths of the
/// "space directions" vectors; 1 where neither says.
std::array<float, 3> parseSpacing(const Header& h, const std::string& file, int dimension);
/// Patient orientation from "space directions" and "space origin" of a 3D volume, converted from
/// the named "space" to LPS: RAS and LAS change sign; 3D-left-handed mirrors z (a left-handed world
/// as LPS with the slices running inferior); other spaces without anatomical names (scanner-xyz,
/// 3D-right-handed) are taken as LPS. A left-handed space without directions (as VTK's headsq)
/// means the identity in that space.
void parseOrientation(const Header& h, const std::string& file, int dimension, Volume& vol);

} // namespace shapetf::internal::nrrd
