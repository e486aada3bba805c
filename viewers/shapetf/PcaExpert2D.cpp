// `shapetf pca expert-2d`: the 2D expert TFs of the PCA over 2D TFs (issue 16), made from 1D expert
// TFs by giving each one's vessel primitive the gradient band an expert would choose, measured on
// the CTA head phantom (docs/tf2d.md, "The 2D expert set"). Deterministic: the phantom is the
// default one (seed 1), the band follows from its voxels and the TF alone.
#include "PcaShared.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace shapetf::cli::pca {
namespace {

const char* kExpertHelp =
    "usage: shapetf pca expert-2d TF.iv... -d DIR [--phantom-size N]\n"
    "\n"
    "Writes DIR/NAME_2d.iv for each 1D TF NAME.iv: the TF converted to 2D (gradient range 0 .. 1000\n"
    "HU/mm, every primitive over the whole range) with its \"vessels\" primitive limited to low\n"
    "gradients. The band is measured on the CTA head phantom (N^3 voxels, default 256, seed 1) in\n"
    "that TF's vessel window (lowerLeft .. lowerRight): the plateau ends at the vessel voxels' 99th\n"
    "gradient percentile plus a margin, the ramp falls to 0 a fall later, at most at the bone-edge\n"
    "voxels' 2nd percentile. Margin 25 and fall 150 HU/mm at CTA_1's window width (102.4 HU), scaled\n"
    "with the square root of each TF's window width; both ends rounded to 10 HU/mm. Each file's\n"
    "header says what was measured and chosen. Files are written atomically.\n"
    "  -d DIR            the folder to write into (required, must exist)\n"
    "  --phantom-size N  phantom voxels per axis (default 256, the size the bands are meant for)\n";

constexpr float kGradientMax = 1000.0f;     // HU/mm, the 2D TFs' gradient range 0 .. 1000
constexpr double kReferenceWidth = 102.4;   // HU, CTA_1's vessel window (123.3 .. 225.7 HU)
constexpr double kReferenceMargin = 25.0;   // HU/mm above the vessels' 99th percentile, at that width
constexpr double kReferenceFall = 150.0;    // HU/mm from plateau end to zero, at that width

bool isVessel(std::uint8_t label) {
  return label == static_cast<std::uint8_t>(HeadPhantomLabel::VESSEL) ||
         label == static_cast<std::uint8_t>(HeadPhantomLabel::ANEURYSM);
}

struct Phantom {
  HeadPhantomImage image;
  Volume gradient;
  std::vector<std::uint8_t> nearBone; // 1 where the voxel or one of its 6 neighbours is BONE
  int size = 0;
};

Phantom makePhantom(int size) {
  Phantom p;
  HeadPhantomOptions o;
  o.size = size;
  p.image = makeHeadPhantomImage(o);
  p.gradient = computeGradientMagnitude(p.image.volume);
  p.size = size;
  const auto& d = p.image.volume.dims;
  const auto bone = static_cast<std::uint8_t>(HeadPhantomLabel::BONE);
  p.nearBone.assign(p.image.labels.size(), 0);
  auto at = [&](int x, int y, int z) { return p.image.labels[(static_cast<size_t>(z) * d[1] + y) * d[0] + x]; };
  for (int z = 0; z < d[2]; ++z)
    for (int y = 0; y < d[1]; ++y)
      for (int x = 0; x < d[0]; ++x) {
        bool near = at(x, y, z) == bone;
        near = near || (x > 0 && at(x - 1, y, z) == bone) || (x + 1 < d[0] && at(x + 1, y, z) == bone);
        near = near || (y > 0 && at(x, y - 1, z) == bone) || (y + 1 < d[1] && at(x, y + 1, z) == bone);
        near = near || (z > 0 && at(x, y, z - 1) == bone) || (z + 1 < d[2] && at(x, y, z + 1) == bone);
        p.nearBone[(static_cast<size_t>(z) * d[1] + y) * d[0] + x] = near ? 1 : 0;
      }
  return p;
}

double percentile(std::vector<float>& v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
}

double share(const std::vector<float>& v, double limit) {
  if (v.empty()) return 0.0;
  return static_cast<double>(std::count_if(v.begin(), v.end(), [&](float g) { return g < limit; })) / v.size();
}

double round10(double v) { return std::round(v / 10.0) * 10.0; }

// The shortest of %.6g and %.9g that reads back as the same float.
std::string number(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", static_cast<double>(v));
  if (std::strtof(text, nullptr) != v) std::snprintf(text, sizeof text, "%.9g", static_cast<double>(v));
  return text;
}

// The 2D TF in the layout of the hand-written files of iv/tf (one field a line, every field).
std::string ivText(const TransferFunction2D& tf, const char* units) {
  std::string out = "SoTFParams2D {\n  trapezoids [\n";
  for (size_t i = 0; i < tf.primitives.size(); ++i) {
    const Trapezoid2D& p = tf.primitives[i];
    const Trapezoid& v = p.value;
    out += "    SoTrapezoid2D {\n";
    out += "      lowerLeft " + number(v.lowerLeft) + "\n      lowerRight " + number(v.lowerRight) + "\n";
    out += "      upperLeft " + number(v.upperLeft) + "\n      upperRight " + number(v.upperRight) + "\n";
    out += "      height " + number(v.height) + "\n      isSimple " + (v.isSimple ? "TRUE" : "FALSE") + "\n";
    if (!v.active) out += "      active FALSE\n";
    out += "      colors [ ";
    for (size_t c = 0; c < v.colors.size(); ++c)
      out += (c ? ", " : "") + number(v.colors[c].r) + " " + number(v.colors[c].g) + " " + number(v.colors[c].b);
    out += " ]\n";
    if (v.useGlobalColors) out += "      useGlobalColors TRUE\n";
    if (!v.tissue.empty()) out += "      tissue \"" + v.tissue + "\"\n";
    out += "      gradientLowerLeft " + number(p.gradientLowerLeft) + "\n      gradientLowerRight " +
           number(p.gradientLowerRight) + "\n      gradientUpperLeft " + number(p.gradientUpperLeft) +
           "\n      gradientUpperRight " + number(p.gradientUpperRight) + "\n";
    if (p.gradientIsSimple) out += "      gradientIsSimple TRUE\n";
    out += i + 1 < tf.primitives.size() ? "    },\n" : "    }\n";
  }
  out += "  ]\n  dataRange " + number(tf.dataMin) + " " + number(tf.dataMax) + "\n  bitsUsed " +
         std::to_string(tf.bitsUsed) + "\n  units " + units + "\n  gradientRange " + number(tf.gradientMin) + " " +
         number(tf.gradientMax) + "\n  gradientUnits HOUNSFIELD_PER_MM\n}\n";
  return out;
}

struct Band {
  double lowHu = 0, highHu = 0;         // the vessel window
  size_t vessels = 0, boneEdges = 0;    // voxels in it
  double vessel99 = 0, boneEdge2 = 0;   // HU/mm
  double scale = 1, plateauEnd = 0, zeroAt = 0;
  double vesselsKept = 0, boneEdgesReached = 0; // shares with gradient below zeroAt
};

Band measure(const Phantom& ph, double lowHu, double highHu) {
  Band b;
  b.lowHu = lowHu;
  b.highHu = highHu;
  std::vector<float> vessel, boneEdge;
  const Volume& v = ph.image.volume;
  for (size_t i = 0; i < ph.image.labels.size(); ++i) {
    const double hu = v.valueOffset + v.valueScale * v.voxels[i];
    if (hu <= lowHu || hu >= highHu) continue;
    const float g = ph.gradient.valueOffset + ph.gradient.valueScale * ph.gradient.voxels[i];
    if (isVessel(ph.image.labels[i])) vessel.push_back(g);
    else if (ph.nearBone[i]) boneEdge.push_back(g);
  }
  b.vessels = vessel.size();
  b.boneEdges = boneEdge.size();
  if (vessel.empty()) throw Error("no vessel voxels of the phantom lie in the vessel window");
  b.vessel99 = percentile(vessel, 0.99);
  b.boneEdge2 = boneEdge.empty() ? kGradientMax : percentile(boneEdge, 0.02);
  b.scale = std::sqrt((highHu - lowHu) / kReferenceWidth);
  b.plateauEnd = round10(b.vessel99 + kReferenceMargin * b.scale);
  b.zeroAt = std::min(round10(b.plateauEnd + kReferenceFall * b.scale), std::floor(b.boneEdge2 / 10.0) * 10.0);
  b.zeroAt = std::max(b.zeroAt, b.plateauEnd + 10.0);
  b.vesselsKept = share(vessel, b.zeroAt);
  b.boneEdgesReached = share(boneEdge, b.zeroAt);
  return b;
}

std::string header(const std::string& source, const std::string& name, const Band& b, int size) {
  char text[2048];
  std::snprintf(
      text, sizeof text,
      "# %s as a 2D expert TF (value x gradient magnitude, issue 16), made from %s by\n"
      "# `shapetf pca expert-2d` (scripts/make-cta-2d-tfs.sh; method in docs/tf2d.md).\n"
      "# The TF converted to 2D over 0 .. 1000 HU/mm; the bone ramp keeps the whole gradient range, the\n"
      "# vessel primitive is limited to low gradients: full opacity up to %.0f HU/mm, falling to 0 at\n"
      "# %.0f HU/mm.\n"
      "# Measured on the %d^3 CTA head phantom (seed 1, central differences in HU/mm) in this TF's\n"
      "# vessel window %.1f .. %.1f HU: %zu vessel/aneurysm voxels, 99th gradient percentile %.1f HU/mm;\n"
      "# %zu bone-edge voxels (other labels, BONE or next to it), 2nd percentile %.1f HU/mm.\n"
      "# Chosen: plateau end = that 99th percentile + 25 HU/mm x s, zero at plateau end + 150 HU/mm x s,\n"
      "# at most the bone-edge 2nd percentile; s = sqrt(window width / CTA_1's 102.4 HU) = %.3f (a\n"
      "# wider value window, a more tolerant expert); both rounded to 10 HU/mm. 25 and 150 HU/mm are\n"
      "# the margin and fall of CTA_1's band (250 and 400 HU/mm), chosen first by hand on this phantom.\n"
      "# The band keeps %.1f %% of those vessel voxels and reaches %.1f %% of the bone-edge voxels.\n",
      name.c_str(), (fileStem(source) + ".iv").c_str(), b.plateauEnd, b.zeroAt, size, b.lowHu, b.highHu, b.vessels, b.vessel99,
      b.boneEdges, b.boneEdge2, b.scale, 100.0 * b.vesselsKept, 100.0 * b.boneEdgesReached);
  return text;
}

} // namespace

