// Patient orientation: one small volume with an asymmetric marker, stored in five voxel orders
// with the orientation that each file format gives (NIfTI sform, NIfTI qform only, NRRD space
// directions in LPS and in RAS, a DICOM series), renders with the marker in the same screen place
// as the raw volume in LPS order, in the radiological views of `shapetf render --view`.
#include <catch2/catch.hpp>

#include "SliceScene.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Classification.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

namespace {

using Vec = std::array<double, 3>;
constexpr int kPatientDims[3] = {12, 16, 20}; // LPS: x left, y posterior, z superior; 1 mm voxels
constexpr int kImage = 96;

// A voxel order: storage axis a runs along patient axis `axis[a]`, towards +LPS unless flipped.
struct Storage {
  std::array<int, 3> axis;
  std::array<bool, 3> flip;
  int dim(int a) const { return kPatientDims[axis[a]]; }
  Vec direction(int a) const {
    Vec v{};
    v[axis[a]] = flip[a] ? -1.0 : 1.0;
    return v;
  }
  // LPS mm of storage voxel (0, 0, 0), with the patient grid's voxel (0, 0, 0) at the origin.
  Vec origin() const {
    Vec o{};
    for (int a = 0; a < 3; ++a)
      if (flip[a]) o[axis[a]] = dim(a) - 1.0;
    return o;
  }
  // The stored samples: a bright 3^3 cube at patient voxel (9, 3, 15) (left, anterior, superior).
  std::vector<std::int16_t> samples() const {
    std::vector<std::int16_t> s(static_cast<std::size_t>(dim(0) * dim(1) * dim(2)));
    for (int k = 0; k < dim(2); ++k)
      for (int j = 0; j < dim(1); ++j)
        for (int i = 0; i < dim(0); ++i) {
          int p[3];
          const int idx[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) p[axis[a]] = flip[a] ? dim(a) - 1 - idx[a] : idx[a];
          const bool marker = std::abs(p[0] - 9) <= 1 && std::abs(p[1] - 3) <= 1 && std::abs(p[2] - 15) <= 1;
          s[(static_cast<std::size_t>(k) * dim(1) + j) * dim(0) + i] = marker ? 2000 : 0;
        }
    return s;
  }
};

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

template <typename T> void put(std::string& h, int offset, T v) { std::memcpy(&h[static_cast<std::size_t>(offset)], &v, sizeof v); }

std::string niftiHeader(const Storage& s) {
  std::string h(352, '\0');
  put<std::int32_t>(h, 0, 348);
  put<std::int16_t>(h, 40, 3);
  for (int a = 0; a < 3; ++a) put<std::int16_t>(h, 42 + 2 * a, static_cast<std::int16_t>(s.dim(a)));
  put<std::int16_t>(h, 70, 4);  // INT16
  put<std::int16_t>(h, 72, 16); // bitpix
  put<float>(h, 76, 1.0f);
  for (int a = 0; a < 3; ++a) put<float>(h, 80 + 4 * a, 1.0f);
  put<float>(h, 108, 352.0f);
  std::memcpy(&h[344], "n+1\0", 4);
  return h;
}

std::string samplesBytes(const Storage& s) {
  const auto v = s.samples();
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * 2);
}

// LPS to NIfTI's RAS.
Vec ras(Vec v) { return {-v[0], -v[1], v[2]}; }

void writeNiftiSform(const std::string& path, const Storage& s) {
  std::string h = niftiHeader(s);
  put<std::int16_t>(h, 254, 1);
  for (int r = 0; r < 3; ++r) {
    for (int a = 0; a < 3; ++a) put<float>(h, 280 + 16 * r + 4 * a, static_cast<float>(ras(s.direction(a))[r]));
    put<float>(h, 280 + 16 * r + 12, static_cast<float>(ras(s.origin())[r]));
  }
  writeFile(path, h + samplesBytes(s));
}

