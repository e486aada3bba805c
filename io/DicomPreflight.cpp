#include <ShapeTF/io/DicomPreflight.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace shapetf {
namespace {

constexpr std::uint32_t kUndefined = 0xffffffffu;
constexpr int kMaxDepth = 16;

class Walker {
public:
  Walker(const std::string& file, const std::string& bytes) : file_(file), b_(bytes) {}

  // Walks elements in [pos, end) until end, or until an item/sequence delimiter when `delimited`.
  // Returns the position after the last element (after the delimiter when one ended the walk).
  // With `onlyGroup` >= 0 the walk stops before the first element of another group (the meta group).
  std::size_t walk(std::size_t pos, std::size_t end, bool explicitVr, bool big, int depth, bool delimited,
                   long onlyGroup = -1) {
    if (depth > kMaxDepth) fail(pos, "sequences nest more than 16 levels deep");
    while (pos < end) {
      if (onlyGroup >= 0 && (pos + 2 > end || u16(pos, big) != static_cast<std::uint32_t>(onlyGroup))) return pos;
      if (pos + 8 > end) fail(pos, "the file ends inside an element header");
      const std::uint32_t group = u16(pos, big), element = u16(pos + 2, big);
      if (group == 0xfffe) {
        const std::uint32_t length = u32(pos + 4, big);
        if (element == 0xe00d && delimited) return pos + 8; // item delimiter
        fail(pos, "item tag (FFFE," + hex(element) + ") outside a sequence (length " + std::to_string(length) + ")");
      }
      std::size_t header = 8;
      std::uint32_t length = 0;
      std::string vr;
      if (explicitVr) {
        vr = b_.substr(pos + 4, 2);
        static const char* const vrs[] = {"AE", "AS", "AT", "CS", "DA", "DS", "DT", "FL", "FD", "IS", "LO",
                                          "LT", "OB", "OD", "OF", "OL", "OV", "OW", "PN", "SH", "SL", "SQ",
                                          "SS", "ST", "SV", "TM", "UC", "UI", "UL", "UN", "UR", "US", "UT", "UV"};
        if (std::none_of(std::begin(vrs), std::end(vrs), [&](const char* v) { return vr == v; }))
          fail(pos, "element " + tag(group, element) + " has no valid VR");
        static const char* const longVrs[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
        if (std::any_of(std::begin(longVrs), std::end(longVrs), [&](const char* v) { return vr == v; })) {
          if (pos + 12 > end) fail(pos, "the file ends inside element " + tag(group, element));
          header = 12;
          length = u32(pos + 8, big);
        } else {
          length = u16(pos + 6, big);
        }
      } else {
        length = u32(pos + 4, big);
      }
      if (explicitVr) checkImageAttribute(pos, header, group, element, vr, length);
      pos += header;
      if (length == kUndefined) {
        if (explicitVr && vr != "SQ" && vr != "UN" && !(group == 0x7fe0 && element == 0x0010))
          fail(pos, "element " + tag(group, element) + " of VR " + vr + " has an undefined length");
        // Content of an undefined-length UN is implicit VR little endian.
        const bool innerExplicit = explicitVr && vr != "UN";
        pos = items(pos, end, innerExplicit, vr == "UN" ? false : big, depth + 1, group == 0x7fe0);
      } else {
        if (length > end - pos)
          fail(pos, "element " + tag(group, element) + " of " + std::to_string(length) + " bytes runs past the end of " +
                        (depth ? "its item" : "the file"));
        if (vr == "SQ") items(pos, pos + length, explicitVr, big, depth + 1, false);
        if (group == 0x0002 && element == 0x0010) syntax_ = b_.substr(pos, length);
        pos += length;
      }
    }
    if (delimited) fail(pos, "an item has no delimiter");
    return pos;
  }

private:
  // GDCM reads these attributes with a fixed VR (and US ones with one value) and asserts when the
  // file says otherwise; UN is left to GDCM, which converts it.
  void checkImageAttribute(std::size_t pos, std::size_t header, std::uint32_t group, std::uint32_t element,
                           const std::string& vr, std::uint32_t length) {
    struct Expected {
      std::uint32_t group, element;
      const char* vr;
    };
    static const Expected kExpected[] = {
        {0x0008, 0x0060, "CS"}, {0x0018, 0x0050, "DS"}, {0x0018, 0x0088, "DS"}, {0x0020, 0x000e, "UI"},
        {0x0020, 0x0013, "IS"}, {0x0020, 0x0032, "DS"}, {0x0020, 0x0037, "DS"}, {0x0028, 0x0002, "US"},
        {0x0028, 0x0004, "CS"}, {0x0028, 0x0006, "US"}, {0x0028, 0x0008, "IS"}, {0x0028, 0x0010, "US"},
        {0x0028, 0x0011, "US"}, {0x0028, 0x0030, "DS"}, {0x0028, 0x0100, "US"}, {0x0028, 0x0101, "US"},
        {0x0028, 0x0102, "US"}, {0x0028, 0x0103, "US"}, {0x0028, 0x1050, "DS"}, {0x0028, 0x1051, "DS"},
        {0x0028, 0x1052, "DS"}, {0x0028, 0x1053, "DS"}, {0x0028, 0x1054, "LO"}};
    // The retired Recognition Code makes GDCM assert unless it names ACR-NEMA or MIPS 2.0.
    const std::size_t shown = std::min<std::size_t>(length, 8);
    if (group == 0x0008 && element == 0x0010 && pos + header + shown <= b_.size()) {
      const std::string value = b_.substr(pos + header, shown);
      if (value.compare(0, 8, "ACR-NEMA") != 0 && value.compare(0, 7, "ACRNEMA") != 0 && value.compare(0, 8, "MIPS 2.0") != 0)
        fail(pos, "element (0008,0010) Recognition Code is neither ACR-NEMA nor MIPS 2.0");
    }
    for (const Expected& e : kExpected) {
      if (e.group != group || e.element != element || vr == "UN") continue;
      if (vr != e.vr) fail(pos, "element " + tag(group, element) + " has VR " + vr + ", not " + e.vr);
      if (vr == "US" && length != 2) fail(pos, "element " + tag(group, element) + " holds " + std::to_string(length) + " bytes, not one US value");
    }
  }

  // Items of a sequence (or fragments of encapsulated pixel data) from pos; an undefined-length
  // sequence ends with its delimiter, a defined one at `end`.
  std::size_t items(std::size_t pos, std::size_t end, bool explicitVr, bool big, int depth, bool fragments) {
    while (pos < end) {
      if (pos + 8 > end) fail(pos, "the file ends inside an item header");
      const std::uint32_t group = u16(pos, big), element = u16(pos + 2, big), length = u32(pos + 4, big);
      pos += 8;
      if (group == 0xfffe && element == 0xe0dd) return pos; // sequence delimiter
      if (group != 0xfffe || element != 0xe000) fail(pos - 8, tag(group, element) + " where an item must be");
      if (length == kUndefined) {
        if (fragments) fail(pos - 8, "a pixel data fragment has an undefined length");
        pos = walk(pos, end, explicitVr, big, depth, true);
      } else {
        if (length > end - pos) fail(pos - 8, "an item of " + std::to_string(length) + " bytes runs past its sequence");
        if (!fragments) walk(pos, pos + length, explicitVr, big, depth, false);
        pos += length;
      }
    }
    return pos;
  }

  std::uint32_t u16(std::size_t at, bool big) const {
    const auto a = static_cast<unsigned char>(b_[at]), c = static_cast<unsigned char>(b_[at + 1]);
    return big ? (a << 8 | c) : (c << 8 | a);
  }
  std::uint32_t u32(std::size_t at, bool big) const {
    return big ? (u16(at, true) << 16 | u16(at + 2, true)) : (u16(at + 2, false) << 16 | u16(at, false));
  }
  static std::string hex(std::uint32_t v) {
    char t[8];
    std::snprintf(t, sizeof t, "%04X", static_cast<unsigned>(v & 0xffff));
    return t;
  }
  static std::string tag(std::uint32_t g, std::uint32_t e) { return "(" + hex(g) + "," + hex(e) + ")"; }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw Error(file_ + ": malformed DICOM file at byte " + std::to_string(at) + ": " + what);
  }

