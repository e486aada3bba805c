#pragma once
/// \file
/// The fast CPU ray caster: one ray per pixel as core/RayCastView.h defines, on a persistent
/// thread pool over 16 x 16 pixel tiles. Its shortcuts against the definition (and the CPU
/// reference, core/ReferenceRayCaster.h):
///   - early ray termination (ALPHA): a ray stops once its opacity reaches terminationThreshold;
///   - empty-space leaping: the volume is cut into cells of cellSize()^3 voxels with the min/max of
///     the voxels their samples can read (core/BrickGrid.h, one voxel of margin); after a table
///     change one O(cells) pass marks the cells the table leaves fully transparent, and a chamfer
///     pass gives each transparent cell its chessboard distance d (in cells) to the nearest
///     visible one: a ray in such a cell jumps out of the empty (2 d - 1)^3 block of cells around
///     it, to its first sample beyond. Samples stay on the lattice
///     t0 + (k + j) h, so leaping changes no sample that is taken (the image is the same); with
///     pre-integration the first sample after a leap also takes the one before it as its slab's
///     front (the slab into a visible cell is not transparent even though its front sample is);
///   - image-space skipping (pre-integrated ALPHA with leaping): per block of 8 x 8 pixels, the
///     sampling planes between which the visible cells project (core/VisibleDepthBounds.h); a ray
///     starts and ends there, a block without any casts no ray (the same samples are taken).
/// The volume is kept as a copy with two replicated voxels around it (clamp-to-edge without
/// per-sample clamping, gradients and the cubic B-spline's 4^3 voxels included), 8-bit when every
/// value fits; it is rebuilt only when the volume or its revision changes. Shading adds, from its
/// first frame on, the voxels' central differences as a second copy (8 bytes a voxel); cubic
/// shading takes the spline's own derivative instead.
/// RayCastParameters::interpolation Cubic samples with core/CubicSampling.h (values and shading
/// gradients, core/RayCasterCubic.cpp): same lattice, termination and leaping, with a cell empty
/// for it only at chessboard distance >= 2 (its samples read two voxels beyond a cell, the cells'
/// ranges hold one).
/// Edge refinement (RayCastParameters::edgeRefinement, core/RayCastView.h) is one block in each
/// sample loop: a step whose two table positions differ by more than the threshold is split into
/// sub-steps there, with the same fetch, classification and shading as a whole step; leaping and
/// termination are unchanged (a refined step is a taken sample; its sub-samples count in
/// RayCasterStatistics::samples).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/ThreadPool.h>
#include <ShapeTF/core/VisibleDepthBounds.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace shapetf {

namespace raycast {
/// One frame's constants as the sample loops read them (core/RayCasterTileContext.h, internal).
template <typename T>
struct TileContext;
} // namespace raycast

/// What the last preparations and frames of a RayCaster cost and did (RayCaster::statistics()).
struct RayCasterStatistics {
  /// Wall time of the last volume preparation (padded copy + cell min/max), seconds.
  double volumeSeconds = 0.0;
  /// Wall time of the last table preparation (table copy + cell occupancy), seconds.
  double tableSeconds = 0.0;
  /// Wall time of the last render(), seconds.
  double frameSeconds = 0.0;
  /// Wall time of the last pre-integrated table build (the grid, and its copy as halves where a
  /// frame needs the unfolded grid), seconds.
  double preIntegrationSeconds = 0.0;
  /// Wall time of the last folded-length table build (RayCaster::setFoldSlabLength), seconds.
  double foldSeconds = 0.0;
  /// Folded-length tables built (once per pre-integrated table and slab length in use).
  std::uint64_t foldBuilds = 0;
  /// Volume preparations so far (one per new volume or revision).
  std::uint64_t volumePreparations = 0;
  /// Table preparations so far (one per new table or revision, and per volume preparation).
  std::uint64_t tablePreparations = 0;
  /// Pre-integrated tables built (once per table or quality change, on the first such frame).
  std::uint64_t preIntegrations = 0;
  /// Grid points per axis of the current pre-integrated table (0: none built).
  int preIntegratedSize = 0;
  /// render() calls that drew (with a volume, a table and a non-empty image).
  std::uint64_t frames = 0;
  /// Samples classified in the last frame.
  std::uint64_t samples = 0;
  /// Occupancy cells of the volume (RayCaster::cellSize()^3 voxels each).
  int cells = 0;
  /// Cells the current table leaves visible.
  int occupiedCells = 0;
  /// Wall time of the last gradient volume build (on the first shaded frame of a volume), seconds.
  double gradientSeconds = 0.0;
  /// Gradient volumes built (once per volume, where its value range fits 16-bit differences).
  std::uint64_t gradientBuilds = 0;
  /// Wall time of the last frame's projection of the visible cells onto the image
  /// (core/VisibleDepthBounds.h; pre-integrated ALPHA with leaping only, else 0), seconds.
  double boundsSeconds = 0.0;
};

