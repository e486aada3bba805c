#include <ShapeTF/internal/PhantomBlur.h>

namespace shapetf::internal {
namespace {

// Blurs `len` rows of `inner` contiguous values, `stride` apart, along the row index in place,
// edges replicated. The original values of the last radius + 1 rows are kept in a ring, so that
// every pass reads contiguous rows.
void blurRows(Fixed* d, int len, std::size_t inner, std::size_t stride, const std::vector<float>& w, int radius,
              std::vector<float>& ring, std::vector<float>& out) {
  const std::size_t slots = static_cast<std::size_t>(radius) + 1;
  ring.resize(slots * inner);
  out.resize(inner);
  for (int k = 0; k < len; ++k) {
    Fixed* row = d + static_cast<std::size_t>(k) * stride;
    std::transform(row, row + inner, ring.data() + (static_cast<std::size_t>(k) % slots) * inner, fromFixed);
    std::fill(out.begin(), out.end(), 0.0f);
    for (int t = -radius; t <= radius; ++t) {
      const int q = std::clamp(k + t, 0, len - 1);
      const float wt = w[static_cast<std::size_t>(t + radius)];
      if (q <= k) {
        const float* src = ring.data() + (static_cast<std::size_t>(q) % slots) * inner;
        for (std::size_t i = 0; i < inner; ++i) out[i] += wt * src[i];
      } else {
        const Fixed* src = d + static_cast<std::size_t>(q) * stride;
        for (std::size_t i = 0; i < inner; ++i) out[i] += wt * fromFixed(src[i]);
      }
    }
    std::transform(out.begin(), out.end(), row, toFixed);
  }
}

} // namespace

void blurPhantom(std::vector<Fixed>& field, int size, float fwhmVoxels, std::array<int, 3> lo, std::array<int, 3> hi) {
  const double sigma = fwhmVoxels / 2.3548200450309493;
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> w(static_cast<std::size_t>(2 * radius + 1));
  double sum = 0.0;
  for (int i = -radius; i <= radius; ++i) sum += std::exp(-0.5 * i * i / (sigma * sigma));
  for (int i = -radius; i <= radius; ++i)
    w[static_cast<std::size_t>(i + radius)] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)) / sum);
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::max(0, lo[d] - radius);
    hi[d] = std::min(size - 1, hi[d] + radius);
    if (lo[d] > hi[d]) return;
  }
  const std::size_t n = static_cast<std::size_t>(size);
  const int len[3] = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
  const std::size_t width = static_cast<std::size_t>(len[0]);
  const auto at = [&](int i, int j, int k) { return field.data() + (static_cast<std::size_t>(k) * n + j) * n + i; };
  std::vector<float> line(width), ring, out;
  for (int k = lo[2]; k <= hi[2]; ++k) // x: each line is contiguous
    for (int j = lo[1]; j <= hi[1]; ++j) {
      Fixed* d = at(lo[0], j, k);
      std::transform(d, d + width, line.begin(), fromFixed);
      for (int i = 0; i < len[0]; ++i) {
        float acc = 0.0f;
        for (int t = -radius; t <= radius; ++t)
          acc += w[static_cast<std::size_t>(t + radius)] * line[static_cast<std::size_t>(std::clamp(i + t, 0, len[0] - 1))];
        d[i] = toFixed(acc);
      }
    }
  for (int k = lo[2]; k <= hi[2]; ++k) blurRows(at(lo[0], lo[1], k), len[1], width, n, w, radius, ring, out);     // y
  for (int j = lo[1]; j <= hi[1]; ++j) blurRows(at(lo[0], j, lo[2]), len[2], width, n * n, w, radius, ring, out); // z
}

} // namespace shapetf::internal