  const std::string& file_;
  const std::string& b_;

public:
  /// The Transfer Syntax UID met in the walk, padding removed.
  std::string syntax() const {
    std::string t = syntax_;
    while (!t.empty() && (t.back() == '\0' || t.back() == ' ')) t.pop_back();
    return t;
  }

private:
  std::string syntax_;
};

} // namespace

bool checkDicomStructure(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 132 || bytes.compare(128, 4, "DICM") != 0) return false;
  Walker w(file, bytes);
  // The meta group is always explicit VR little endian; the data set follows in its syntax.
  const std::size_t dataSet = w.walk(132, bytes.size(), true, false, 0, false, 0x0002);
  const std::string ts = w.syntax();
  if (ts.empty()) throw Error(file + ": malformed DICOM file: the meta group has no Transfer Syntax UID (0002,0010)");
  if (ts.find_first_not_of("0123456789.") != std::string::npos)
    throw Error(file + ": malformed DICOM file: the Transfer Syntax UID is not a UID (digits and dots)");
  // The group length, when there, must match the meta group GDCM will read.
  if (bytes.compare(132, 6, std::string("\x02\x00\x00\x00UL", 6)) == 0 && bytes.size() >= 144) {
    const auto b = [&](std::size_t at) { return static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at])); };
    const std::uint64_t length = b(140) | b(141) << 8 | b(142) << 16 | b(143) << 24;
    if (length != dataSet - 144)
      throw Error(file + ": malformed DICOM file: the meta group length (0002,0000) says " + std::to_string(length) +
                  " bytes, the group has " + std::to_string(dataSet - 144));
  }
  if (dataSet >= bytes.size()) throw Error(file + ": malformed DICOM file: there is no data set after the meta group");
  if (ts == "1.2.840.10008.1.2.1.99") return true; // deflated: GDCM inflates it, nothing to walk here
  if (ts == "1.2.840.10008.1.2") w.walk(dataSet, bytes.size(), false, false, 0, false);
  else w.walk(dataSet, bytes.size(), true, ts == "1.2.840.10008.1.2.2", 0, false);
  return true;
}

} // namespace shapetf