/// The fast CPU ray caster; see the file description. One render() at a time per caster.
class SHAPETF_EXPORT RayCaster {
public:
  /// Edge of an occupancy cell, voxels, for volumes whose cells of kFineCellSize would be more
  /// than kMaxFineCells (cellSizeFor()).
  static constexpr int kCellSize = 4;
  /// Edge of an occupancy cell of a smaller volume, voxels: a 2^3 cell's value range (4^3 voxels
  /// with the margin) hides more of a noisy CT's transparent tissue than a 4^3 cell's (6^3), so
  /// fewer samples are taken (headsq 2.59 -> 1.90 M a frame, the CTA 6.9 -> 5.1 M).
  static constexpr int kFineCellSize = 2;
  /// Most cells of kFineCellSize: each TF change tests them and transforms their distances
  /// (about 6 ns a cell on two cores here), so a 256^3 volume (2 M such cells) keeps kCellSize.
  static constexpr std::size_t kMaxFineCells = std::size_t{1} << 20;
  /// The occupancy cell edge for a volume of `dims` voxels: kFineCellSize when ceil(dims / 2)
  /// has at most kMaxFineCells cells, else kCellSize.
  static int cellSizeFor(const std::array<int, 3>& dims);

  /// A caster rendering on `threads` threads, the caller's included; threads <= 0:
  /// std::thread::hardware_concurrency().
  explicit RayCaster(int threads = 0);
  /// Stops the thread pool.
  ~RayCaster();
  /// Not copyable (it owns a thread pool and per-volume copies).
  RayCaster(const RayCaster&) = delete;
  /// Not copyable.
  RayCaster& operator=(const RayCaster&) = delete;

  /// Keeps the volume; prepares it again only when the pointer or the revision differs.
  void setVolume(std::shared_ptr<const Volume> volume, std::uint64_t revision);
  /// Keeps the table; prepares it (and the occupancy of the cells) again only when it differs.
  void setTable(std::shared_ptr<const Classification> table, std::uint64_t revision);

  /// Renders the view into `rgba`: width * height * 4 bytes, premultiplied (C, A), rows bottom to
  /// top. Without a volume or a table the image is transparent.
  void render(const RayCastView& view, const RayCastParameters& parameters, std::vector<std::uint8_t>& rgba);

