#include <ShapeTF/io/VoxelFile.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VoxelConversion.h>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

namespace shapetf {
namespace {

constexpr std::size_t kChunk = std::size_t(4) << 20;

std::string bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

std::uint64_t fileSize(const std::string& path) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read the file (" + ec.message() + ")");
  return size;
}

// Where the voxels start in a plain file; throws when the size does not match.
std::uint64_t plainStart(const std::string& path, std::int64_t skip, std::size_t byteCount) {
  const std::uint64_t size = fileSize(path);
  const std::uint64_t start = skip < 0 ? (size >= byteCount ? size - byteCount : 0) : std::uint64_t(skip);
  const std::uint64_t needed = start + byteCount;
  if (size < needed)
    throw Error(path + ": truncated: the file has " + bytes(size) + ", the header says " + bytes(start) +
                " of header plus " + bytes(byteCount) + " of voxels = " + bytes(needed));
  if (size > needed)
    throw Error(path + ": the file has " + bytes(size - needed) + " more than the " + bytes(start) +
                " of header plus " + bytes(byteCount) + " of voxels the header says (wrong dimensions or type?)");
  return start;
}

void readPlain(const std::string& path, std::int64_t skip, std::size_t byteCount, unsigned char* dst,
               const ProgressCallback& progress, float p0, float p1) {
  const std::uint64_t start = plainStart(path, skip, byteCount);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (" + std::strerror(errno) + ")");
  in.seekg(static_cast<std::streamoff>(start));
  for (std::size_t done = 0; done < byteCount;) {
    const std::size_t n = std::min(kChunk, byteCount - done);
    in.read(reinterpret_cast<char*>(dst + done), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) throw Error(path + ": read error after " + bytes(done));
    done += n;
    reportProgress(path, progress, p0 + (p1 - p0) * static_cast<float>(done) / static_cast<float>(byteCount));
  }
  if (byteCount == 0) reportProgress(path, progress, p1);
}

struct GzClose {
  void operator()(gzFile_s* f) const { gzclose(f); }
};

std::string gzMessage(gzFile f) {
  int code = 0;
  const char* m = gzerror(f, &code);
  return code == Z_OK || !m ? std::string("unexpected end of the compressed stream") : std::string(m);
}

// Reads up to n bytes, 0 at the end of the stream; throws on a corrupt stream.
std::size_t gzReadSome(const std::string& path, gzFile f, unsigned char* dst, std::size_t n) {
  const unsigned int ask = static_cast<unsigned int>(std::min<std::size_t>(n, 1u << 30));
  const int got = gzread(f, dst, ask);
  if (got < 0) throw Error(path + ": corrupt gzip data (" + gzMessage(f) + ")");
  return static_cast<std::size_t>(got);
}

void readGzip(const std::string& path, std::int64_t skip, std::size_t byteCount, unsigned char* dst,
              const ProgressCallback& progress, float p0, float p1, std::uint64_t gzipStart) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
  // zlib starts decoding at the descriptor's current offset, which skips an attached text header.
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw Error(path + ": cannot open the file (" + std::strerror(errno) + ")");
  if (::lseek(fd, static_cast<off_t>(gzipStart), SEEK_SET) < 0) {
    ::close(fd);
    throw Error(path + ": cannot seek to the compressed data");
  }
  std::unique_ptr<gzFile_s, GzClose> f(gzdopen(fd, "rb"));
  if (!f) {
    ::close(fd);
    throw Error(path + ": cannot open the compressed data");
  }
  gzbuffer(f.get(), 1 << 17);
  if (skip < 0) throw Error(path + ": a negative byte skip is not possible in compressed data");
  std::vector<unsigned char> scratch(std::min<std::size_t>(kChunk, std::max<std::int64_t>(skip, 1)));
  for (std::int64_t left = skip; left > 0;) {
    const std::size_t got = gzReadSome(path, f.get(), scratch.data(), std::min<std::size_t>(scratch.size(), left));
    if (got == 0)
      throw Error(path + ": truncated: the uncompressed data ends inside the " + bytes(skip) + " header");
    left -= static_cast<std::int64_t>(got);
  }
  for (std::size_t done = 0; done < byteCount;) {
    const std::size_t got = gzReadSome(path, f.get(), dst + done, std::min(kChunk, byteCount - done));
    if (got == 0)
      throw Error(path + ": truncated: the uncompressed data has " + bytes(skip + done) + ", the header says " +
                  bytes(skip) + " of header plus " + bytes(byteCount) + " of voxels");
    done += got;
    reportProgress(path, progress, p0 + (p1 - p0) * static_cast<float>(done) / static_cast<float>(byteCount));
  }
  unsigned char extra[4096];
  std::uint64_t more = 0;
  for (std::size_t got; (got = gzReadSome(path, f.get(), extra, sizeof extra)) > 0;) more += got;
  if (more > 0)
    throw Error(path + ": the uncompressed data has " + bytes(more) + " more than the " + bytes(skip) +
                " of header plus " + bytes(byteCount) + " of voxels the header says (wrong dimensions or type?)");
  if (byteCount == 0) reportProgress(path, progress, p1);
}

} // namespace

void checkVoxelFileSize(const std::string& path, bool gzip, std::int64_t skip, std::size_t byteCount,
                        std::uint64_t gzipStart) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such file");
  if (!gzip) {
    plainStart(path, skip, byteCount);
    return;
  }
  const std::uint64_t whole = fileSize(path);
  const std::uint64_t size = whole > gzipStart ? whole - gzipStart : 0;
  const std::uint64_t needed = std::uint64_t(std::max<std::int64_t>(skip, 0)) + byteCount;
  if (needed / 1032 > size)
    throw Error(path + ": truncated: " + bytes(size) + " of gzip data cannot hold the " + bytes(needed) +
                " the header says");
}

bool isGzipFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

void readVoxelFile(const std::string& path, bool gzip, std::int64_t skip, std::size_t byteCount,
                   unsigned char* dst, const ProgressCallback& progress, float p0, float p1,
                   std::uint64_t gzipStart) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(path)) throw Error(path + ": is a directory, not a voxel file");
  if (gzip) readGzip(path, skip, byteCount, dst, progress, p0, p1, gzipStart);
  else readPlain(path, skip, byteCount, dst, progress, p0, p1);
}

} // namespace shapetf
