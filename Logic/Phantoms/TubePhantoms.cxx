#include "TubePhantoms.h"

#include "Errors.h"
#include "SweptTube.h"

#include <cmath>

namespace fc {

namespace {
void RequirePositive(const char* generator, const char* parameter, double value)
{
  if (!(value > 0) || !std::isfinite(value))
  {
    throw InputError(std::string(generator) + ": " + parameter + " must be positive (got " + std::to_string(value) + ")");
  }
}
} // namespace

Phantom MakeStraightTube(double radius, double length, int resolution)
{
  RequirePositive("MakeStraightTube", "radius", radius);
  RequirePositive("MakeStraightTube", "length", length);
  SweepPath path;
  path.Length = length;
  path.NominalRadius = radius;
  path.Position = [](double s) { return Eigen::Vector3d(0, 0, s); };
  path.Tangent = [](double) { return Eigen::Vector3d(0, 0, 1); };
  path.Radius = [radius](double) { return radius; };
  path.InitialNormal = Eigen::Vector3d::UnitX();
  return SweepTube("straight tube", path, resolution);
}

Phantom MakeTorusTube(double tubeRadius, double bendRadius, double angle, int resolution)
{
  RequirePositive("MakeTorusTube", "tubeRadius", tubeRadius);
  RequirePositive("MakeTorusTube", "angle", angle);
  if (!(bendRadius > tubeRadius))
  {
    throw InputError("MakeTorusTube: bendRadius must exceed tubeRadius (the tube would intersect itself)");
  }
  if (angle >= 2 * M_PI)
  {
    throw InputError("MakeTorusTube: angle must be below 2 pi (the ends would overlap)");
  }
  SweepPath path;
  path.Length = bendRadius * angle;
  path.NominalRadius = tubeRadius;
  path.Position = [bendRadius](double s) {
    const double phi = s / bendRadius;
    return Eigen::Vector3d(bendRadius * (1 - std::cos(phi)), 0, bendRadius * std::sin(phi));
  };
  path.Tangent = [bendRadius](double s) {
    const double phi = s / bendRadius;
    return Eigen::Vector3d(std::sin(phi), 0, std::cos(phi));
  };
  path.Radius = [tubeRadius](double) { return tubeRadius; };
  path.InitialNormal = Eigen::Vector3d::UnitX();
  return SweepTube("torus tube", path, resolution);
}

Phantom MakeHelixTube(double tubeRadius, double helixRadius, double pitch, double turns, int resolution)
{
  RequirePositive("MakeHelixTube", "tubeRadius", tubeRadius);
  RequirePositive("MakeHelixTube", "helixRadius", helixRadius);
  RequirePositive("MakeHelixTube", "turns", turns);
  if (!(pitch > 2 * tubeRadius) && turns > 1)
  {
    throw InputError("MakeHelixTube: pitch must exceed the tube diameter (consecutive turns would intersect)");
  }
  const double rise = pitch / (2 * M_PI);
  const double speed = std::sqrt(helixRadius * helixRadius + rise * rise);
  const double curvatureRadius = (helixRadius * helixRadius + rise * rise) / helixRadius;
  if (!(curvatureRadius > tubeRadius))
  {
    throw InputError("MakeHelixTube: the helix bends tighter than the tube radius (the wall would fold)");
  }
  SweepPath path;
  path.Length = speed * 2 * M_PI * turns;
  path.NominalRadius = tubeRadius;
  path.Position = [=](double s) -> Eigen::Vector3d {
    const double t = s / speed;
    return Eigen::Vector3d(helixRadius * std::cos(t), helixRadius * std::sin(t), rise * t);
  };
  path.Tangent = [=](double s) -> Eigen::Vector3d {
    const double t = s / speed;
    return Eigen::Vector3d(-helixRadius * std::sin(t), helixRadius * std::cos(t), rise) / speed;
  };
  path.Radius = [tubeRadius](double) { return tubeRadius; };
  path.InitialNormal = Eigen::Vector3d::UnitX();
  return SweepTube("helix tube", path, resolution);
}

double StenosisRadius(double radius, double length, double severity, double stenosisLength, double z)
{
  const double offset = z - 0.5 * length;
  if (std::fabs(offset) >= 0.5 * stenosisLength)
  {
    return radius;
  }
  return radius * (1 - 0.5 * severity * (1 + std::cos(2 * M_PI * offset / stenosisLength)));
}

Phantom MakeStenosisTube(double radius, double length, double severity, double stenosisLength, int resolution)
{
  RequirePositive("MakeStenosisTube", "radius", radius);
  RequirePositive("MakeStenosisTube", "length", length);
  RequirePositive("MakeStenosisTube", "stenosisLength", stenosisLength);
  if (!(severity >= 0 && severity < 1))
  {
    throw InputError("MakeStenosisTube: severity (diameter reduction) must be in [0, 1)");
  }
  if (stenosisLength > length)
  {
    throw InputError("MakeStenosisTube: stenosisLength must not exceed the tube length");
  }
  SweepPath path;
  path.Length = length;
  path.NominalRadius = radius;
  path.Position = [](double s) { return Eigen::Vector3d(0, 0, s); };
  path.Tangent = [](double) { return Eigen::Vector3d(0, 0, 1); };
  path.Radius = [=](double s) { return StenosisRadius(radius, length, severity, stenosisLength, s); };
  path.InitialNormal = Eigen::Vector3d::UnitX();
  return SweepTube("stenosis tube", path, resolution);
}

} // namespace fc
