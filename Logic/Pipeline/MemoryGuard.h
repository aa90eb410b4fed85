#pragma once
// Refuses a lumen mesh that would not fit in memory, before TetGen starts
// allocating it: a run that swaps or is killed by the kernel helps nobody,
// least of all a batch of hundreds of cases.
//
// The tetrahedron count is estimated from the capped surface and the mesh
// size field: lumen volume / mean tetrahedron volume, with the edge length at
// each wall vertex from the local radius (MeshParameters), as LumenMesher
// sets it. The bytes per tetrahedron were measured on the aorta (peak
// resident size of a whole extract run at 57k, 163k and 405k tetrahedra).
#include "CappedSurface.h"
#include "MeshParameters.h"

#include <string>

namespace fc {

struct MemoryEstimate {
  double LumenVolume = 0;   // mm^3
  double Tetrahedra = 0;    // expected count
  double Bytes = 0;         // expected peak memory of mesh + flow + centerline
};

class MemoryGuard {
public:
  // Bytes a run needs beyond its tetrahedra (libraries, surface), and per tetrahedron.
  static constexpr double BaseBytes = 64.0 * 1024 * 1024;
  static constexpr double BytesPerTetrahedron = 2048;

  static MemoryEstimate Estimate(const CappedSurface& surface, const MeshParameters& mesh);

  // Throws InputError when the estimate exceeds maxBytes (or is not finite),
  // naming --max-memory and the --cells-across that would fit.
  static void CheckOrThrow(const CappedSurface& surface, const MeshParameters& mesh, double maxBytes);

  // Half the machine's physical memory.
  static double DefaultLimitBytes();
  // The process-wide limit the pipeline checks against: set once by the
  // command line (--max-memory); 0 or never set means DefaultLimitBytes().
  static void SetLimitBytes(double bytes);
  static double LimitBytes();

  // "8G", "512M", "1.5GiB", "2000000" (bytes); K/M/G/T are powers of 1024.
  // Throws InputError naming option for anything else.
  static double ParseSize(const std::string& option, const std::string& text);
  // "1.5 GiB"
  static std::string FormatSize(double bytes);
};

} // namespace fc
