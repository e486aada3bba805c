// Issue 10: ShapeTF's .iv readers take Inventor ASCII only, decided on the first bytes (after
// gzip) before Coin sees the stream. Each input here makes plain Coin 4.0.0 hang, crash or read
// a foreign format (tests/fuzz/regressions/iv/, docs/hardening.md); through ShapeTF each is an
// error naming the file and what it looks like. A hang fails the test by its ctest TIMEOUT.
#include <ShapeTF/nodes/IvFile.h>

#include "support/TestSupport.h"

#include <catch2/catch.hpp>

#include <Inventor/nodes/SoSeparator.h>

#include <zlib.h>

#include <fstream>
#include <string>

namespace {

std::string regression(const std::string& file) { return shapetf::test::sourcePath("tests/fuzz/regressions/iv/" + file); }

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string gzipped(const std::string& text) {
  z_stream z{};
  REQUIRE(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(text.size() + 128, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(&out[0]);
  z.avail_out = static_cast<uInt>(out.size());
  REQUIRE(deflate(&z, Z_FINISH) == Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// Reads `path` through readIvFile and its bytes through readIvString; both must refuse with the
// file's name and `looksLike`.
void requireRefused(const std::string& path, const std::string& looksLike, bool fromMemoryToo = true) {
  INFO(path);
  std::string error;
  CHECK(ShapeTF::readIvFile(path, &error) == nullptr);
  INFO(error);
  CHECK((error.rfind(path + ": ", 0) == 0 || error.rfind(path + " line ", 0) == 0));
  CHECK(error.find(looksLike) != std::string::npos);
  if (!fromMemoryToo) return;
  const std::string bytes = shapetf::test::readTextFile(path);
  error.clear();
  CHECK(ShapeTF::readIvString(bytes, "buffer.iv", &error) == nullptr);
  CHECK(error.find(looksLike) != std::string::npos);
}

const char* const kTf = "#Inventor V2.1 ascii\nSeparator { SoTFParams1D { bitsUsed 12 } }\n";

} // namespace

TEST_CASE("the 3 bytes 4D 4D 02 (MM and 2) are refused as a 3D Studio file, from a file and from memory", "[fuzz][formats]") {
  requireRefused(regression("3ds-magic-mm02.3ds"), "a 3D Studio (.3ds) file, not an Inventor file");
  std::string error;
  CHECK(ShapeTF::readIvString(std::string("MM\x02", 3), "upload.bin", &error) == nullptr);
  CHECK(error == "upload.bin: a 3D Studio (.3ds) file, not an Inventor file (ShapeTF reads Inventor ASCII scenes, "
                 "\"#Inventor V2.1 ascii\")");
}

TEST_CASE("longer, gzip- and bzip2-compressed 3D Studio inputs are refused", "[fuzz][formats]") {
  requireRefused(regression("3ds-truncated-version-chunk.3ds"), "a 3D Studio (.3ds) file");
  requireRefused(regression("3ds-gzip-compressed.3ds.gz"), "a gzip-compressed 3D Studio (.3ds) file");
  requireRefused(regression("3ds-bzip2-compressed.3ds.bz2"), "a bzip2-compressed file");
}

TEST_CASE("every other format Coin's SoDB::readAll would take is refused by name", "[fuzz][formats]") {
  requireRefused(regression("binary-array-count-2g.iv"), "an Inventor binary file: ShapeTF reads Inventor ASCII scenes only");
  requireRefused(regression("stl-ascii.stl"), "an STL file");
  requireRefused(regression("vrml2-inline.wrl"), "a VRML 2.0 (VRML97) file");
  const std::string dir = shapetf::test::makeTempDir("formats-other");
  writeFile(dir + "/v1.wrl", "#VRML V1.0 ascii\nSeparator { }\n");
  requireRefused(dir + "/v1.wrl", "a VRML 1.0 file");
  // Coin reads any file named *.stl with its STL reader when the header is not Inventor's (a
  // memory buffer has no name: there it is headerless text, and fails as Inventor).
  writeFile(dir + "/binary.stl", std::string(80, 'x') + std::string("\x01\0\0\0", 4) + std::string(50, '\0'));
  requireRefused(dir + "/binary.stl", "an STL file", false);
}

TEST_CASE("volumes, images and empty or headerless files are refused with what they look like", "[fuzz][formats]") {
  const std::string dir = shapetf::test::makeTempDir("formats-volumes");
  writeFile(dir + "/ct.dcm", std::string(128, '\0') + "DICM" + std::string(64, '\0'));
  requireRefused(dir + "/ct.dcm", "a DICOM file");
  std::string nifti(352, '\0');
  nifti.replace(344, 4, std::string("n+1\0", 4));
  writeFile(dir + "/ct.nii", nifti);
  requireRefused(dir + "/ct.nii", "a NIfTI-1 file");
  writeFile(dir + "/ct.nii.gz", gzipped(nifti));
  requireRefused(dir + "/ct.nii.gz", "a gzip-compressed NIfTI-1 file");
  writeFile(dir + "/ct.nrrd", "NRRD0004\ntype: short\n");
  requireRefused(dir + "/ct.nrrd", "a NRRD file");
  writeFile(dir + "/tf.png", "\x89PNG\r\n\x1a\n");
  requireRefused(dir + "/tf.png", "a PNG image");
  writeFile(dir + "/empty.iv", "");
  requireRefused(dir + "/empty.iv", "an empty file");
  writeFile(dir + "/damaged.iv.gz", gzipped(kTf).substr(0, 12));
  requireRefused(dir + "/damaged.iv.gz", "a damaged gzip file");
  // A file must start with the header (Coin's rule for files); a memory buffer need not.
  writeFile(dir + "/headerless.iv", "Separator { }\n");
  std::string error;
  CHECK(ShapeTF::readIvFile(dir + "/headerless.iv", &error) == nullptr);
  CHECK(error == dir + "/headerless.iv: not an Inventor file (its first line is not \"#Inventor V2.1 ascii\")");
}

TEST_CASE("Inventor ASCII still reads: plain, gzip-compressed, and headerless from memory", "[fuzz][formats]") {
  const std::string dir = shapetf::test::makeTempDir("formats-ascii");
  writeFile(dir + "/tf.iv.gz", gzipped(kTf));
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/tf.iv.gz", &error);
  REQUIRE(root != nullptr);
  root->ref();
  CHECK(root->getNumChildren() == 1);
  root->unref();
  root = ShapeTF::readIvString(gzipped(kTf), "tf.iv.gz", &error);
  REQUIRE(root != nullptr);
  root->ref();
  root->unref();
  // Headerless memory text is read as Inventor ASCII; line numbers count from the text's start.
  root = ShapeTF::readIvString("Separator { }\n", "bare.iv", &error);
  REQUIRE(root != nullptr);
  root->ref();
  root->unref();
  CHECK(ShapeTF::readIvString("Separator {\n  Cube { frobnicate 1 }\n}\n", "bare.iv", &error) == nullptr);
  CHECK(error.rfind("bare.iv line 2: ", 0) == 0);
  // Text that starts with "MM" but has no header would be Coin's 3D Studio input; with a header
  // in front it is an ordinary (unknown) node name.
  CHECK(ShapeTF::readIvString("MMSeparator { }\n", "mm.iv", &error) == nullptr);
  CHECK(error.find("3D Studio") != std::string::npos);
}

TEST_CASE("files named by File and VRMLInline nodes are checked before Coin reads them", "[fuzz][formats]") {
  const std::string dir = shapetf::test::makeTempDir("formats-references");
  writeFile(dir + "/model.3ds", std::string("MM\x02", 3));
  writeFile(dir + "/part.iv", "#Inventor V2.1 ascii\nCube { }\n");
  writeFile(dir + "/quoted.iv", "#Inventor V2.1 ascii\nSeparator {\n  File { name \"model.3ds\" }\n}\n");
  writeFile(dir + "/bare.iv", "#Inventor V2.1 ascii\nSeparator { File { name model.3ds } }\n");
  writeFile(dir + "/inline.iv", "#Inventor V2.1 ascii\nSeparator { VRMLInline { url [ \"part.iv\", \"model.3ds\" ] } }\n");
  writeFile(dir + "/nested.iv", "#Inventor V2.1 ascii\nFile { name \"quoted.iv\" }\n");
  writeFile(dir + "/cycle.iv", "#Inventor V2.1 ascii\nFile { name \"cycle.iv\" }\n");
  writeFile(dir + "/good.iv", "#Inventor V2.1 ascii\nSeparator { File { name \"part.iv\" } }\n");
  std::string error;
  CHECK(ShapeTF::readIvFile(dir + "/quoted.iv", &error) == nullptr);
  CHECK(error.rfind(dir + "/quoted.iv line 3: File \"model.3ds\": ", 0) == 0);
  CHECK(error.find("model.3ds: a 3D Studio (.3ds) file") != std::string::npos);
  CHECK(ShapeTF::readIvFile(dir + "/bare.iv", &error) == nullptr);
  CHECK(error.find("3D Studio") != std::string::npos);
  CHECK(ShapeTF::readIvFile(dir + "/inline.iv", &error) == nullptr);
  CHECK(error.find("VRMLInline \"model.3ds\"") != std::string::npos);
  CHECK(ShapeTF::readIvFile(dir + "/nested.iv", &error) == nullptr);
  CHECK(error.find("File \"quoted.iv\": ") != std::string::npos);
  CHECK(error.find("3D Studio") != std::string::npos);
  CHECK(ShapeTF::readIvFile(dir + "/cycle.iv", &error) == nullptr);
  CHECK(error.find("already being read (a cycle)") != std::string::npos);
  requireRefused(regression("file-node-connected-name.iv"), "File node with a connected field");
  SoSeparator* root = ShapeTF::readIvFile(dir + "/good.iv", &error);
  INFO(error);
  REQUIRE(root != nullptr);
  root->ref();
  root->unref();
}

TEST_CASE("blocks nested deeper than Coin's stack allows are refused, 500 levels read", "[fuzz][formats]") {
  requireRefused(regression("nesting-5000-deep.iv"), "line 2: blocks nested more than 1000 deep");
  std::string text = "#Inventor V2.1 ascii\n";
  for (int i = 0; i < 500; ++i) text += "Group {";
  for (int i = 0; i < 500; ++i) text += "}";
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(text, "deep.iv", &error);
  INFO(error);
  REQUIRE(root != nullptr);
  root->ref();
  root->unref();
}

TEST_CASE("a USE of the node being read from inside an engine is refused, also with bytes after the name",
          "[fuzz][formats]") {
  // Found by the deterministic fuzz run: NUL bytes after `USE P` ended the name for Coin, not for
  // the preflight, and Coin's reader crashed in SoField::read.
  const std::string found = shapetf::test::readTextFile(regression("engine-use-cycle-nul-after-name.iv"));
  std::string error;
  CHECK(ShapeTF::readIvString(found, "found.iv", &error) == nullptr);
  CHECK(error.rfind("found.iv line 2: USE P inside an engine while P is still being read", 0) == 0);
  const std::string dir = shapetf::test::makeTempDir("formats-use-cycle");
  writeFile(dir + "/found.iv", "#Inventor V2.1 ascii" + found);
  requireRefused(dir + "/found.iv", "line 2: USE P inside an engine while P is still being read");
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nDEF P SoTFParams1D { trapezoids SoLUT1D { params USE P! } }\n",
                              "bang.iv", &error) == nullptr);
  CHECK(error.find("USE P inside an engine") != std::string::npos);
}

TEST_CASE("checkIvFile and its C form say why, without reading", "[fuzz][formats]") {
  std::string error;
  CHECK_FALSE(ShapeTF::checkIvFile(regression("3ds-magic-mm02.3ds"), &error));
  char buffer[64];
  CHECK(shapetf_check_iv_file(regression("3ds-magic-mm02.3ds").c_str(), buffer, sizeof buffer) == 0);
  CHECK(std::string(buffer) == error.substr(0, sizeof buffer - 1));
  CHECK(shapetf_check_iv_file(shapetf::test::ctaPath(1).c_str(), buffer, sizeof buffer) == 1);
}

TEST_CASE("shapetf check and lut refuse a 3D Studio file with its name", "[fuzz][formats][cli]") {
  const std::string path = regression("3ds-truncated-version-chunk.3ds");
  for (const char* command : {"check", "lut"}) {
    const auto result = shapetf::test::runShapetf({command, path});
    INFO(command << ": " << result.err);
    CHECK(result.exitCode != 0);
    CHECK(result.err.find(path + ": a 3D Studio (.3ds) file, not an Inventor file") != std::string::npos);
  }
}
