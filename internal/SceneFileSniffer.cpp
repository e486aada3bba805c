#include <ShapeTF/internal/SceneFileSniffer.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace ShapeTF::internal {
namespace {

bool startsWith(const std::string& bytes, const char* prefix, std::size_t at = 0) {
  const std::size_t n = std::strlen(prefix);
  return bytes.size() >= at + n && bytes.compare(at, n, prefix) == 0;
}

bool endsWithNoCase(const std::string& name, const std::string& suffix) {
  if (name.size() < suffix.size()) return false;
  return std::equal(suffix.rbegin(), suffix.rend(), name.rbegin(),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) ==
                                                std::tolower(static_cast<unsigned char>(b)); });
}

// The headers Coin 4.0.0 registers (SoDB::init), matched as Coin matches them: the first line
// starts with the header. Measured on Debian's Coin: "#Inventor V2.1 asciix" is read, "#Inventor
// 2.1 ascii" and " #Inventor V2.1 ascii" are not.
const char* const kAsciiHeaders[] = {"#Inventor V2.1 ascii", "#Inventor V2.0 ascii", "#Inventor V1.0 ascii",
                                     "#Inventor V2.4 ascii", "#Inventor V2.5 ascii"};
const char* const kBinaryHeaders[] = {"#Inventor V2.1 binary", "#Inventor V2.0 binary", "#Inventor V1.0 binary",
                                      "#Inventor V2.4 binary", "#Inventor V2.5 binary"};

SceneFileSniffer::Verdict classify(const std::string& b, const std::string& name) {
  using Kind = SceneFileSniffer::Kind;
  SceneFileSniffer::Verdict v;
  auto refuse = [&](Kind kind, const char* looksLike) {
    v.kind = kind;
    v.looksLike = looksLike;
    return v;
  };
  if (b.empty()) return refuse(Kind::EMPTY, "an empty file");
  for (const char* h : kAsciiHeaders)
    if (startsWith(b, h)) {
      v.kind = Kind::INVENTOR_ASCII;
      return v;
    }
  for (const char* h : kBinaryHeaders)
    if (startsWith(b, h)) return refuse(Kind::INVENTOR_BINARY, "an Inventor binary file");
  if (startsWith(b, "#VRML V1.0 ascii")) return refuse(Kind::VRML1, "a VRML 1.0 file");
  if (startsWith(b, "#VRML V2.0 utf8")) return refuse(Kind::VRML2, "a VRML 2.0 (VRML97) file");
  // Coin's own tests, in the order SoDB::read makes them once the header is not valid: the STL
  // reader by the file's suffix, the 3D Studio importer by the first two bytes "MM".
  if (endsWithNoCase(name, ".stl") || (startsWith(b, "solid") && (b.size() == 5 || std::isspace(static_cast<unsigned char>(b[5]))))) return refuse(Kind::STL, "an STL file");
  if (startsWith(b, "MM")) return refuse(Kind::THREE_DS, "a 3D Studio (.3ds) file");
  if (startsWith(b, "BZ")) return refuse(Kind::BZIP2, "a bzip2-compressed file");
  // Not Coin's, but what users confuse with a scene: name them so the message helps.
  if (startsWith(b, "DICM", 128)) return refuse(Kind::OTHER, "a DICOM file (a volume: open it as a volume)");
  if (startsWith(b, "NRRD000")) return refuse(Kind::OTHER, "a NRRD file (a volume: open it as a volume)");
  if (b.size() >= 348 && (b.compare(344, 4, std::string("n+1\0", 4)) == 0 ||
                          b.compare(344, 4, std::string("ni1\0", 4)) == 0))
    return refuse(Kind::OTHER, "a NIfTI-1 file (a volume: open it as a volume)");
  if (startsWith(b, "\x89PNG")) return refuse(Kind::OTHER, "a PNG image");
  if (startsWith(b, "\xFF\xD8\xFF")) return refuse(Kind::OTHER, "a JPEG image");
  if (startsWith(b, "PK\x03\x04")) return refuse(Kind::OTHER, "a ZIP archive");
  if (startsWith(b, "#X3D")) return refuse(Kind::OTHER, "an X3D file");
  if (startsWith(b, "<?xml")) return refuse(Kind::OTHER, "an XML file");
  if (startsWith(b, "#Inventor")) return refuse(Kind::OTHER, "an Inventor file of a version Coin does not read");
  if (startsWith(b, "\x1f\x8b")) return refuse(Kind::OTHER, "a gzip file inside a gzip file");
  return v;
}

} // namespace

bool SceneFileSniffer::isGzip(const std::string& bytes) { return startsWith(bytes, "\x1f\x8b"); }

bool SceneFileSniffer::inflate(const std::string& bytes, std::size_t limit, std::string* out, bool* complete) {
  out->clear();
  *complete = false;
  z_stream z{};
  if (inflateInit2(&z, 15 + 16) != Z_OK) return false;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(std::min<std::size_t>(bytes.size(), 0x7fffffff));
  char chunk[16384];
  bool ok = true;
  while (true) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    const int rc = ::inflate(&z, Z_NO_FLUSH);
    const std::size_t produced = sizeof chunk - z.avail_out;
    if (out->size() + produced > limit) {
      out->append(chunk, limit - out->size());
      ok = false;
      break;
    }
    out->append(chunk, produced);
    if (rc == Z_STREAM_END) {
      // zlib's gzread (which Coin uses) goes on with a following gzip member and ignores anything
      // else after a member; so does this.
      if (z.avail_in >= 2 && z.next_in[0] == 0x1f && z.next_in[1] == 0x8b) {
        inflateReset(&z);
        continue;
      }
      *complete = true;
      break;
    }
    if (rc != Z_OK) {
      ok = false;
      break;
    }
    if (z.avail_in == 0 && produced == 0) { // truncated stream
      ok = false;
      break;
    }
  }
  inflateEnd(&z);
  return ok;
}

SceneFileSniffer::Verdict SceneFileSniffer::sniff(const std::string& bytes, const std::string& name) {
  if (!isGzip(bytes)) return classify(bytes, name);
  std::string head;
  bool complete = false;
  const bool ok = inflate(bytes, 512, &head, &complete);
  // A short stream must have ended cleanly; a long one only needs a readable start.
  if (!ok && (head.size() < 512)) {
    Verdict v;
    v.kind = Kind::GZIP_DAMAGED;
    v.gzipped = true;
    v.looksLike = "a damaged gzip file";
    return v;
  }
  Verdict v = classify(head, name);
  v.gzipped = true;
  if (v.kind == Kind::EMPTY) v.looksLike = "an empty gzip file";
  else if (!v.looksLike.empty()) v.looksLike = "a gzip-compressed " + v.looksLike.substr(v.looksLike.find(' ') + 1);
  return v;
}

std::string SceneFileSniffer::refusal(const Verdict& verdict) {
  if (verdict.kind == Kind::INVENTOR_ASCII || verdict.kind == Kind::NO_HEADER) return {};
  if (verdict.kind == Kind::INVENTOR_BINARY)
    return verdict.looksLike + ": ShapeTF reads Inventor ASCII scenes only (\"#Inventor V2.1 ascii\"; Coin's binary "
                               "reader can loop on a damaged array count)";
  return verdict.looksLike + ", not an Inventor file (ShapeTF reads Inventor ASCII scenes, \"#Inventor V2.1 ascii\")";
}

} // namespace ShapeTF::internal
