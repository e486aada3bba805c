// bench_raycaster_core: the CPU ray caster (core/RayCaster.h) alone, without Coin or GL, for
// profiling (perf record) and for A/B timing of its inner loop (see docs/raycasting.md).
//
// Usage: bench_raycaster_core (--volume FILE [--raw-dims XxYxZ --raw-type uint8|uint16]
//          [--value-offset V] | --phantom N) --lut LUT.csv [--size N] [--frames N] [--threads N]
//          [--shading] [--post] [--no-fold] [--no-bounds] [--cell-size N] [--cubic] [--jitter] [--quality Q]
//          [--sample-distance D]
//          [--view AZ,EL] [--refine K:T[,K:T...]] [--psnr] [--png FILE] [--tf-changes N]
// LUT.csv is what `shapetf lut TF.iv` prints. The camera is orthographic and frames the box
// diagonal as bench/peers does (azimuth 20 + 2 i degrees, elevation 15, +z up; --view sets the
// first frame's azimuth and the elevation). Prints per frame the wall and the process CPU
// milliseconds (CPU time is what another process's load disturbs least) and the samples taken,
// then the medians and an FNV-1a hash of frame 0's bytes (equal hashes: the same image).
// --phantom N renders core/HeadPhantom.h's default phantom of N^3 voxels instead of a file.
// --no-fold and --no-bounds turn RayCaster::setFoldSlabLength and setVisibleDepthBounds off;
// --cell-size N sets RayCaster::setCellSize (occupancy cells of N^3 voxels; 0, the default: the
// caster's choice for the volume).
// --refine lists edge-refinement settings (sub-steps K, threshold T; core/RayCastView.h; 1:0 is
// off): each frame renders every setting in turn at the same camera (alternating, so load
// drifts hit all alike) and the medians are per setting; --psnr adds each setting's PSNR (frame
// 0's view, over black) against the same caster at 1/8 the sample distance without refinement.
// --tf-changes N then changes the table N times (its opacities scaled by 0.8 and back, as the
// peer benchmark's --tf-change edits the TF) with a frame of the first --refine setting after
// each, and prints per change what the table preparation, the pre-integrated build and the folded
// table cost (wall ms) and the change-to-finished-frame time in frames of the changed TF (its
// next frame, drawn again without a change, as the peer benchmark counts).

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

shapetf::Classification readLut(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw shapetf::Error(path + ": cannot be opened");
  std::string line;
  std::getline(in, line); // header
  shapetf::Classification t;
  std::vector<double> values;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string f;
    std::vector<double> v;
    while (std::getline(s, f, ',')) v.push_back(std::strtod(f.c_str(), nullptr));
    if (v.size() != 6) throw shapetf::Error(path + ": a row without index,value,r,g,b,a: " + line);
    values.push_back(v[1]);
    for (int c = 2; c < 6; ++c) t.rgba.push_back(static_cast<float>(v[static_cast<std::size_t>(c)]));
  }
  if (values.size() < 2) throw shapetf::Error(path + ": fewer than two entries");
  t.dataMin = static_cast<float>(values[0]);
  t.dataMax = static_cast<float>(values[0] + static_cast<double>(values.size()) * (values[1] - values[0]));
  return t;
}

