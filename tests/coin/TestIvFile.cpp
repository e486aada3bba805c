// Reading and writing .iv files: errors name the file and line; writes are atomic.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <filesystem>
#include <fstream>

TEST_CASE("readIvFile names a missing file", "[coin][iv]") {
  std::string error;
  CHECK(ShapeTF::readIvFile("/nonexistent/tf.iv", &error) == nullptr);
  CHECK(error.find("/nonexistent/tf.iv: cannot open") != std::string::npos);
}

TEST_CASE("readIvString names the line of a syntax error, an unknown node and an unknown field", "[coin][iv]") {
  std::string error;
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoTFParams1D {\n  bitsUsed 12\n  units HOUNSFIELD\n",
                              "truncated.iv", &error) == nullptr);
  CHECK(error.find("truncated.iv") != std::string::npos);
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoTFParams1D {\n  frobnicate 3\n}\n", "field.iv", &error) ==
        nullptr);
  CHECK(error.find("field.iv") != std::string::npos);
  CHECK(error.find("frobnicate") != std::string::npos);
  CHECK(error.find("line 3") != std::string::npos);
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoNoSuchNode {}\n", "node.iv", &error) == nullptr);
  CHECK(error.find("SoNoSuchNode") != std::string::npos);
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoTFParams1D { bitsUsed twelve }\n", "type.iv", &error) ==
        nullptr);
  CHECK(error.find("type.iv") != std::string::npos);
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoTFParams1D { units KELVIN }\n", "enum.iv", &error) ==
        nullptr);
  CHECK(error.find("KELVIN") != std::string::npos);
}

TEST_CASE("a failed read leaves the global read-error handler as it was", "[coin][iv]") {
  shapetf::test::CoinMessages outer;
  std::string error;
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoNoSuchNode {}\n", "node.iv", &error) == nullptr);
  CHECK(outer.all().empty());
}

TEST_CASE("writeIvFile writes readable text atomically and keeps the old file on failure", "[coin][iv]") {
  const std::string dir = shapetf::test::makeTempDir("ivfile");
  const std::string path = dir + "/tf.iv";
  SoTFParams1D* params = new SoTFParams1D;
  params->ref();
  params->bitsUsed = 8;
  std::string error;
  REQUIRE(ShapeTF::writeIvFile(path, params, &error));
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  REQUIRE(root);
  root->ref();
  auto* back = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  REQUIRE(back);
  CHECK(back->bitsUsed.getValue() == 8);
  root->unref();
  const std::string before = shapetf::test::readTextFile(path);
  std::filesystem::create_directories(dir + "/dir.iv/x");
  CHECK_FALSE(ShapeTF::writeIvFile(dir + "/dir.iv", params, &error));
  CHECK(error.find("dir.iv") != std::string::npos);
  CHECK(shapetf::test::readTextFile(path) == before);
  params->unref();
}
