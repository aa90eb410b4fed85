// Acceptance: aorta-surface-open-ends.stl with no endpoints given (each rim a
// boundary, the widest the inlet) gives two paths within 5 % of the mean
// radius of VMTK's aorta-centerline.vtp, away from the ends (two mean radii
// from each end of VMTK's lines), as mean distance from VMTK's points.
#include "FlowCenterlinePipeline.h"
#include "TestingMacros.h"
#include "VesselInput.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataReader.h>

namespace {
double DistanceToPolyline(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& line)
{
  double best = 1e300;
  for (size_t i = 0; i + 1 < line.size(); ++i)
  {
    const Eigen::Vector3d ab = line[i + 1] - line[i];
    const double t = std::clamp((p - line[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (line[i] + t * ab - p).norm());
  }
  return best;
}
} // namespace

int main()
{
  const std::string open = fctest::SharedDataFile("vmtk/aorta-surface-open-ends.stl");
  const std::string reference = fctest::SharedDataFile("vmtk/aorta-centerline.vtp");
  FC_REQUIRE_SHARED_DATA(open);
  FC_REQUIRE_SHARED_DATA(reference);
  const fc::VesselInput input = fc::ReadVesselInput(open, fc::VesselInputOptions());
  FC_CHECK(input.Endpoints.size() == 3);
  fc::PipelineParameters parameters;
  parameters.Endpoints = input.Endpoints;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult result = pipeline.Run(input.Surface, parameters);
  FC_CHECK(result.Centerline.Boundaries.size() == 3);
  std::vector<std::vector<Eigen::Vector3d>> paths;
  for (size_t k = 1; k < 3; ++k)
  {
    paths.push_back(result.Centerline.PathPoints(result.Centerline.Boundaries[k].Id));
  }

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(reference.c_str());
  reader->Update();
  vtkPolyData* vmtk = reader->GetOutput();
  vtkDataArray* radius = vmtk->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  FC_CHECK(radius);
  double meanRadius = 0;
  for (vtkIdType p = 0; p < radius->GetNumberOfTuples(); ++p)
  {
    meanRadius += radius->GetComponent(p, 0) / radius->GetNumberOfTuples();
  }
  vtkNew<vtkIdList> ids;
  vmtk->GetLines()->InitTraversal();
  int line = 0;
  bool good = true;
  while (vmtk->GetLines()->GetNextCell(ids))
  {
    std::vector<Eigen::Vector3d> points;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      vmtk->GetPoint(ids->GetId(i), x);
      points.emplace_back(x[0], x[1], x[2]);
    }
    // Our path that ends nearest VMTK's line end.
    const std::vector<Eigen::Vector3d>& ours =
      (paths[0].back() - points.back()).norm() < (paths[1].back() - points.back()).norm() ? paths[0] : paths[1];
    std::vector<double> s(1, 0.0);
    for (size_t i = 1; i < points.size(); ++i)
    {
      s.push_back(s.back() + (points[i] - points[i - 1]).norm());
    }
    double sum = 0;
    int count = 0;
    for (size_t i = 0; i < points.size(); ++i)
    {
      if (s[i] > 2 * meanRadius && s[i] < s.back() - 2 * meanRadius)
      {
        sum += DistanceToPolyline(points[i], ours);
        ++count;
      }
    }
    const double mean = sum / std::max(count, 1);
    std::printf("VMTK line %d: mean distance %.3f mm = %.1f %% of the mean radius %.2f mm\n", line++, mean,
      100 * mean / meanRadius, meanRadius);
    good = good && count > 10 && mean <= 0.05 * meanRadius;
  }
  FC_CHECK(line == 2);
  FC_CHECK(good);
  return EXIT_SUCCESS;
}
