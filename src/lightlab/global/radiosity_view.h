// A radiosity solution as a linear picture, for comparison with the path tracer and for .pfm /
// .exr output: primary rays through the rasterizer's camera (pixel centres) hit the solution's
// elements (Embree, eye space), whose vertex radiosities plus ρ × the ambient term are
// interpolated barycentrically — what the display scene's Gouraud shading draws, unclamped.
#pragma once

#include "lightlab/global/radiosity.h"
#include "lightlab/image/hdr.h"

namespace lightlab::global {

/// The solution of `scene` (solveRadiosity's) seen by the scene's camera at width × height
/// (the viewport; [1, Image::kMaxSize], else std::invalid_argument), in the shared units; the
/// clear colour's RGB where nothing is hit. std::invalid_argument when the solution is not of
/// this scene, std::runtime_error when Embree fails.
HdrImage radiosityImage(const Scene& scene, const RadiositySolution& solution, int width,
                        int height);

}  // namespace lightlab::global
