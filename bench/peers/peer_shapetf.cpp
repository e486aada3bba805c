// peer_shapetf: the ShapeTF side of the peer benchmark (bench/peers/run_peers.py drives it).
//
// One process renders one block of frames of one renderer and prints one JSON object: the volume
// is loaded, the scene built and one untimed warm-up frame drawn (texture uploads, shader
// compilation) before the timed frames, so process start-up is never inside a frame. A frame is
// render() + getBuffer() of an SoOffscreenRenderer (Coin reads pixels lazily) at an orthographic
// orbit camera (render/OrbitCamera.h, as `shapetf render`). The renderer is a name, so that the
// driver treats every ShapeTF node and every VTK mapper alike. --export writes the loaded voxels
// and the changed TF for the VTK side and renders nothing. Run with --help for the options.

#include "PeerScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/errors/SoDebugError.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

const char* kHelp =
    "usage: peer_shapetf (--volume FILE [--raw-dims XxYxZ --raw-type TYPE [--raw-spacing SX,SY,SZ]] | --phantom N)\n"
    "                    --tf TF.iv [--value-offset V] [--renderer NAME] [--size WxH] [--sample-distance VOXELS]\n"
    "                    [--azimuth DEG] [--azimuth-step DEG] [--elevation DEG] [--first-frame I] [--frames N]\n"
    "                    [--shading] [--tf-change] [--png FILE]\n"
    "       peer_shapetf ... --export VOXELS.raw --changed-tf CHANGED.iv\n"
    "       peer_shapetf --list-renderers\n"
    "\n"
    "Prints JSON: per-frame milliseconds of render() + getBuffer(), after an untimed warm-up frame.\n"
    "  --renderer NAME        " PEER_RENDERER_NAMES " (default slicer)\n"
    "  --value-offset V       replaces the volume's value offset (data value = V + stored value)\n"
    "  --sample-distance D    distance between samples along a ray, in voxels of the smallest\n"
    "                         spacing (default 1; 0.125 gives the 8x reference)\n"
    "  --azimuth, --elevation the camera of frame 0 (default 20, 15); frame i looks from\n"
    "                         azimuth + i * azimuth-step (default 2)\n"
    "  --first-frame I        the first frame index of this block (default 0); --frames N (default 20)\n"
    "  --tf-change            after the frames: scale the first trapezoid's height by 0.8 and time\n"
    "                         the change to the finished frame, then that frame again (tf_changed_frame_ms)\n"
    "  --png FILE             the first timed frame as PNG (written after timing)\n"
    "  --export F --changed-tf C  write the loaded voxels (uint16, x fastest; F.json: dims, spacing,\n"
    "                         value offset and scale) and the TF after the --tf-change edit; no rendering\n";

struct UsageError {
  std::string message;
};

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

double parseNumber(const std::string& option, const std::string& text, double lo, double hi) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v) || v < lo || v > hi)
    throw UsageError{option + " \"" + text + "\" is not a number in [" + shortNumber(lo) + ", " + shortNumber(hi) + "]"};
  return v;
}

std::vector<std::string> split(const std::string& option, const std::string& s, char sep, std::size_t count) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto at = s.find(sep, start);
    parts.push_back(s.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  if (parts.size() != count)
    throw UsageError{option + " \"" + s + "\" needs " + std::to_string(count) + " values separated by '" + sep + "'"};
  return parts;
}

