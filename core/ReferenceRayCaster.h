#pragma once
/// \file
/// The CPU reference of ray casting: every pixel's ray is sampled exactly as core/RayCastView.h
/// defines (samples at t0 + (k + j) h), with the plain trilinear sampler of
/// core/ReferenceCompositor.h (or, for RayCastParameters::interpolation Cubic, core/CubicSampling.h), the table of core/Classification.h and the shading of
/// core/Compositing.h, composited front to back over all samples: no early termination and no
/// empty-space leaping (the fast caster's shortcuts), so tests can measure what those cost.
/// PreIntegrated classification looks each slab up (PreIntegratedTable::lookup, in double) in a
/// table over the range of all voxels, of the size the definition gives. Edge refinement
/// (RayCastParameters::edgeRefinement) splits steps as the definition says, with the same samplers.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/RayCastView.h>
#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <vector>

namespace shapetf {

/// The image as RGB bytes, rows bottom to top: C + (1 - A) background per pixel. An empty volume
/// or table gives the background.
SHAPETF_EXPORT std::vector<std::uint8_t> rayCastReference(const Volume& volume, const Classification& table,
                                                          const RayCastParameters& parameters, const RayCastView& view,
                                                          Rgb background);

/// Blinn-Phong with a headlight (core/Compositing.h) of colour c at texture coordinate t, from
/// central differences of trilinear samples one voxel apart (Linear) or the analytic gradient of
/// the cubic B-spline (Cubic, core/CubicSampling.h); `toEye` is unit.
SHAPETF_EXPORT Rgba shadeReference(const Volume& volume, Vec3 t, Rgba c, Vec3 toEye, const ShadingParameters& s,
                                   Interpolation interpolation = Interpolation::Linear);

} // namespace shapetf
