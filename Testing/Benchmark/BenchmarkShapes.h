#pragma once
// Vessels for the whole-process comparison with a peer centerline program:
// long tubes (length / radius >= 50), a coarse-surfaced long aorta with iliac
// branches, a tree of twelve outlets, and the named phantoms. Each is a
// surface file's content and the points given as --inlet / --outlet.
#include <Eigen/Core>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace fcbench {

struct BenchmarkShape {
  std::string Name;
  std::string Description;
  vtkSmartPointer<vtkPolyData> Surface;  // open ends or flat caps, no extra arrays
  std::vector<Eigen::Vector3d> Endpoints; // inlet first
};

// The names MakeBenchmarkShape knows, in the order they run by default.
std::vector<std::string> BenchmarkShapeNames();

// aortaPath: VMTK's aorta surface (for "vmtk-aorta"). Throws fc::InputError on an unknown name.
BenchmarkShape MakeBenchmarkShape(const std::string& name, const std::string& aortaPath);

} // namespace fcbench