struct Options {
  peers::SceneOptions scene;
  int width = 512, height = 512;
  int firstFrame = 0, frames = 20;
  float azimuth = 20.0f, azimuthStep = 2.0f, elevation = 15.0f;
  bool tfChange = false;
  std::string png, exportVoxels, changedTf;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError{a + " needs a value"};
      return argv[++i];
    };
    if (a == "--volume") o.scene.volume = value();
    else if (a == "--phantom") o.scene.phantomSize = static_cast<int>(parseNumber(a, value(), 8, 512));
    else if (a == "--raw-dims") {
      const auto p = split(a, value(), 'x', 3);
      for (int k = 0; k < 3; ++k) o.scene.rawDims[k] = static_cast<std::int64_t>(parseNumber(a, p[k], 1, 65536));
    } else if (a == "--raw-type") o.scene.rawType = value();
    else if (a == "--raw-spacing") {
      const auto p = split(a, value(), ',', 3);
      for (int k = 0; k < 3; ++k) o.scene.rawSpacing[k] = static_cast<float>(parseNumber(a, p[k], 1e-6, 1e6));
    } else if (a == "--value-offset") {
      o.scene.valueOffset = static_cast<float>(parseNumber(a, value(), -1e7, 1e7));
      o.scene.valueOffsetGiven = true;
    } else if (a == "--tf") o.scene.tf = value();
    else if (a == "--renderer") o.scene.renderer = value();
    else if (a == "--size") {
      const auto p = split(a, value(), 'x', 2);
      o.width = static_cast<int>(parseNumber(a, p[0], 1, 8192));
      o.height = static_cast<int>(parseNumber(a, p[1], 1, 8192));
    } else if (a == "--sample-distance") o.scene.sampleDistance = static_cast<float>(parseNumber(a, value(), 0.01, 16));
    else if (a == "--azimuth") o.azimuth = static_cast<float>(parseNumber(a, value(), -3600, 3600));
    else if (a == "--azimuth-step") o.azimuthStep = static_cast<float>(parseNumber(a, value(), -360, 360));
    else if (a == "--elevation") o.elevation = static_cast<float>(parseNumber(a, value(), -90, 90));
    else if (a == "--first-frame") o.firstFrame = static_cast<int>(parseNumber(a, value(), 0, 100000));
    else if (a == "--frames") o.frames = static_cast<int>(parseNumber(a, value(), 1, 10000));
    else if (a == "--shading") o.scene.shading = true;
    else if (a == "--tf-change") o.tfChange = true;
    else if (a == "--png") o.png = value();
    else if (a == "--export") o.exportVoxels = value();
    else if (a == "--changed-tf") o.changedTf = value();
    else throw UsageError{"unknown argument \"" + a + "\" (see peer_shapetf --help)"};
  }
  if (o.scene.volume.empty() == (o.scene.phantomSize == 0)) throw UsageError{"give exactly one of --volume FILE and --phantom N"};
  if (o.scene.tf.empty()) throw UsageError{"no TF: give --tf TF.iv"};
  if (o.exportVoxels.empty() != o.changedTf.empty()) throw UsageError{"--export and --changed-tf go together"};
  if (!peers::knownRenderer(o.scene.renderer))
    throw UsageError{"--renderer \"" + o.scene.renderer + "\" is not one of " PEER_RENDERER_NAMES};
  return o;
}

void quiet(const SoError* error, void*) {
  const std::string text = error->getDebugString().getString();
  if (text.find("glxglue_isdirect") == std::string::npos) std::fprintf(stderr, "%s\n", text.c_str());
}

double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

void exportForPeers(peers::PeerScene& scene, const Options& o) {
  const shapetf::Volume& v = scene.volume();
  std::string bytes(v.voxels.size() * 2, '\0');
  for (std::size_t i = 0; i < v.voxels.size(); ++i) {
    bytes[2 * i] = static_cast<char>(v.voxels[i] & 0xff);
    bytes[2 * i + 1] = static_cast<char>(v.voxels[i] >> 8);
  }
  shapetf::writeFileAtomically(o.exportVoxels, bytes);
  char header[512];
  std::snprintf(header, sizeof header,
                "{\"dims\": [%d, %d, %d], \"spacing\": [%.9g, %.9g, %.9g], \"valueOffset\": %.9g, \"valueScale\": %.9g, "
                "\"storedMin\": %d, \"storedMax\": %d, \"byteOrder\": \"little\", \"type\": \"uint16\"}\n",
                v.dims[0], v.dims[1], v.dims[2], v.spacing[0], v.spacing[1], v.spacing[2], v.valueOffset, v.valueScale,
                *std::min_element(v.voxels.begin(), v.voxels.end()), *std::max_element(v.voxels.begin(), v.voxels.end()));
  shapetf::writeFileAtomically(o.exportVoxels + ".json", header);
  scene.changeTf();
  shapetf::writeFileAtomically(o.changedTf, scene.writeTf());
  std::printf("{\"exported\": %s, \"changedTf\": %s}\n", jsonString(o.exportVoxels).c_str(), jsonString(o.changedTf).c_str());
}

