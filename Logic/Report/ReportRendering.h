#pragma once
// Off-screen pictures of a centerline result, written as PNG. Debian's VTK
// renders through X only (no EGL, no OSMesa): an X display is needed, which
// xvfb-run provides on a machine without a screen.
#include "CenterlineResult.h"
#include "PathProfile.h"
#include "Stenosis.h"

#include <string>

class vtkPolyData;

namespace fc {

struct PictureSize {
  int Width = 1200;
  int Height = 900;
};

// True when an X display is set (off-screen rendering still needs one here).
bool RenderingAvailable();
// Throws ComputeError saying how to get a display when RenderingAvailable() is false.
void RequireRendering();

// The vessel surface (translucent), the centerline as tubes coloured by
// radius with a colour bar, and the inlet and outlets labelled.
void RenderCenterlineView(vtkPolyData* surface, const CenterlineResult& result, const std::string& pngPath,
  const PictureSize& size = PictureSize());
// Isobaric surfaces coloured by their "Pressure" cell array, inside the
// faint vessel surface (surface may be null).
void RenderIsobarView(vtkPolyData* isobars, vtkPolyData* surface, const std::string& pngPath,
  const PictureSize& size = PictureSize());
// Radius against arc length along one path (inscribed and equivalent radius
// when present), the narrowest point and its reference radius marked.
void RenderRadiusPlot(const PathProfile& path, const StenosisMeasurement& stenosis, const std::string& pngPath,
  const PictureSize& size = PictureSize{ 1000, 500 });

} // namespace fc
