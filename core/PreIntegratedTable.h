#pragma once
/// \file
/// Pre-integrated classification (Engel, Kraus, Ertl 2001): the classified contribution of a
/// whole slab of a ray, between a front and a back sample, instead of one sample's. The data is
/// taken to vary linearly along the slab, so the slab's optical depth and emission are integrals
/// of the transfer function between the two sample values; steep TFs (a bone ramp, a narrow vessel
/// trapezoid) then need no more samples than the data itself, which removes the "wood-grain" rings
/// of post-classification.
///
/// The model, in table positions x (LUT entry units, as core/Classification.h maps stored values;
/// see lutIndexMap):
///   - extinction per reference thickness (one voxel, the smallest spacing, as the LUT's alphas):
///     sigma_i = -ln(1 - alpha_i) at entry i, with alpha capped at 1 - e^-kMaxExtinction;
///   - emission per reference thickness: e_i = sigma_i * colour_i (per channel);
///   - sigma(x) and e(x) are linear between entries (so a constant TF gives exactly the
///     post-classification result), constant beyond the first and last entries, as classify().
/// A slab from front position xf to back position xb, `ratio` reference thicknesses long, has the
/// mean extinction S = (A(xb) - A(xf)) / (xb - xf), A the integral function of sigma (sigma(xf)
/// when xf = xb), and the mean emission E likewise. Its contribution, premultiplied:
///   alpha = 1 - exp(-S * ratio),   rgb = (E / S) * alpha   (rgb = E * ratio when S = 0),
/// i.e. the extinction-weighted mean colour of the slab times its opacity. The opacity is exact for
/// linear data; the colour neglects the attenuation inside the slab for its weights (the usual
/// integral-function approximation), which is exact for a constant colour and differs from the
/// exact emission-absorption integral by at most min(S ratio, 2) * alpha * (colour range of the
/// slab); unlike Engel's unweighted form it never exceeds alpha.
///
/// The table: a size x size grid of the mean values (E_r, E_g, E_b, S), entry (i, j) for front
/// grid point i and back grid point j; grid point k stands for position
/// positionMin + k (positionMax - positionMin) / (size - 1). The slab length is applied after the
/// lookup (the formula above), so one table serves every slab length: a TF change rebuilds it, a
/// new view or a perspective camera (a sample distance per fragment) does not. rgbaForSlab() folds a
/// fixed length into the classic RGBA table for renderers with a constant step.
///
/// Resolution: a grid step of (positionMax - positionMin) / (size - 1) LUT entries. The grid
/// only needs to cover the positions the volume's values reach (storedValuePositions()); there,
/// chooseSize() takes one grid point per LUT entry up to a cap from a quality in [0, 1]
/// (256, 512, 1024 for 0, 0.5, 1). A coarser grid than the LUT (12- and 16-bit data) blurs TF
/// features narrower than a grid step only for slabs whose two samples are both within them; a slab
/// crossing a feature still integrates it, since the grid points hold exact integrals of the full
/// LUT, not a resampled one. Bilinear lookup between grid points (lookup(), the GPU texture
/// filter) is the only approximation of the table against slab().

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/ThreadPool.h>
#include <ShapeTF/core/Volume.h>

#include <vector>

namespace shapetf {

/// The table positions that a volume's stored values can reach (its present values, through the
/// LUT's index map), ascending; a single value gives a range one LUT entry wide around it.
struct PositionRange {
  double min = 0.0; ///< the smallest table position
  double max = 1.0; ///< the largest table position
};

/// From the smallest and largest stored value present (found by a pass over the voxels).
SHAPETF_EXPORT PositionRange storedValuePositions(const Classification& table, const Volume& volume);
/// The same for given smallest and largest stored values (e.g. from core/BrickGrid.h).
SHAPETF_EXPORT PositionRange storedValuePositions(const Classification& table, const Volume& volume, double storedMin,
                                                  double storedMax);

/// The size x size grid of a LUT's slab means, and the exact slab integrals (see the file
/// description).
class SHAPETF_EXPORT PreIntegratedTable {
public:
  /// Extinction of an entry of alpha 1 (then alpha after one reference thickness is
  /// 1 - e^-40, indistinguishable from 1).
  static constexpr double kMaxExtinction = 40.0;
  /// The smallest grid size (two grid points per axis).
  static constexpr int kMinSize = 2;
  /// The largest grid size (4096^2 x 4 floats, 256 MiB).
  static constexpr int kMaxSize = 4096;