  /// Costs and counts of the preparations and the last frame.
  const RayCasterStatistics& statistics() const { return statistics_; }
  /// The occupancy cells (cellSize()^3 voxels, x fastest) and which of them the current table
  /// leaves visible (empty without a volume or table), e.g. for a GPU occupancy texture;
  /// occupancyGeneration() changes whenever they do.
  const BrickGrid& cells() const { return cells_; }
  /// The current volume's occupancy cell edge, voxels (cellSizeFor() its dims; kCellSize without
  /// a volume).
  int cellSize() const { return cellSize_; }
  /// Per cell (the order of cells()): 1 when the current table leaves it visible, else 0.
  const std::vector<char>& occupancy() const { return occupied_; }
  /// Per cell: 0 when visible, else the chessboard distance to the nearest visible cell (at most
  /// 255; 255 also when no cell is visible).
  const std::vector<std::uint8_t>& cellDistance() const { return distance_; }
  /// Changes whenever occupancy() and cellDistance() do.
  std::uint64_t occupancyGeneration() const { return occupancyGeneration_; }
  /// The pre-integrated table of the current table for `quality` (built on first use after a
  /// table change, over the values the cells hold); empty without a volume or table.
  const PreIntegratedTable& preIntegratedTable(float quality);
  /// Threads a render() uses, the caller's included.
  int threadCount() const { return pool_.threadCount(); }
  /// Pre-integrated ALPHA looks up rays whose slab length is the frame's sampleDistance (within
  /// kFoldTolerance, relative) in a table with that length folded in: opacity-corrected (c a, a)
  /// per grid point, interpolated bilinearly, instead of interpolating the mean extinction and
  /// emission and applying the length per sample (an exponential and a division). Other rays
  /// (perspective ones off the axis) take the unfolded path. On by default; off for A/B
  /// comparisons and tests. The images differ only by what is interpolated between grid points
  /// (opacity instead of extinction): per slab no farther from the exact slab than before
  /// (tests/core/TestRayCasterFold.cpp), 68-77 dB and at most 4 grey levels from the unfolded
  /// image on the peer benchmark's volumes.
  void setFoldSlabLength(bool fold) { fold_ = fold; }
  /// Whether setFoldSlabLength is on.
  bool foldSlabLength() const { return fold_; }
  /// Pre-integrated ALPHA with leaping starts and ends each ray at the first and last sampling
  /// plane of its block of pixels that a visible cell can reach (core/VisibleDepthBounds.h), and
  /// casts no ray where no visible cell projects: the same samples and image, without the leaps
  /// from the box's faces. On by default; off for A/B comparisons and tests.
  void setVisibleDepthBounds(bool on) { useBounds_ = on; }
  /// Whether setVisibleDepthBounds is on.
  bool visibleDepthBounds() const { return useBounds_; }
  /// The occupancy cell edge in voxels, 1 to 16, for this and later volumes; 0 (the default):
  /// cellSizeFor() each volume. A change prepares the current volume again (its cells, the
  /// occupancy). Other values throw shapetf::Error naming the value. For A/B comparisons and
  /// tests: the image does not depend on it, up to the pre-integrated grid's interpolation between
  /// points several table entries apart (docs/raycasting.md, "ninth pass").
  void setCellSize(int edge);
  /// What setCellSize() was given (0: automatic).
  int cellSizeSetting() const { return cellSizeSetting_; }
  /// With edge refinement on (RayCastParameters::edgeRefinement K > 1, the linear loop), the
  /// sub-step length sampleDistance / K is folded likewise, so an orthographic view needs no
  /// unfolded grid at all.
  /// Relative difference of a ray's slab length from the folded one that still uses the folded
  /// table: its opacity then differs by at most kFoldTolerance / e (about 4e-5) per slab.
  static constexpr float kFoldTolerance = 1e-4f;

private:
  // Tiles of kTile^2 pixels are the thread pool's work items; kPad replicated voxels around the
  // volume copy spare the sample loop all clamping.
  static constexpr int kTile = 16;
  static constexpr int kPad = 2;

  // Halves from one row of a halves table (quads_, FoldedSlabs) of `points` x `points` grid points
  // to the next: 4 halves per point and one cache line (32 halves) more. Rows of a power-of-two length
  // (2, 4, 8 KiB) all start in the same set of the first-level cache, so the two rows a lookup
  // reads, and the rows of a ray's neighbouring lookups, evicted each other (docs/raycasting.md,
  // seventh pass).
  static std::size_t halfTableRow(int points) { return 4 * static_cast<std::size_t>(points) + 32; }
  void prepareTable();
  void buildQuads();
  // The sample loop over one tile (core/RayCasterTile.cpp), for 8- and 16-bit copies.
  template <typename T>
  void renderTile(const RayCastView& view, const RayCastParameters& p, int tile, const T* volume, std::uint8_t* rgba,
                  std::uint64_t& samples) const;
  // The frame's constants as the linear sample loops read them (core/RayCasterTileContext.h).
  template <typename T>
  raycast::TileContext<T> tileContext(const RayCastParameters& p, const T* volume) const;
  // Pre-integrated ALPHA over one tile, in packets of 2 x 2 rays (core/RayCasterPackets.cpp): the
  // samples taken.
  template <typename T>
  std::uint64_t renderTilePackets(const RayCastView& view, const RayCastParameters& p, const raycast::TileContext<T>& context,
                                  int tile, std::uint8_t* rgba) const;
  // The cubic B-spline path (core/RayCasterCubic.cpp).
  void renderCubicTiles(const RayCastView& view, const RayCastParameters& p, int tiles, std::uint8_t* rgba,
                        std::vector<std::uint64_t>& samples);
  template <typename T>
  void renderTileCubic(const RayCastView& view, const RayCastParameters& p, int tile, const T* volume, std::uint8_t* rgba,
                       std::uint64_t& samples) const;

