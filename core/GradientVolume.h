#pragma once
/// \file
/// Gradient magnitude per voxel, the second axis of 2D transfer functions (value x |gradient|).
///
/// For voxel (i, j, k) the derivative along each index axis a is a central difference of the data
/// values (valueOffset + valueScale * stored) one voxel either side, divided by the distance between
/// them in millimetres: (f[i+1] - f[i-1]) / (2 spacing[a]). On the first and last voxel of an axis
/// the one-sided difference to its single neighbour is used ((f[1] - f[0]) / spacing[a] and
/// (f[n-1] - f[n-2]) / spacing[a]), so a linear ramp has its exact slope everywhere, borders
/// included; an axis one voxel long contributes 0. The magnitude is the Euclidean norm of the three
/// derivatives, in data units per millimetre (HU/mm for CT). The index axes are orthonormal in the
/// patient frame (Volume::direction), so the magnitude does not depend on the orientation.
///
/// The result is a Volume on the same grid (dims, spacing, direction, origin) whose stored values
/// quantize the magnitude to 16 bits over [0, largest magnitude]: magnitude = valueScale * stored,
/// valueOffset 0, valueScale = largest / 65535 (1 for a constant volume, whose magnitudes are all
/// 0), so the quantization error is at most valueScale / 2. minValue and maxValue are the smallest
/// and largest quantized magnitudes, bitsUsed 16, unit the source's unit + "/mm" ("HU/mm"; "/mm"
/// when the source has none). Being a Volume, it shares the value volume's sampling, histogram
/// and texture code. It is computed once per volume on the CPU with `threads` threads (<= 0: all
/// cores), z slices split between them; the result does not depend on the thread count.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

namespace shapetf {

/// The gradient magnitude volume of `volume` as described above; an empty volume gives an empty one.
SHAPETF_EXPORT Volume computeGradientMagnitude(const Volume& volume, int threads = 0);

/// The same magnitudes quantized to 8 bits over the same [0, largest magnitude] (valueScale =
/// largest / 255): the form the slicer uploads next to 8-bit value textures so that both textures
/// have one brick layout. The error is at most valueScale / 2 of the 8-bit volume.
SHAPETF_EXPORT Volume requantizeGradient8(const Volume& gradient);

} // namespace shapetf
