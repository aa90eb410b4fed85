#pragma once
// Single tubes swept along analytic curves: exact parametric surfaces whose
// centerline and radius are known in closed form.
#include "Phantom.h"

#include <cmath>

namespace fc {

// Cylinder along +z from the origin: inlet cap at z = 0, outlet at z = length.
Phantom MakeStraightTube(double radius, double length, int resolution = DefaultPhantomResolution);

// C-shaped tube: a torus section of the given bend radius (centerline) and
// angle, starting at the origin along +z and bending toward +x.
Phantom MakeTorusTube(double tubeRadius, double bendRadius, double angle = M_PI,
  int resolution = DefaultPhantomResolution);

// Helix about +z through (helixRadius, 0, 0), rising pitch per turn.
Phantom MakeHelixTube(double tubeRadius, double helixRadius, double pitch, double turns,
  int resolution = DefaultPhantomResolution);

// Straight tube along +z with a cosine-shaped narrowing centred at length / 2:
// r(z) = R (1 - severity / 2 (1 + cos(2 pi (z - length / 2) / stenosisLength)))
// inside the stenosis, R elsewhere; severity is the diameter reduction.
Phantom MakeStenosisTube(double radius, double length, double severity = 0.7, double stenosisLength = 4.0,
  int resolution = DefaultPhantomResolution);

// The radius of MakeStenosisTube at height z.
double StenosisRadius(double radius, double length, double severity, double stenosisLength, double z);

} // namespace fc
