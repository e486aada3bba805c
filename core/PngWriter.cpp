#include <ShapeTF/core/PngWriter.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>

#include <zlib.h>

namespace shapetf {
namespace {

void put32(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>((v >> 24) & 0xff));
  out.push_back(static_cast<char>((v >> 16) & 0xff));
  out.push_back(static_cast<char>((v >> 8) & 0xff));
  out.push_back(static_cast<char>(v & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  const uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  put32(out, static_cast<std::uint32_t>(crc));
}

} // namespace

std::string encodePng(int width, int height, int channels, const std::vector<std::uint8_t>& pixels, bool bottomUp) {
  if (width < 1 || height < 1 || (channels != 3 && channels != 4)) {
    throw Error("PNG: cannot encode a " + std::to_string(width) + " x " + std::to_string(height) + " image with " +
                std::to_string(channels) + " channels (sizes must be >= 1, channels 3 or 4)");
  }
  const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  if (pixels.size() != row * static_cast<std::size_t>(height)) {
    throw Error("PNG: pixel buffer has " + std::to_string(pixels.size()) + " bytes, expected " +
                std::to_string(row * static_cast<std::size_t>(height)));
  }
  // Each scanline starts with filter type 0 (none); rows top to bottom.
  std::string raw;
  raw.reserve((row + 1) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    const int src = bottomUp ? height - 1 - y : y;
    raw.push_back('\0');
    raw.append(reinterpret_cast<const char*>(&pixels[static_cast<std::size_t>(src) * row]), row);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string compressed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&compressed[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK) {
    throw Error("PNG: zlib could not compress the image");
  }
  compressed.resize(size);
  std::string header;
  put32(header, static_cast<std::uint32_t>(width));
  put32(header, static_cast<std::uint32_t>(height));
  header.push_back(8);                                  // bit depth
  header.push_back(static_cast<char>(channels == 4 ? 6 : 2)); // colour type RGBA / RGB
  header.push_back(0);                                  // deflate
  header.push_back(0);                                  // adaptive filtering (type 0 used)
  header.push_back(0);                                  // no interlace
  std::string out("\x89PNG\r\n\x1a\n", 8);
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", compressed);
  chunk(out, "IEND", std::string());
  return out;
}

void writePng(const std::string& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels,
              bool bottomUp) {
  writeFileAtomically(path, encodePng(width, height, channels, pixels, bottomUp));
}

} // namespace shapetf