  ThreadPool pool_;
  std::shared_ptr<const Volume> volume_;
  std::uint64_t volumeRevision_ = 0;
  std::shared_ptr<const Classification> table_;
  std::uint64_t tableRevision_ = 0;
  bool tableReady_ = false;
  // The volume with 2 replicated voxels on every side; 8-bit when every value fits (half the
  // memory traffic), else 16-bit.
  std::vector<std::uint16_t> padded_;
  std::vector<std::uint8_t> padded8_;
  std::array<int, 3> paddedDims_{{0, 0, 0}};
  BrickGrid cells_;
  int cellSize_ = kCellSize;
  int cellSizeSetting_ = 0;
  double storedMin_ = 0.0, storedMax_ = 0.0; // the stored values the cells hold
  std::vector<char> occupied_;
  std::vector<std::uint8_t> distance_;
  OpacityRangeQuery entries_{Classification{}}; // the table's visible entries (the packets' trailing slabs)
  std::vector<std::uint8_t> distanceScratch_; // the distance transform's bordered copy, kept between TF changes
  // The visible cells' super-blocks, projected per pre-integrated ALPHA frame: each screen block's
  // planes (core/VisibleDepthBounds.h).
  VisibleDepthBounds bounds_;
  bool boundsReady_ = false;
  bool useBounds_ = true;
  // (n + 1) entries of r, g, b, a: the last repeated so that entry i + 1 always exists.
  std::vector<float> lut_;
  LutIndexMap map_;
  PreIntegratedTable pre_;
  bool preReady_ = false;
  int preSize_ = 0;
  // The pre-integrated grid once more as halves, row-major with rows halfTableRow() apart: a
  // bilinear lookup reads 16 bytes from each of two rows (a quarter of the floats' bytes; 2 MiB
  // for the default quality's largest grid, 512). Built only for rays the folded tables do not
  // serve (folding off, or a perspective view, whose rays differ in length).
  std::vector<std::uint16_t> quads_;
  std::size_t quadStart_ = 0;
  // The grid with a slab length folded in (setFoldSlabLength): per grid point the premultiplied
  // (c a, a) of slabFromMeans for `ratio`, as halves in the layout of quads_. A few lengths are
  // kept (the still and the interacting sample distance); all dropped with the grid.
  struct FoldedSlabs {
    float ratio = 0.0f;
    std::vector<std::uint16_t> halves;
    std::size_t start = 0;
  };
  static constexpr std::size_t kFoldedKept = 3; // > the 2 lengths one frame uses
  std::vector<FoldedSlabs> folded_;
  // Memory of dropped grids and folded tables, reused by the next ones: a TF change then writes
  // into pages already mapped (fresh ones cost it more page faults than computing the tables).
  std::vector<float> spareGrid_;
  std::vector<std::vector<std::uint16_t>> spareHalves_;
  void dropTables();
  bool fold_ = true;
  // The folded table of this frame's sampleDistance (render() sets it; null when not folding),
  // and of its edge-refinement sub-step (sampleDistance / K; null without refinement), so that a
  // refined step's sub-steps are lookups too, without the exponential of the unfolded grid.
  const FoldedSlabs* frameFolded_ = nullptr;
  const FoldedSlabs* subStepFolded_ = nullptr;
  // Builds the folded tables of the `count` (<= 2) lengths that are not cached, in one pass over
  // the grid; moves the cache's entries (look them up afterwards), never drops a requested one.
  void buildFoldedSlabs(const float* ratios, int count);
  const FoldedSlabs* cachedFoldedSlabs(float ratio) const;
  RayCasterStatistics statistics_;
  std::uint64_t occupancyGeneration_ = 0;
  // Shading's central differences per padded voxel, (x, y, z, 0) as 16-bit integers, built on the
  // first shaded frame of a volume: a sample's gradient is then one trilinear fetch of it instead
  // of six of the volume (the same value: central differences of trilinear samples one voxel
  // apart are the trilinear interpolation of the voxels' central differences). Empty where the
  // value range exceeds 32767 (then the six fetches) or before the first shaded frame.
  std::vector<std::int16_t> gradients_;
  bool gradientsTried_ = false;
  void buildGradients();
};

/// RGB bytes of a premultiplied RGBA image over a background: C + (1 - A) background.
SHAPETF_EXPORT std::vector<std::uint8_t> overBackground(const std::vector<std::uint8_t>& rgba, Rgb background);

} // namespace shapetf
