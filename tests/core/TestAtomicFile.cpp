// Files are replaced whole or not at all.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>

#include <filesystem>

TEST_CASE("writeFileAtomically replaces the target and leaves no temporary", "[core][file]") {
  const std::string dir = shapetf::test::makeTempDir("atomic");
  const std::string path = dir + "/tf.iv";
  shapetf::writeFileAtomically(path, "first");
  shapetf::writeFileAtomically(path, "second");
  CHECK(shapetf::test::readTextFile(path) == "second");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  CHECK(entries == 1);
}

TEST_CASE("a failed write names the file and keeps the old one", "[core][file]") {
  const std::string dir = shapetf::test::makeTempDir("atomic-fail");
  const std::string path = dir + "/keep.iv";
  shapetf::writeFileAtomically(path, "precious");
  // A folder where the target should be: the rename fails, the temporary is removed.
  const std::string blocked = dir + "/blocked";
  std::filesystem::create_directories(blocked + "/inside");
  CHECK_THROWS_WITH(shapetf::writeFileAtomically(blocked, "x"), Catch::Contains(blocked));
  CHECK(shapetf::test::readTextFile(path) == "precious");
  // A folder that does not exist.
  CHECK_THROWS_AS(shapetf::writeFileAtomically(dir + "/missing/tf.iv", "x"), shapetf::Error);
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  CHECK(entries == 2);
}