void writeNiftiQform(const std::string& path, const Storage& s) {
  std::string h = niftiHeader(s);
  put<std::int16_t>(h, 252, 1);
  // Rotation matrix (columns = RAS axis directions), a reflection moved into qfac.
  double m[3][3];
  for (int a = 0; a < 3; ++a)
    for (int r = 0; r < 3; ++r) m[r][a] = ras(s.direction(a))[r];
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (det < 0) {
    for (int r = 0; r < 3; ++r) m[r][2] = -m[r][2];
    put<float>(h, 76, -1.0f);
  }
  // Quaternion of a rotation matrix (Shepperd's method, largest diagonal first).
  double qa, qb, qc, qd;
  const double tr = m[0][0] + m[1][1] + m[2][2];
  if (tr > 0) {
    qa = 0.5 * std::sqrt(1 + tr);
    qb = (m[2][1] - m[1][2]) / (4 * qa);
    qc = (m[0][2] - m[2][0]) / (4 * qa);
    qd = (m[1][0] - m[0][1]) / (4 * qa);
  } else if (m[0][0] >= m[1][1] && m[0][0] >= m[2][2]) {
    qb = 0.5 * std::sqrt(1 + m[0][0] - m[1][1] - m[2][2]);
    qa = (m[2][1] - m[1][2]) / (4 * qb);
    qc = (m[0][1] + m[1][0]) / (4 * qb);
    qd = (m[0][2] + m[2][0]) / (4 * qb);
  } else if (m[1][1] >= m[2][2]) {
    qc = 0.5 * std::sqrt(1 - m[0][0] + m[1][1] - m[2][2]);
    qa = (m[0][2] - m[2][0]) / (4 * qc);
    qb = (m[0][1] + m[1][0]) / (4 * qc);
    qd = (m[1][2] + m[2][1]) / (4 * qc);
  } else {
    qd = 0.5 * std::sqrt(1 - m[0][0] - m[1][1] + m[2][2]);
    qa = (m[1][0] - m[0][1]) / (4 * qd);
    qb = (m[0][2] + m[2][0]) / (4 * qd);
    qc = (m[1][2] + m[2][1]) / (4 * qd);
  }
  if (qa < 0) { qa = -qa; qb = -qb; qc = -qc; qd = -qd; }
  put<float>(h, 256, static_cast<float>(qb));
  put<float>(h, 260, static_cast<float>(qc));
  put<float>(h, 264, static_cast<float>(qd));
  for (int r = 0; r < 3; ++r) put<float>(h, 268 + 4 * r, static_cast<float>(ras(s.origin())[r]));
  writeFile(path, h + samplesBytes(s));
}

void writeNrrd(const std::string& path, const Storage& s, bool rasSpace) {
  const auto vec = [&](Vec v) {
    if (rasSpace) v = ras(v);
    return "(" + std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]) + ")";
  };
  std::string h = "NRRD0004\ntype: short\ndimension: 3\nsizes: " + std::to_string(s.dim(0)) + " " +
                  std::to_string(s.dim(1)) + " " + std::to_string(s.dim(2)) + "\nspace: " +
                  (rasSpace ? "right-anterior-superior" : "left-posterior-superior") + "\nspace directions: " +
                  vec(s.direction(0)) + " " + vec(s.direction(1)) + " " + vec(s.direction(2)) + "\nspace origin: " +
                  vec(s.origin()) + "\nendian: little\nencoding: raw\n\n";
  writeFile(path, h + samplesBytes(s));
}

// One file per slice; storage axes 0 and 1 are the row and column directions, axis 2 their normal.
void writeDicomSeries(const std::string& dir, const Storage& s) {
  const auto all = s.samples();
  const Vec r = s.direction(0), c = s.direction(1), o = s.origin(), n = s.direction(2);
  for (int k = 0; k < s.dim(2); ++k) {
    gdcm::ImageWriter w;
    gdcm::Image& img = w.GetImage();
    img.SetNumberOfDimensions(2);
    img.SetDimension(0, static_cast<unsigned>(s.dim(0)));
    img.SetDimension(1, static_cast<unsigned>(s.dim(1)));
    img.SetPixelFormat(gdcm::PixelFormat::INT16);
    img.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    img.SetSpacing(0, 1.0);
    img.SetSpacing(1, 1.0);
    img.SetSpacing(2, 1.0);
    for (int a = 0; a < 3; ++a) img.SetOrigin(static_cast<unsigned>(a), o[a] + k * n[a]);
    const double cosines[6] = {r[0], r[1], r[2], c[0], c[1], c[2]};
    img.SetDirectionCosines(cosines);
    img.SetIntercept(0.0);
    img.SetSlope(1.0);
    const std::size_t per = static_cast<std::size_t>(s.dim(0) * s.dim(1));
    gdcm::DataElement data(gdcm::Tag(0x7fe0, 0x0010));
    data.SetByteValue(reinterpret_cast<const char*>(all.data() + k * per), static_cast<std::uint32_t>(per * 2));
    img.SetDataElement(data);
    img.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    gdcm::DataSet& ds = w.GetFile().GetDataSet();
    gdcm::Attribute<0x0008, 0x0016> sop;
    sop.SetValue(gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage));
    ds.Replace(sop.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x000e> series;
    series.SetValue("1.2.826.0.1.3680043.2.1125.77");
    ds.Replace(series.GetAsDataElement());
    const std::string file = dir + "/slice" + std::to_string(100 + (k * 7) % s.dim(2)) + ".dcm"; // not in order
    w.SetFileName(file.c_str());
    REQUIRE(w.Write());
  }
}

// Centre of the bright pixels, (x, y) from the bottom-left.
std::array<double, 2> markerCentre(const std::vector<std::uint8_t>& rgb) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < kImage; ++y)
    for (int x = 0; x < kImage; ++x)
      if (rgb[3 * (std::size_t(y) * kImage + x)] > 128) {
        sx += x;
        sy += y;
        ++n;
      }
  REQUIRE(n > 10);
  return {sx / n, sy / n};
}