int runExpert2D(const std::vector<std::string>& args) {
  if (wantsHelp(args)) return std::fputs(kExpertHelp, stdout), kExitOk;
  std::vector<std::string> files;
  std::string dir;
  int size = 256;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-d") dir = optionValue(args, i);
    else if (a == "--phantom-size") {
      const double n = parseNumber("--phantom-size", optionValue(args, i));
      if (n != std::floor(n) || n < kHeadPhantomMinSize || n > kHeadPhantomMaxSize)
        throw UsageError{"--phantom-size " + args[i] + " is not a whole number in [" + std::to_string(kHeadPhantomMinSize) +
                         ", " + std::to_string(kHeadPhantomMaxSize) + "]"};
      size = static_cast<int>(n);
    } else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf pca expert-2d --help)"};
    else files.push_back(a);
  }
  if (dir.empty()) throw UsageError{"no output folder given (-d DIR)"};
  if (files.empty()) throw UsageError{"no 1D TF files given (see shapetf pca expert-2d --help)"};
  // Read and check every file before the phantom is made, so that a bad file costs nothing.
  std::vector<TransferFunction> tfs;
  std::vector<int> vesselIndex;
  std::vector<const char*> units;
  for (const auto& f : files) {
    if (holds2DTransferFunction(f)) throw UsageError{f + ": is a 2D TF already; expert-2d reads 1D TFs"};
    SoTFParams1D* p = loadTransferFunction(f);
    std::vector<std::string> problems;
    const TransferFunction tf = p->toModel(&problems);
    static const char* const kUnits[] = {"HOUNSFIELD", "NORMALIZED", "SCALAR"};
    units.push_back(kUnits[std::clamp(p->units.getValue(), 0, 2)]);
    p->unref();
    if (!tf.globalColors.empty())
      problems.push_back("has a global colourbar (globalLUT), which expert-2d does not carry over");
    for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
      const auto v = checkTrapezoid(tf.trapezoids[i]);
      if (!v.empty()) problems.push_back("trapezoid " + std::to_string(i) + ": " + describeViolations(v));
    }
    if (!problems.empty()) throw UsageError{f + ": " + problems.front()};
    int vessel = -1;
    for (size_t i = 0; i < tf.trapezoids.size(); ++i)
      if (tf.trapezoids[i].tissue == "vessels") vessel = static_cast<int>(i);
    if (vessel < 0) throw UsageError{f + ": has no trapezoid with tissue \"vessels\" to give a gradient band"};
    if (tf.trapezoids[static_cast<size_t>(vessel)].isSimple)
      throw UsageError{f + ": its \"vessels\" trapezoid is a ramp; a vessel window needs both ends"};
    tfs.push_back(tf);
    vesselIndex.push_back(vessel);
  }
  const Phantom phantom = makePhantom(size);
  for (size_t k = 0; k < files.size(); ++k) {
    const TransferFunction& tf = tfs[k];
    const Trapezoid& t = tf.trapezoids[static_cast<size_t>(vesselIndex[k])];
    const double span = static_cast<double>(tf.dataMax) - tf.dataMin;
    Band band;
    try {
      band = measure(phantom, tf.dataMin + t.lowerLeft * span, tf.dataMin + t.lowerRight * span);
    } catch (const Error& e) {
      throw UsageError{files[k] + ": " + e.what()};
    }
    TransferFunction2D tf2 = toTransferFunction2D(tf, 0.0f, kGradientMax);
    Trapezoid2D& v = tf2.primitives[static_cast<size_t>(vesselIndex[k])];
    v.gradientLowerLeft = v.gradientUpperLeft = 0.0f;
    v.gradientUpperRight = static_cast<float>(band.plateauEnd / kGradientMax);
    v.gradientLowerRight = static_cast<float>(band.zeroAt / kGradientMax);
    const std::string stem = fileStem(files[k]);
    std::string name = stem;
    for (auto& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const std::string text =
        "#Inventor V2.1 ascii\n\n" + header(files[k], name, band, size) + "\n" + ivText(tf2, units[k]);
    const std::string out = dir + "/" + stem + "_2d.iv";
    try {
      writeFileAtomically(out, text);
    } catch (const Error& e) {
      throw UsageError{e.what()};
    }
    std::printf("%s: vessels %.1f .. %.1f HU, plateau to %.0f HU/mm, zero at %.0f HU/mm (keeps %.1f %% of %zu vessel "
                "voxels, reaches %.1f %% of %zu bone-edge voxels)\n", out.c_str(), band.lowHu, band.highHu,
                band.plateauEnd, band.zeroAt, 100.0 * band.vesselsKept, band.vessels, 100.0 * band.boneEdgesReached,
                band.boneEdges);
  }
  return kExitOk;
}

} // namespace shapetf::cli::pca