// NDC -> object for an orthographic view of `box` from (azimuth, elevation), view height and
// depth the box diagonal (Coin layout: row vectors).
shapetf::Matrix4 orbit(const shapetf::Box& box, float azimuthDeg, float elevationDeg) {
  const float az = azimuthDeg * 3.14159265f / 180.0f, el = elevationDeg * 3.14159265f / 180.0f;
  const shapetf::Vec3 e{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const shapetf::Vec3 r = shapetf::normalize(shapetf::Vec3{-e.y, e.x, 0.0f});
  const shapetf::Vec3 u{e.y * r.z - e.z * r.y, e.z * r.x - e.x * r.z, e.x * r.y - e.y * r.x};
  const shapetf::Vec3 c = box.center();
  const float d = shapetf::length(box.size());
  shapetf::Matrix4 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    m[i][0] = r[static_cast<int>(i)] * 2.0f / d;
    m[i][1] = u[static_cast<int>(i)] * 2.0f / d;
    m[i][2] = -e[static_cast<int>(i)] / d;
  }
  m[3][0] = -shapetf::dot(c, r) * 2.0f / d;
  m[3][1] = -shapetf::dot(c, u) * 2.0f / d;
  m[3][2] = shapetf::dot(c, e) / d;
  m[3][3] = 1.0f;
  shapetf::Matrix4 inv{};
  shapetf::invertMatrix(m, inv);
  return inv;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  try {
    shapetf::VolumeLoadOptions load;
    std::string lutPath, png;
    int size = 512, frames = 5, threads = 0, phantom = 0, tfChanges = 0, cellSize = 0;
    bool shading = false, post = false, offsetGiven = false, fold = true, bounds = true, cubic = false, jitter = false, withPsnr = false;
    float offset = 0.0f, sampleDistance = 1.0f, quality = 0.5f, azimuth = 20.0f, elevation = 15.0f;
    struct Setting {
      int steps = 1;
      float threshold = 0.0f;
    };
    std::vector<Setting> settings;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw shapetf::Error(a + " needs a value");
        return argv[++i];
      };
      if (a == "--volume") load.fileName = value();
      else if (a == "--phantom") phantom = std::atoi(value().c_str());
      else if (a == "--lut") lutPath = value();
      else if (a == "--size") size = std::atoi(value().c_str());
      else if (a == "--frames") frames = std::atoi(value().c_str());
      else if (a == "--threads") threads = std::atoi(value().c_str());
      else if (a == "--sample-distance") sampleDistance = std::strtof(value().c_str(), nullptr);
      else if (a == "--value-offset") offset = std::strtof(value().c_str(), nullptr), offsetGiven = true;
      else if (a == "--shading") shading = true;
      else if (a == "--post") post = true;
      else if (a == "--cubic") cubic = true;
      else if (a == "--jitter") jitter = true;
      else if (a == "--psnr") withPsnr = true;
      else if (a == "--no-fold") fold = false;
      else if (a == "--no-bounds") bounds = false;
      else if (a == "--cell-size") cellSize = std::atoi(value().c_str());
      else if (a == "--quality") quality = std::strtof(value().c_str(), nullptr);
      else if (a == "--png") png = value();
      else if (a == "--tf-changes") tfChanges = std::atoi(value().c_str());
      else if (a == "--view") {
        if (std::sscanf(value().c_str(), "%f,%f", &azimuth, &elevation) != 2) throw shapetf::Error("--view: not AZ,EL");
      } else if (a == "--refine") {
        std::stringstream list(value());
        std::string item;
        while (std::getline(list, item, ',')) {
          Setting st;
          if (std::sscanf(item.c_str(), "%d:%f", &st.steps, &st.threshold) != 2 || st.steps < 1)
            throw shapetf::Error("--refine: '" + item + "' is not K:T with K >= 1");
          settings.push_back(st);
        }
      } else if (a == "--raw-dims") {
        int x = 0, y = 0, z = 0;
        if (std::sscanf(value().c_str(), "%dx%dx%d", &x, &y, &z) != 3) throw shapetf::Error("--raw-dims: not XxYxZ");
        load.dimensions = {{x, y, z}};
        load.format = shapetf::VolumeFormat::RAW;
      } else if (a == "--raw-type") {
        const std::string t = value();
        if (t == "uint8") load.voxelType = shapetf::VoxelType::UNSIGNED_BYTE;
        else if (t == "uint16") load.voxelType = shapetf::VoxelType::UNSIGNED_SHORT;
        else throw shapetf::Error("--raw-type: " + t + " is not uint8 or uint16");
      } else throw shapetf::Error("unknown option " + a);
    }
    if ((load.fileName.empty() && phantom <= 0) || lutPath.empty()) throw shapetf::Error("--volume (or --phantom) and --lut are required");
    if (size < 1 || frames < 1) throw shapetf::Error("--size and --frames must be positive");
    if (settings.empty()) settings.push_back(Setting{});
    auto volume = std::make_shared<shapetf::Volume>(phantom > 0 ? shapetf::makeHeadPhantom(phantom) : shapetf::loadVolume(load));
    if (offsetGiven) volume->valueOffset = offset;
    shapetf::RayCaster caster(threads);
    caster.setFoldSlabLength(fold);
    caster.setVisibleDepthBounds(bounds);
    caster.setCellSize(cellSize);
    caster.setVolume(volume, 1);
    caster.setTable(std::make_shared<const shapetf::Classification>(readLut(lutPath)), 1);
    shapetf::RayCastParameters p;
    p.classification = post ? shapetf::ClassificationMode::Post : shapetf::ClassificationMode::PreIntegrated;
    p.shading.enabled = shading;
    p.sampleDistance = sampleDistance;
    p.preIntegrationQuality = quality;
    p.jitter = jitter;
    p.interpolation = cubic ? shapetf::Interpolation::Cubic : shapetf::Interpolation::Linear;
    auto use = [&](const Setting& st) {
      p.edgeRefinement = st.steps;
      p.edgeThreshold = st.threshold;
    };
    shapetf::RayCastView view;
    view.width = view.height = size;
    const shapetf::Box box = shapetf::volumeBox(*volume);
    std::vector<std::uint8_t> rgba;
    view.ndcToObject = orbit(box, azimuth, elevation);
    caster.render(view, p, rgba); // warm-up: the pre-integrated table
    std::printf("preparation: volume %.1f ms, table (occupancy of %d cells of %d^3 voxels) %.1f ms, pre-integrated table %.1f ms, "
                "folded slab length %.1f ms\n",
                1e3 * caster.statistics().volumeSeconds, caster.statistics().cells, caster.cellSize(), 1e3 * caster.statistics().tableSeconds,
                1e3 * caster.statistics().preIntegrationSeconds, 1e3 * caster.statistics().foldSeconds);
    std::vector<std::uint8_t> referenceImage;
    if (withPsnr) {
      shapetf::RayCastParameters r = p;
      r.sampleDistance = sampleDistance / 8.0f;
      r.edgeRefinement = 1;
      caster.render(view, r, rgba);
      referenceImage = shapetf::overBackground(rgba, shapetf::Rgb{0, 0, 0});
    }
    const std::size_t n = settings.size();
    std::vector<std::vector<double>> wall(n), cpu(n);
    std::vector<std::uint64_t> hash(n, 1469598103934665603ull), samples(n, 0);
    std::vector<double> quality8(n, 0.0);
    for (int f = 0; f < frames; ++f) {
      view.ndcToObject = orbit(box, azimuth + 2.0f * static_cast<float>(f), elevation);
      for (std::size_t si = 0; si < n; ++si) {
        use(settings[si]);
        const double c0 = cpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        caster.render(view, p, rgba);
        const double w = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const double c = 1e3 * (cpuSeconds() - c0);
        wall[si].push_back(w);
        cpu[si].push_back(c);
        std::printf("frame %d, refine %d:%g: %.1f ms wall, %.1f ms CPU, %llu samples, visible-depth bounds %.2f ms\n", f,
                    settings[si].steps, static_cast<double>(settings[si].threshold), w, c,
                    static_cast<unsigned long long>(caster.statistics().samples), 1e3 * caster.statistics().boundsSeconds);
        if (f == 0) {
          for (std::uint8_t b : rgba) hash[si] = (hash[si] ^ b) * 1099511628211ull;
          samples[si] = caster.statistics().samples;
          const auto rgb = shapetf::overBackground(rgba, shapetf::Rgb{0, 0, 0});
          if (withPsnr) quality8[si] = shapetf::psnr(rgb, referenceImage);
          if (!png.empty()) {
            std::string name = png;
            if (n > 1) name.insert(name.size() > 4 ? name.size() - 4 : name.size(), "-k" + std::to_string(settings[si].steps));
            shapetf::writePng(name, size, size, 3, rgb, true);
          }
        }
      }
    }
    for (std::size_t si = 0; si < n; ++si) {
      std::printf("median, refine %d:%g: %.1f ms wall, %.1f ms CPU (%d threads, pre-integrated table %d), frame 0 %llu samples",
                  settings[si].steps, static_cast<double>(settings[si].threshold), median(wall[si]), median(cpu[si]),
                  caster.threadCount(), caster.statistics().preIntegratedSize, static_cast<unsigned long long>(samples[si]));
      if (withPsnr) std::printf(", PSNR %.1f dB against 8x", quality8[si]);
      std::printf("; frame 0 hash %016llx\n", static_cast<unsigned long long>(hash[si]));
    }
    if (tfChanges > 0) {
      // A TF change as the node sees one: a new table revision, then the next frame.
      const shapetf::Classification base = readLut(lutPath);
      shapetf::Classification scaled = base;
      for (std::size_t i = 3; i < scaled.rgba.size(); i += 4) scaled.rgba[i] *= 0.8f;
      use(settings[0]);
      view.ndcToObject = orbit(box, azimuth, elevation);
      std::vector<double> still, change, ratio, table, pre, fold;
      caster.render(view, p, rgba); // the first setting's tables, not a change
      for (int c = 0; c < tfChanges; ++c) {
        auto t0 = std::chrono::steady_clock::now();
        caster.setTable(std::make_shared<const shapetf::Classification>(c % 2 == 0 ? scaled : base), 2 + static_cast<std::uint64_t>(c));
        caster.render(view, p, rgba);
        change.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        const auto& st = caster.statistics();
        table.push_back(1e3 * st.tableSeconds);
        pre.push_back(1e3 * st.preIntegrationSeconds);
        fold.push_back(1e3 * st.foldSeconds);
        // The changed TF's own frame, drawn again: its opacities differ, so its frames take
        // another time than the previous TF's (0.8x opacity: deeper rays).
        t0 = std::chrono::steady_clock::now();
        caster.render(view, p, rgba);
        still.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        ratio.push_back(change.back() / still.back());
        std::printf("tf change %d: change to finished frame %.1f ms, the changed TF's next frame %.1f ms = %.2f frames "
                    "(table %.1f, pre-integrated %.1f, folded %.1f ms)\n",
                    c, change.back(), still.back(), ratio.back(), table.back(), pre.back(), fold.back());
      }
      std::printf("median tf change, refine %d:%g: frame %.1f ms, change to finished frame %.1f ms = %.2f frames "
                  "(median of the changes' ratios; table %.1f, pre-integrated %.1f, folded %.1f ms)\n",
                  settings[0].steps, static_cast<double>(settings[0].threshold), median(still), median(change),
                  median(ratio), median(table), median(pre), median(fold));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_raycaster_core: %s\n", e.what());
    return 2;
  }
}