std::array<double, 2> render(std::shared_ptr<const shapetf::Volume> v, float az, float el) {
  shapetf::test::SliceScene scene(std::move(v), az, el, kImage, kImage);
  std::vector<shapetf::Rgb> colors(4096, {1.0f, 1.0f, 1.0f});
  std::vector<float> alpha(4096, 0.0f);
  for (int i = 1000; i < 4096; ++i) alpha[static_cast<std::size_t>(i)] = 1.0f;
  scene.setTable(shapetf::makeClassification(colors, alpha, 0.0f, 4095.0f));
  ShapeTF::OffscreenImageRenderer renderer(kImage, kImage);
  return markerCentre(renderer.render(scene.root));
}

std::shared_ptr<const shapetf::Volume> load(const std::string& path) {
  shapetf::VolumeLoadOptions o;
  o.fileName = path;
  return std::make_shared<const shapetf::Volume>(shapetf::loadVolume(o));
}

} // namespace

TEST_CASE("orientation: NIfTI sform and qform, NRRD and DICOM put the marker where the raw LPS volume has it",
          "[image][orientation]") {
  const std::string dir = shapetf::test::makeTempDir("orientation");
  const Storage lps{{0, 1, 2}, {false, false, false}};
  shapetf::VolumeLoadOptions raw;
  raw.fileName = dir + "/lps.raw";
  raw.format = shapetf::VolumeFormat::RAW;
  raw.voxelType = shapetf::VoxelType::SHORT;
  raw.dimensions = {kPatientDims[0], kPatientDims[1], kPatientDims[2]};
  writeFile(raw.fileName, samplesBytes(lps));
  const auto reference = std::make_shared<const shapetf::Volume>(shapetf::loadVolume(raw));

  const Storage sform{{0, 1, 2}, {true, true, false}};  // RAS order, as most NIfTI files
  const Storage qform{{1, 0, 2}, {true, false, false}}; // i towards anterior, j left: a rotation
  const Storage qformMirror{{2, 0, 1}, {false, false, true}}; // a reflection: qfac -1
  const Storage nrrd{{2, 0, 1}, {true, false, true}};   // i inferior, j left, k anterior
  const Storage dicom{{0, 2, 1}, {false, true, false}}; // coronal slices: rows left, columns down
  writeNiftiSform(dir + "/sform.nii", sform);
  writeNiftiQform(dir + "/qform.nii", qform);
  writeNiftiQform(dir + "/qform-mirror.nii", qformMirror);
  writeNrrd(dir + "/lps.nrrd", nrrd, false);
  writeNrrd(dir + "/ras.nrrd", sform, true);
  std::filesystem::create_directories(dir + "/dicom");
  writeDicomSeries(dir + "/dicom", dicom);
  const std::pair<std::string, Storage> files[] = {{"sform.nii", sform}, {"qform.nii", qform},
                                                   {"qform-mirror.nii", qformMirror}, {"lps.nrrd", nrrd},
                                                   {"ras.nrrd", sform}, {"dicom", dicom}};

  // anterior, superior and left views (shapetf render --view presets).
  const std::array<float, 2> views[] = {{{0, 0}}, {{180, 90}}, {{-90, 0}}};
  std::array<double, 2> expected[3];
  for (int v = 0; v < 3; ++v) expected[v] = render(reference, views[v][0], views[v][1]);
  const double mid = kImage / 2.0;
  // Anterior view: the patient's left on screen right, superior up.
  CHECK(expected[0][0] > mid + 5);
  CHECK(expected[0][1] > mid + 5);
  // Superior view: anterior up, the patient's left on screen left.
  CHECK(expected[1][0] < mid - 5);
  CHECK(expected[1][1] > mid + 5);
  // Left view: anterior (the face) on screen left, superior up.
  CHECK(expected[2][0] < mid - 5);
  CHECK(expected[2][1] > mid + 5);

  for (const auto& [name, storage] : files) {
    INFO(name);
    const auto volume = load(dir + "/" + name);
    for (int a = 0; a < 3; ++a) {
      CHECK(volume->dims[a] == storage.dim(a));
      for (int c = 0; c < 3; ++c) CHECK(volume->direction[a][c] == Approx(storage.direction(a)[c]).margin(1e-5));
      CHECK(volume->origin[a] == Approx(storage.origin()[a]).margin(1e-4));
    }
    for (int v = 0; v < 3; ++v) {
      const auto at = render(volume, views[v][0], views[v][1]);
      INFO("view " << v << ": marker at " << at[0] << ", " << at[1] << ", raw LPS at " << expected[v][0] << ", "
                   << expected[v][1]);
      CHECK(std::fabs(at[0] - expected[v][0]) < 1.0);
      CHECK(std::fabs(at[1] - expected[v][1]) < 1.0);
    }
  }
}
