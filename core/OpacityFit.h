#pragma once
/// \file
/// Fitting a piecewise-linear opacity (a preset's points) by trapezoids and ramps whose maximum is
/// the LUT opacity (core/LutSampler.h).
///
/// The target f is given by points (x_k, y_k), x normalized to [0,1] and non-decreasing, y in [0,1];
/// f is linear between points, constant beyond the ends, and at two points with one position the
/// later one holds (a step). The result is a set of primitives whose maximum M satisfies, at every
/// grid position (the LUT entries i / entries and every x_k),
///     |M - f| <= tolerance,
/// and M <= f + tolerance everywhere, not only on the grid.
///
/// Algorithm (docs/interop.md has the worked reasoning):
///  1. Candidates. For a level h, let g = f + tolerance and C = [c0, c1] a connected piece of
///     {p : g(p) >= h}. The maximal admissible primitive of (h, C) has its plateau on C at height h
///     and the shallowest slopes that stay under g: the rising slope ends at (c0, h) and starts at
///     lowerLeft = max(0, max_k (h x_k - g_k c0) / (h - g_k)) over the points left of c0 with
///     g_k < h (a line and a piecewise-linear g only need comparing at g's points), the falling
///     slope mirrors it; a piece reaching p = 1 gives a ramp, one starting at p = 0 a zero-width
///     left slope. Levels: every y_k and y_k + tolerance, and multiples of tolerance / 2.
///  2. Greedy cover. Every candidate lies under f + tolerance by construction, so only
///     M >= f - tolerance remains: repeatedly take the candidate that lifts the most grid positions
///     still below f - tolerance up to it (ties: the one closer to f over all positions), until
///     none is left or maxPrimitives are used; then drop every primitive the others make
///     redundant, and replace any two primitives by one candidate that covers every position
///     only those two cover.
///  3. Exactness first. The fit is run with tolerance 1e-6 first; if it succeeds, f already is a
///     maximum of primitives and the result is exact (up to float rounding). Otherwise the fit
///     is run with the given tolerance.
/// Greedy cover does not promise the minimum count; lowerBound says how far it can be from it.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Trapezoid.h>

#include <cstddef>
#include <vector>

namespace shapetf {

/// Most points a fit accepts (Slicer's and ParaView's presets have at most a dozen); the cost grows
/// with the points times the grid.
constexpr size_t kMaxFitPoints = 256;

/// Limits of an opacity fit.
struct OpacityFitOptions {
  /// Largest allowed |M - f|; default one 8-bit step.
  double tolerance = 1.0 / 255.0;
  /// Most primitives the fit may use, in [1, 256].
  int maxPrimitives = 128;
  /// LUT entries of the grid the cover is checked on, in [2, 65536].
  int entries = 4096;
};

/// The trapezoids of a fit and how well they cover the opacity curve.
struct OpacityFitResult {
  /// The fitted trapezoids.
  std::vector<Trapezoid> primitives;
  /// True when f is a maximum of primitives (the 1e-6 pass succeeded).
  bool exact = false;
  /// True when every grid position is within the tolerance (always true when exact).
  bool withinTolerance = false;
  /// No cover made of the candidates of step 1 has fewer primitives: grid positions of which no
  /// two share a candidate, each needing one of its own (greedy, so a bound, not the minimum).
  /// For an exact fit, the count of its primitives (not searched further).
  int lowerBound = 0;
};

/// Fits f as documented above. Throws shapetf::Error when the points are empty, more than
/// kMaxFitPoints, of unequal count, not finite, decreasing in x, outside [0,1], or the options are
/// out of range.
SHAPETF_EXPORT OpacityFitResult fitOpacity(const std::vector<double>& x, const std::vector<double>& y,
                                           const OpacityFitOptions& options = {});

/// f at p, as defined above (clamped ends, later point at a shared position).
SHAPETF_EXPORT double piecewiseLinearAt(const std::vector<double>& x, const std::vector<double>& y, double p);

} // namespace shapetf
