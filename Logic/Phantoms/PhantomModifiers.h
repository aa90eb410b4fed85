#pragma once
// Ways to make a phantom look more like real data: a rough wall, a labelmap.
#include "Phantom.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace fc {

// Moves every wall vertex along its normal by a Gaussian amount of standard
// deviation sigma (clamped to 3 sigma); the same seed gives the same surface.
// Cap vertices (and so the rims) stay put, so the caps stay flat and keep
// their areas. Updates Capped.Surface and ClosedSurface.
void AddSurfaceNoise(Phantom& phantom, double sigma, unsigned int seed);

// Labelmap of the lumen: unsigned char, 1 inside the closed surface, 0
// outside, isotropic spacing, covering the surface with a two-voxel margin.
vtkSmartPointer<vtkImageData> Voxelize(const Phantom& phantom, double spacing);

} // namespace fc
