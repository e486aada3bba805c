#include "VolumeTestFiles.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/DicomPreflight.h>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>

using namespace shapetf;

namespace {

std::string le16(std::uint16_t v) { return std::string{char(v & 0xff), char(v >> 8)}; }
std::string le32(std::uint32_t v) { return le16(std::uint16_t(v & 0xffff)) + le16(std::uint16_t(v >> 16)); }
std::string tag(std::uint16_t g, std::uint16_t e) { return le16(g) + le16(e); }
std::string shortEl(std::uint16_t g, std::uint16_t e, const char* vr, const std::string& v) {
  return tag(g, e) + vr + le16(std::uint16_t(v.size())) + v;
}
std::string longEl(std::uint16_t g, std::uint16_t e, const char* vr, std::uint32_t length) {
  return tag(g, e) + vr + std::string(2, '\0') + le32(length);
}
const std::string kItem = tag(0xfffe, 0xe000) + le32(0xffffffff);
const std::string kItemEnd = tag(0xfffe, 0xe00d) + le32(0);
const std::string kSeqEnd = tag(0xfffe, 0xe0dd) + le32(0);

std::string part10(const std::string& dataSet, const std::string& syntax = std::string("1.2.840.10008.1.2.1") + '\0') {
  return std::string(128, '\0') + "DICM" + shortEl(0x0002, 0x0010, "UI", syntax) + dataSet;
}

bool check(const std::string& name, const std::string& bytes) {
  const std::string path = test::makeTempDir("preflight") + "/" + name;
  test::writeBytes(path, bytes);
  return checkDicomStructure(path);
}

} // namespace

TEST_CASE("dicom preflight: nested sequences of undefined and defined length pass", "[dicom][preflight]") {
  const std::string inner = shortEl(0x0008, 0x1150, "UI", std::string("1.2") + '\0');
  const std::string seq = longEl(0x0008, 0x1140, "SQ", 0xffffffff) + kItem + inner + kItemEnd + kSeqEnd;
  const std::string defined = longEl(0x0008, 0x1115, "SQ", std::uint32_t(8 + inner.size())) + tag(0xfffe, 0xe000) +
                              le32(std::uint32_t(inner.size())) + inner;
  CHECK(check("ok.dcm", part10(seq + defined + shortEl(0x0028, 0x0010, "US", le16(2)))));
  // Implicit VR little endian: tag and 4-byte length only.
  CHECK(check("implicit.dcm", part10(tag(0x0028, 0x0010) + le32(2) + le16(2), std::string("1.2.840.10008.1.2") + '\0')));
  CHECK_FALSE(check("plain.dcm", std::string(200, 'x')));
}

TEST_CASE("dicom preflight: broken structures are refused with the element named", "[dicom][preflight][errors]") {
  const std::string inner = shortEl(0x0008, 0x1150, "UI", std::string("1.2") + '\0');
  CHECK_THROWS_WITH(check("nodelim.dcm", part10(longEl(0x0008, 0x1140, "SQ", 0xffffffff) + kItem + inner)),
                    Catch::Contains("nodelim.dcm") && Catch::Contains("an item has no delimiter"));
  CHECK_THROWS_WITH(check("undef.dcm", part10(longEl(0x0009, 0x0010, "OB", 0xffffffff) + kSeqEnd)),
                    Catch::Contains("(0009,0010) of VR OB has an undefined length"));
  CHECK_THROWS_WITH(check("long.dcm", part10(shortEl(0x0010, 0x0010, "PN", "ab").substr(0, 6) + le16(400) + "ab")),
                    Catch::Contains("(0010,0010) of 400 bytes runs past the end of the file"));
  std::string deep;
  for (int i = 0; i < 20; ++i) deep += longEl(0x0008, 0x1140, "SQ", 0xffffffff) + kItem;
  CHECK_THROWS_WITH(check("deep.dcm", part10(deep)), Catch::Contains("more than 16 levels"));
  CHECK_THROWS_WITH(check("item.dcm", part10(kItem)), Catch::Contains("outside a sequence"));
  CHECK_THROWS_WITH(check("vr.dcm", part10(tag(0x0010, 0x0010) + "p1" + le16(0))), Catch::Contains("no valid VR"));
  CHECK_THROWS_WITH(check("uk.dcm", part10(tag(0x0010, 0x0010) + "UK" + le16(0))), Catch::Contains("no valid VR"));
  CHECK_THROWS_WITH(check("nots.dcm", std::string(128, '\0') + "DICM" + shortEl(0x0002, 0x0000, "UL", le32(0))),
                    Catch::Contains("no Transfer Syntax UID"));
  const std::string ts = shortEl(0x0002, 0x0010, "UI", std::string("1.2.840.10008.1.2.1") + '\0');
  const std::string body = shortEl(0x0028, 0x0010, "US", le16(2));
  CHECK_THROWS_WITH(check("glen.dcm", std::string(128, '\0') + "DICM" + shortEl(0x0002, 0x0000, "UL", le32(99)) + ts + body),
                    Catch::Contains("(0002,0000) says 99 bytes, the group has 28"));
  CHECK(check("glen-ok.dcm", std::string(128, '\0') + "DICM" + shortEl(0x0002, 0x0000, "UL", le32(28)) + ts + body));
  CHECK_THROWS_WITH(check("empty.dcm", std::string(128, '\0') + "DICM" + ts), Catch::Contains("no data set"));
  CHECK_THROWS_WITH(check("uid.dcm", part10(body, "1.2.x\xff")), Catch::Contains("not a UID"));
  CHECK_THROWS_WITH(check("cut.dcm", part10(tag(0x0010, 0x0010) + "PN")), Catch::Contains("ends inside an element header"));
}