  /// An empty table (size() 0).
  PreIntegratedTable() = default;
  /// Builds the grid for positions [positionMin, positionMax] from `table` in O(size^2 + LUT
  /// size). size is clamped to [kMinSize, kMaxSize]; an inverted range is swapped and an empty one
  /// widened to one entry; an empty LUT gives an empty table; non-finite positions give [0, 1].
  /// With a pool the grid's rows are computed on its threads (the same values: every entry is
  /// computed alone). `storage` is memory to build the grid in (e.g. releaseGrid() of the table
  /// this one replaces): its contents are overwritten; reusing it spares a TF change the page
  /// faults of a fresh 4 MiB grid (512 points), which cost more than computing it.
  PreIntegratedTable(const Classification& table, double positionMin, double positionMax, int size,
                     ThreadPool* pool = nullptr, std::vector<float> storage = {});

  /// Empties the table (size() 0) and hands its grid's memory over for the next table's storage.
  std::vector<float> releaseGrid();

  /// Grid points per axis; 0 for an empty table.
  int size() const { return size_; }
  /// True for a table without a grid (default-constructed or from an empty LUT).
  bool empty() const { return size_ == 0; }
  /// The table position of grid point 0.
  double positionMin() const { return positionMin_; }
  /// The table position of grid point size() - 1.
  double positionMax() const { return positionMax_; }
  /// Grid coordinate (0 .. size - 1) of table position x, clamped to the grid.
  double gridCoordinate(double x) const;

  /// The grid: size * size * 4 floats, (E_r, E_g, E_b, S) of front grid point i and back grid
  /// point j at index 4 (j size + i); rows are back values, columns front values.
  const std::vector<float>& grid() const { return grid_; }

  /// The exact slab (no grid): front and back table positions (any real numbers), length in
  /// reference thicknesses (<= 0 gives a transparent slab). Premultiplied colour and alpha.
  Rgba slab(double frontPosition, double backPosition, double ratio) const;
  /// The slab through the grid as a GPU does it: the mean values interpolated bilinearly between
  /// the grid points around (gridCoordinate(front), gridCoordinate(back)), then the formula above.
  Rgba lookup(double frontPosition, double backPosition, double ratio) const;
  /// Mean extinction S and emission E of the slab between two positions, exactly (r, g, b = E,
  /// a = S; not premultiplied, per reference thickness).
  Rgba meanExtinction(double frontPosition, double backPosition) const;

  /// The classic pre-integrated RGBA table for one slab length (premultiplied colour, alpha),
  /// same layout as grid(): for renderers whose sample distance is the same everywhere.
  std::vector<float> rgbaForSlab(double ratio) const;

  /// The grid size for a volume spanning `spannedEntries` LUT entries (positionMax -
  /// positionMin) at `quality` in [0, 1] (clamped; NaN counts as 0.5): one grid point per entry
  /// plus one, at least 256 (small ranges gain from a finer grid than the LUT, since a slab's
  /// mean is not linear in its end values) and at most 256 * 4^quality (256, 512, 1024).
  static int chooseSize(double spannedEntries, float quality);

  /// premultiplied slab contribution from mean extinction and emission (the formula above).
  static Rgba slabFromMeans(const Rgba& means, double ratio);

private:
  // Integral of the piecewise-linear per-entry quantities (4 channels) from 0 to x.
  void integralAt(double x, double out[4]) const;
  void valueAt(double x, double out[4]) const;

  std::vector<double> entries_; // 4 per LUT entry: e_r, e_g, e_b, sigma
  std::vector<double> prefix_;  // 4 per LUT entry: integral from entry 0 to entry i
  int lutSize_ = 0;
  int size_ = 0;
  double positionMin_ = 0.0;
  double positionMax_ = 1.0;
  std::vector<float> grid_;
};

} // namespace shapetf
