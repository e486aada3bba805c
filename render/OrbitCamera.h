#pragma once
/// \file
/// A camera that looks at a volume box from a direction given in degrees, and the matching rays
/// for the CPU reference compositor.
///
/// Azimuth and elevation: with both 0 the camera looks along +y (from the -y side) with +z up;
/// azimuth turns the camera about +z (clockwise seen from above: 90 = looking along +x, from the -x side),
/// elevation raises it towards +z (90 = looking straight down, then +y is up).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/Vec3.h>

class SoOrthographicCamera;

namespace ShapeTF {

/// The unit viewing direction (camera to target) of azimuth/elevation in degrees.
SHAPETF_EXPORT shapetf::Vec3 orbitDirection(float azimuthDegrees, float elevationDegrees);

/// A new orthographic camera (refcount 0) aimed at the centre of `box`, seeing all of it from
/// any direction (height = the box diagonal), with aspect ratio width / height.
SHAPETF_EXPORT SoOrthographicCamera* makeOrbitCamera(const shapetf::Box& box, float azimuthDegrees,
                                                     float elevationDegrees, int width, int height);

/// Rays through the pixel centres of a width x height image seen by `camera` (its view volume
/// at that aspect ratio), in world space.
SHAPETF_EXPORT shapetf::ReferenceView referenceView(const SoOrthographicCamera& camera, int width, int height);

} // namespace ShapeTF