void renderBlock(peers::PeerScene& scene, const Options& o) {
  ShapeTF::OffscreenImageRenderer renderer(o.width, o.height);
  auto angle = [&](int frame) { return o.azimuth + o.azimuthStep * static_cast<float>(frame); };
  scene.setView(angle(o.firstFrame), o.elevation, o.width, o.height);
  const auto w0 = Clock::now();
  renderer.render(scene.root());
  const double warmup = ms(w0, Clock::now());

  std::vector<double> times;
  std::vector<int> samples;
  std::vector<std::uint8_t> firstImage;
  for (int i = 0; i < o.frames; ++i) {
    scene.setView(angle(o.firstFrame + i), o.elevation, o.width, o.height);
    const auto t0 = Clock::now();
    auto pixels = renderer.render(scene.root());
    times.push_back(ms(t0, Clock::now()));
    samples.push_back(scene.samplesAlongView());
    if (i == 0) firstImage = std::move(pixels);
  }
  double tfChange = -1.0, changedFrame = -1.0;
  if (o.tfChange) {
    // The same view as the last frame, so that only the TF differs; then that frame once more,
    // the cost of a frame of the changed TF (a lower opacity lengthens the rays), which the
    // change is measured against.
    const auto c0 = Clock::now();
    scene.changeTf();
    renderer.render(scene.root());
    tfChange = ms(c0, Clock::now());
    const auto c1 = Clock::now();
    renderer.render(scene.root());
    changedFrame = ms(c1, Clock::now());
  }
  if (!o.png.empty()) shapetf::writePng(o.png, o.width, o.height, 3, firstImage, true);

  const shapetf::Volume& v = scene.volume();
  std::printf("{\n  \"side\": \"shapetf\",\n  \"renderer\": %s,\n  \"node\": %s,\n  \"gl_renderer\": %s,\n",
              jsonString(o.scene.renderer).c_str(), jsonString(scene.nodeName()).c_str(), jsonString(scene.glRenderer()).c_str());
  std::printf("  \"width\": %d, \"height\": %d, \"shading\": %s, \"sample_distance_voxels\": %.9g,\n", o.width, o.height,
              o.scene.shading ? "true" : "false", o.scene.sampleDistance);
  std::printf("  \"volume\": {\"dims\": [%d, %d, %d], \"spacing\": [%.9g, %.9g, %.9g]},\n", v.dims[0], v.dims[1], v.dims[2],
              v.spacing[0], v.spacing[1], v.spacing[2]);
  std::printf("  \"load_ms\": %.3f, \"warmup_ms\": %.3f,\n  \"frames\": [", scene.loadMilliseconds(), warmup);
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::printf("%s\n    {\"index\": %d, \"azimuth\": %.6g, \"elevation\": %.6g, \"ms\": %.3f, \"samples\": %d}", i ? "," : "",
                o.firstFrame + static_cast<int>(i), angle(o.firstFrame + static_cast<int>(i)), o.elevation, times[i], samples[i]);
  }
  std::printf("\n  ],\n  \"tf_change_ms\": %s,\n  \"tf_changed_frame_ms\": %s,\n  \"png\": %s\n}\n",
              tfChange < 0 ? "null" : std::to_string(tfChange).c_str(),
              changedFrame < 0 ? "null" : std::to_string(changedFrame).c_str(), o.png.empty() ? "null" : jsonString(o.png).c_str());
}

} // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (!std::strcmp(argv[i], "--list-renderers")) {
      for (const char* name : {"slicer", "slicer-post", "raycast", "raycast-cpu", "raycast-gpu"})
        if (peers::knownRenderer(name)) std::printf("%s\n", name);
      return 0;
    }
  }
  try {
    const Options o = parse(argc, argv);
    ShapeTF::init();
    SoDebugError::setHandlerCallback(quiet, nullptr);
    peers::PeerScene scene(o.scene);
    if (!o.exportVoxels.empty()) exportForPeers(scene, o);
    else renderBlock(scene, o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "peer_shapetf: %s\n", e.message.c_str());
    return 2;
  } catch (const shapetf::Error& e) {
    std::fprintf(stderr, "peer_shapetf: %s\n", e.what());
    return 1;
  }
  return 0;
}
