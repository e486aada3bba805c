// Files are replaced whole or not at all.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>

#include <csignal>
#include <chrono>
#include <filesystem>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

namespace {
int countEntries(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++n;
  }
  return n;
}
} // namespace

TEST_CASE("a write cut off by the file size limit fails cleanly and keeps the old file", "[core][file]") {
  const std::string dir = shapetf::test::makeTempDir("atomic-limit");
  const std::string path = dir + "/model.iv";
  shapetf::writeFileAtomically(path, "the user's trained model");
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The writer runs out of room after 64 KiB, as on a full disk.
    struct rlimit limit = {64 * 1024, 64 * 1024};
    setrlimit(RLIMIT_FSIZE, &limit);
    signal(SIGXFSZ, SIG_IGN);
    try {
      shapetf::writeFileAtomically(path, std::string(4 << 20, 'x'));
    } catch (const shapetf::Error& e) {
      _exit(std::string(e.what()).find(path) != std::string::npos ? 0 : 3);
    }
    _exit(4);
  }
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(shapetf::test::readTextFile(path) == "the user's trained model");
  CHECK(countEntries(dir) == 1);
}

TEST_CASE("a writer killed midway leaves the old file intact", "[core][file]") {
  const std::string dir = shapetf::test::makeTempDir("atomic-kill");
  const std::string path = dir + "/tf.iv";
  shapetf::writeFileAtomically(path, "the last saved TF");
  // A writer of a large file, killed once its temporary file beside the target has data in it.
  const pid_t writer = fork();
  REQUIRE(writer >= 0);
  if (writer == 0) {
    for (;;) shapetf::writeFileAtomically(path, std::string(256 << 20, 'z'));
  }
  // The temporary can be renamed between listing and size query, and a loaded machine can take
  // seconds to start the child: error codes instead of exceptions, and up to 30 s of waiting.
  bool sawTemporary = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!sawTemporary && std::chrono::steady_clock::now() < deadline) {
    std::error_code error;
    for (std::filesystem::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
      const std::string name = it->path().filename().string();
      std::error_code sizeError;
      const auto size = std::filesystem::file_size(it->path(), sizeError);
      if (name.rfind("tf.iv.tmp-", 0) == 0 && !sizeError && size > 0) sawTemporary = true;
    }
    usleep(1000);
  }
  kill(writer, SIGKILL);
  waitpid(writer, nullptr, 0);
  CHECK(sawTemporary);
  const std::string now = shapetf::test::readTextFile(path);
  // Either the old file, or (if a whole write finished first) the new one: never a part of it.
  CHECK((now == "the last saved TF" || now == std::string(256 << 20, 'z')));
  std::filesystem::remove_all(dir);
}
