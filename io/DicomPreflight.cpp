#include <ShapeTF/io/DicomPreflight.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace shapetf {
namespace {

constexpr std::uint32_t kUndefinedLength = 0xffffffffu;

bool isLongVr(const char* vr) {
  static const char* const kLong[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
  for (const char* l : kLong)
    if (vr[0] == l[0] && vr[1] == l[1]) return true;
  return false;
}

bool isVr(const char* vr) { return vr[0] >= 'A' && vr[0] <= 'Z' && vr[1] >= 'A' && vr[1] <= 'Z'; }

class Walker {
public:
  Walker(const std::vector<unsigned char>& bytes, bool bigEndian) : b_(bytes), big_(bigEndian) {}

  std::uint16_t u16(std::size_t at) const {
    return big_ ? static_cast<std::uint16_t>(b_[at] << 8 | b_[at + 1]) : static_cast<std::uint16_t>(b_[at] | b_[at + 1] << 8);
  }
  std::uint32_t u32(std::size_t at) const {
    return big_ ? (std::uint32_t(u16(at)) << 16 | u16(at + 2)) : (u16(at) | std::uint32_t(u16(at + 2)) << 16);
  }

  // One element at `pos`: sets group, vr, the value's offset and length; false with a reason
  // when the header or the value does not fit.
  bool element(std::size_t pos, bool explicitVr, std::uint16_t& group, std::string& vr, std::size_t& valueAt,
               std::uint32_t& length, std::string* problem) const {
    const std::size_t size = b_.size();
    if (pos + 8 > size) return fail(problem, "an element header at byte " + std::to_string(pos) + " is cut off");
    group = u16(pos);
    const bool delimiter = group == 0xfffe;
    if (explicitVr && !delimiter) {
      const char code[2] = {static_cast<char>(b_[pos + 4]), static_cast<char>(b_[pos + 5])};
      if (!isVr(code)) return fail(problem, "no valid VR at byte " + std::to_string(pos + 4));
      vr.assign(code, 2);
      if (isLongVr(code)) {
        if (pos + 12 > size) return fail(problem, "an element header at byte " + std::to_string(pos) + " is cut off");
        length = u32(pos + 8);
        valueAt = pos + 12;
      } else {
        length = u16(pos + 6);
        valueAt = pos + 8;
      }
    } else {
      vr.clear();
      length = u32(pos + 4);
      valueAt = pos + 8;
    }
    if (length != kUndefinedLength && valueAt + length > size) {
      return fail(problem, "the element at byte " + std::to_string(pos) + " claims " + std::to_string(length) +
                               " bytes, past the end of the file");
    }
    return true;
  }

private:
  static bool fail(std::string* problem, const std::string& why) {
    if (problem) *problem = why;
    return false;
  }
  const std::vector<unsigned char>& b_;
  bool big_;
};

} // namespace

bool checkDicomStructure(const std::string& file, std::string* problem) {
  auto fail = [&](const std::string& why) {
    if (problem) *problem = file + ": not a well-formed DICOM file: " + why;
    return false;
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail("cannot open it");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 132 || std::memcmp(bytes.data() + 128, "DICM", 4) != 0) {
    return fail("no \"DICM\" after the 128-byte preamble (files without a Part 10 header are not read)");
  }
  const Walker little(bytes, false);
  std::size_t pos = 132;
  std::string syntax;
  std::string why;
  while (true) {
    if (pos + 4 > bytes.size()) return fail("the file ends inside or right after the file meta group");
    if (little.u16(pos) != 0x0002) break;
    std::uint16_t group = 0;
    std::string vr;
    std::size_t valueAt = 0;
    std::uint32_t length = 0;
    if (!little.element(pos, true, group, vr, valueAt, length, &why)) return fail("file meta group: " + why);
    if (length == kUndefinedLength) return fail("file meta group: an element of undefined length");
    if (little.u16(pos + 2) == 0x0010) {
      syntax.assign(reinterpret_cast<const char*>(bytes.data() + valueAt), length);
      while (!syntax.empty() && (syntax.back() == '\0' || syntax.back() == ' ')) syntax.pop_back();
    }
    pos = valueAt + length;
  }
  const bool implicitVr = syntax == "1.2.840.10008.1.2";
  const bool bigEndian = syntax == "1.2.840.10008.1.2.2";
  const Walker data(bytes, bigEndian);
  for (int count = 0; pos < bytes.size() && count < 1000000; ++count) {
    std::uint16_t group = 0;
    std::string vr;
    std::size_t valueAt = 0;
    std::uint32_t length = 0;
    if (!data.element(pos, !implicitVr, group, vr, valueAt, length, &why)) return fail("data set: " + why);
    if (length == kUndefinedLength) return true;
    pos = valueAt + length;
  }
  return true;
}

} // namespace shapetf
