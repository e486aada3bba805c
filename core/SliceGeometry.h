#pragma once
/// \file
/// The proxy geometry of texture slicing (thesis 2.2.2): parallel planes through a box, and each
/// plane's intersection with a box as a convex polygon. Shared by the GL renderer and the CPU
/// reference compositor, so that both sample the volume on exactly the same planes.
///
/// Conventions: a plane is { p : dot(normal, p) = d } with a unit normal; `normal` points away from
/// the viewer (the viewing direction), so a larger d is farther away. Plane sets are listed back to
/// front (d descending). Distances are in the box's units (millimetres for volumes).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <vector>

namespace shapetf {

/// A stack of parallel slicing planes through a box, back to front.
struct SlicePlanes {
  /// Unit normal, the viewing direction.
  Vec3 normal{0.0f, 0.0f, -1.0f};
  /// Plane offsets, back to front (descending).
  std::vector<float> distances;
  /// Distance between neighbouring planes (along the normal).
  float spacing = 0.0f;
};

/// `count` planes perpendicular to `viewDirection` (normalized here; must not be zero) that cut
/// `box` into `count` layers of equal thickness: the box spans [dMin, dMax] along the normal,
/// spacing = (dMax - dMin) / count, plane i (front to back) at dMin + (i + 0.5) * spacing. The
/// 3D-texture path. count < 1 or a zero direction gives no planes.
SHAPETF_EXPORT SlicePlanes viewAlignedPlanes(const Box& box, Vec3 viewDirection, int count);

/// The 2D-texture path: `count` planes perpendicular to the box axis `axis` (0, 1, 2) that is
/// closest to `viewDirection` (largest |component|, so the stack switches at 45 degrees), evenly
/// through the box as above; the normal is +axis or -axis, whichever faces away from the viewer.
SHAPETF_EXPORT SlicePlanes objectAlignedPlanes(const Box& box, Vec3 viewDirection, int count);

/// The axis objectAlignedPlanes() picks for this direction.
SHAPETF_EXPORT int dominantAxis(Vec3 viewDirection);

/// Intersection of the plane dot(normal, p) = d with `box`: writes the 3 to 6 vertices of the
/// convex polygon into `out`, counter-clockwise as seen by a viewer looking along `normal`, and
/// returns their number; returns 0 when the plane misses the box or only touches an edge or a
/// corner. Vertices on a box edge are computed from that edge's two corners in a fixed order, so
/// boxes that share an edge give bit-identical vertices there (no cracks or double blending
/// between neighbouring bricks).
SHAPETF_EXPORT int slicePolygon(const Box& box, Vec3 normal, float d, std::array<Vec3, 6>& out);

/// The box a volume occupies: centred on the origin, dims * spacing millimetres in size. Voxel
/// (i, j, k) is the cell whose centre is min + ((i, j, k) + 0.5) * spacing.
SHAPETF_EXPORT Box volumeBox(const Volume& volume);

/// Texture coordinate in [0,1]^3 of a point of volumeBox(volume) (box min maps to 0, max to 1).
SHAPETF_EXPORT Vec3 textureCoordinate(const Box& box, Vec3 p);

} // namespace shapetf
