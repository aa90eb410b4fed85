#pragma once
// Branching tubes (bifurcation, trifurcation) built from an implicit smooth
// union of capsules, meshed with flying edges, relaxed onto the implicit
// surface and closed with flat caps at the branch ends.
#include "Phantom.h"

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace fc {

// Symmetric Y in the xz-plane: parent along +z from the inlet cap at the
// origin to the junction (0, 0, parentLength); the daughters leave the
// junction at +-angle/2 from +z (outlet 1 toward +x).
Phantom MakeYBifurcation(double parentRadius = 1.0, double daughterRadius = 0.8, double angle = M_PI / 3,
  double parentLength = 6.0, double daughterLength = 6.0, int resolution = DefaultPhantomResolution);

// Parent along +z splitting at (0, 0, parentLength) into three daughters of
// the given radii, 40 degrees off the axis at azimuths 0, 120 and 240 degrees.
Phantom MakeTrifurcation(double parentRadius = 1.0, const std::vector<double>& daughterRadii = {0.8, 0.6, 0.5},
  double parentLength = 6.0, double daughterLength = 6.0, int resolution = DefaultPhantomResolution);

// One straight branch segment of a branching phantom.
struct BranchSegment {
  Eigen::Vector3d Start, End; // Start is upstream
  double Radius = 1;
};

// General builder: segments[0] starts at the inlet; every segment end that
// no other segment starts from is an outlet (in segment order). blendRadius:
// the width of the fillet at junctions (about 0.3 R).
Phantom MakeBranchingPhantom(const std::string& name, const std::vector<BranchSegment>& segments,
  double blendRadius, int resolution = DefaultPhantomResolution);

} // namespace fc
