// A phantom voxelized at a fraction of its radius, turned back into a surface
// (flying edges, smoothing, decimation) and run through the whole pipeline:
// the centerline must stay within the given fraction of R of the truth.
// Arguments: PHANTOM (y | trifurcation | straight) SPACING/R TOLERANCE/R.
#include "BinaryLabelmap.h"
#include "FlowCenterlinePipeline.h"
#include "BranchingPhantoms.h"
#include "LabelmapSurface.h"
#include "PhantomModifiers.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  FC_CHECK(argc == 4);
  FC_CHECK(std::atof(argv[2]) > 0);
  const std::string name = argv[1];
  const double spacingFactor = std::atof(argv[2]);
  const double tolerance = std::atof(argv[3]);
  fc::Phantom phantom = name == "trifurcation" ? fc::MakeTrifurcation()
    : name == "straight"                      ? fc::MakeStraightTube(1.0, 10.0)
                                              : fc::MakeYBifurcation();
  const double R = phantom.NominalRadius;
  const fc::BinaryLabelmap labelmap = fc::LabelmapFromImageData(fc::Voxelize(phantom, spacingFactor * R), "phantom");
  const fc::LabelmapSurface extracted = fc::ExtractLabelmapSurface(labelmap, fc::LabelmapSurfaceParameters());
  FC_CHECK(extracted.Notes.empty()); // one piece
  vtkSmartPointer<vtkPolyData> surface = fc::PrepareSurface(extracted.Surface, "voxelized phantom");

  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult result = pipeline.Run(surface, parameters);
  FC_CHECK(result.Centerline.Boundaries.size() == phantom.Endpoints.size());

  double worstMean = 0;
  for (size_t k = 1; k < phantom.Endpoints.size(); ++k)
  {
    const std::vector<Eigen::Vector3d> path = result.Centerline.PathPoints(result.Centerline.Boundaries[k].Id);
    FC_CHECK(path.size() > 2);
    // Away from the ends (one radius), where the cut planes decide the shape.
    double sum = 0, worst = 0;
    int count = 0;
    for (const Eigen::Vector3d& p : path)
    {
      if ((p - phantom.Endpoints[0]).norm() < 1.5 * R || (p - phantom.Endpoints[k]).norm() < 1.5 * R)
      {
        continue;
      }
      const double d = phantom.DistanceToTrueCenterline(p);
      sum += d;
      worst = std::max(worst, d);
      ++count;
    }
    FC_CHECK(count > 10);
    const double mean = sum / count;
    std::printf("%s at %.2f R: path %zu mean distance %.4f R, max %.4f R\n", name.c_str(), spacingFactor, k, mean / R, worst / R);
    worstMean = std::max(worstMean, mean);
  }
  FC_CHECK(worstMean <= tolerance * R);
  return EXIT_SUCCESS;
}
