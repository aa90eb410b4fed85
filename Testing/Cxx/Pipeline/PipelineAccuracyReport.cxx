// Accuracy figures of the whole pipeline, for the acceptance and the
// paper's Tables 1-2: not a test (it asserts nothing), a command to measure
// the effect of each knob. One flow solve per geometry, then one centerline
// extraction per variant.
//   PipelineAccuracyReport aorta [dump] [subdivide=N] [linear] [keep-fine-surface] [extract-mesh] [variant label...]
//                                         VMTK reference vs our paths; the surface
//                                         Loop-subdivided (or linearly: flat
//                                         patches) N times first, meshed as
//                                         given or coarsened (the default), on the
//                                         mesh of `flow` or (extract-mesh) of `extract`
//   PipelineAccuracyReport tables         paper's Tables 1-2 through the pipeline
#include "CenterlineExtraction.h"
#include "Errors.h"
#include "FlowCenterlinePipeline.h"
#include "PipelineAccuracy.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <vtkSubdivisionFilter.h>
#include <vtkLinearSubdivisionFilter.h>
#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>

#include <cstdlib>
#include <cstring>
#include <functional>

namespace {

struct Variant {
  std::string Label;
  std::function<void(fc::CenterlineParameters&)> Apply;
};

void ReportAortaVariant(const fc::PipelineResult& run, const fctest::ReferenceCenterline& reference,
  const Variant& variant, bool dump)
{
  fc::CenterlineParameters parameters;
  variant.Apply(parameters);
  fc::CenterlineExtractionDetails details;
  try
  {
    details = fc::ExtractCenterlineDetails(run.Mesh, run.Flow.Pressure, parameters);
  }
  catch (const std::exception& e)
  {
    std::printf("%-40s failed: %s\n", variant.Label.c_str(), e.what());
    return;
  }
  const fc::CenterlineResult& result = details.Centerline;
  const double margin = 2 * reference.MeanRadius;
  std::printf("%-40s", variant.Label.c_str());
  double sum = 0;
  for (const fctest::Polyline& line : reference.Lines)
  {
    const fctest::Polyline path = fctest::NearestPath(result, line);
    const fctest::PathComparison c = fctest::ComparePath(line, path, margin);
    sum += c.MeanDistance;
    std::printf(" mean %.3f max %.2f cov %.1f%% |", c.MeanDistance, c.MaxDistance, 100 * c.Coverage);
  }
  const auto outside = fc::FindPointsOutsideLumen(result, run.Mesh);
  std::printf(" avg %.3f mm = %.1f%% R; %zu levels, %zu nodes, %d splits, %zu outside\n",
    sum / reference.Lines.size(), 100 * sum / reference.Lines.size() / reference.MeanRadius,
    details.Isobars.Levels.size(), details.Tree.Nodes.size(), fctest::CountSplits(result), outside.size());
  if (!dump) return;
  // Tree nodes along each branch: distance to the nearest reference line and
  // the piece's shape (area vs pi r^2 of the neighbours).
  for (const fc::TreeBranch& branch : fc::SplitIntoBranches(details.Tree))
  {
    std::printf("branch (parent %d):\n", branch.Parent);
    for (int n : branch.Nodes)
    {
      const fc::CenterlineTreeNode& node = details.Tree.Nodes[n];
      double d = 1e9;
      for (const fctest::Polyline& line : reference.Lines) d = std::min(d, fctest::Project(node.Position, line).Distance);
      std::printf("  node %4d piece %5d p %9.4g r %5.2f  (%.2f %.2f %.2f)  dist %.3f\n", n, node.Piece, node.Pressure,
        node.Radius, node.Position.x(), node.Position.y(), node.Position.z(), d);
    }
  }
  std::printf("pieces of every level:\n");
  for (size_t p = 0; p < details.Isobars.Pieces.size(); ++p)
  {
    const fc::IsobarPiece& piece = details.Isobars.Pieces[p];
    double d = 1e9;
    for (const fctest::Polyline& line : reference.Lines) d = std::min(d, fctest::Project(piece.AreaCentroid, line).Distance);
    std::printf("  piece %4zu level %3d p %8.4g r %5.2f tris %5d closed %d xs %d flat %.2f (%.2f %.2f %.2f) dist %.3f\n", p, piece.Level,
      piece.Pressure, piece.EquivalentRadius, piece.NumberOfTriangles, piece.Closed, piece.CrossSection, piece.Flatness, piece.AreaCentroid.x(),
      piece.AreaCentroid.y(), piece.AreaCentroid.z(), d);
  }
  for (const fctest::Polyline& line : reference.Lines)
  {
    const fctest::Polyline path = fctest::NearestPath(result, line);
    const std::vector<double> s = fctest::ArcLengths(line);
    std::printf("reference line profile (arc length: distance):");
    for (size_t i = 0; i < line.size(); i += 4) std::printf(" %.0f:%.2f", s[i], fctest::Project(line[i], path).Distance);
    std::printf("\n");
  }
}

int Aorta(bool dump, const std::vector<std::string>& only, int subdivisions, bool linear, bool keepFineSurface,
  bool extractMesh)
{
  const std::string surfacePath = fctest::SharedDataFile("vmtk/aorta-surface.vtp");
  const std::string referencePath = fctest::SharedDataFile("vmtk/aorta-centerline.vtp");
  FC_REQUIRE_SHARED_DATA(surfacePath);
  FC_REQUIRE_SHARED_DATA(referencePath);
  const fctest::ReferenceCenterline reference = fctest::ReadReferenceCenterline(referencePath);
  fc::PipelineParameters parameters;
  parameters.Endpoints = { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
  parameters.Mesh.CoarsenFineSurface = !keepFineSurface;
  vtkSmartPointer<vtkPolyData> surface = fc::ReadSurface(surfacePath);
  if (subdivisions > 0)
  {
    vtkSmartPointer<vtkSubdivisionFilter> subdivide;
    if (linear) subdivide = vtkSmartPointer<vtkLinearSubdivisionFilter>::New();
    else subdivide = vtkSmartPointer<vtkLoopSubdivisionFilter>::New();
    subdivide->SetInputData(surface);
    subdivide->SetNumberOfSubdivisions(subdivisions);
    subdivide->Update();
    surface = fc::PrepareSurface(subdivide->GetOutput(), "subdivided aorta");
    std::printf("aorta %s-subdivided %d times: %lld triangles%s\n", linear ? "linearly" : "Loop", subdivisions,
      (long long)surface->GetNumberOfPolys(), keepFineSurface ? ", meshed as given" : "");
  }
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult run = extractMesh ? pipeline.Run(surface, parameters) : pipeline.RunFlow(surface, parameters);
  std::printf("aorta: %d tets; reference mean radius %.3f mm (5 %% = %.3f mm)\n", run.Mesh.NumberOfTetrahedra(),
    reference.MeanRadius, 0.05 * reference.MeanRadius);
  std::vector<Variant> variants = {
    { "defaults", [](fc::CenterlineParameters&) {} },
    { "round-1 defaults", [](fc::CenterlineParameters& p) { p.Tree.IgnoreNonCrossSections = false; p.Tree.JunctionBackoffFactor = 0; p.Tree.JunctionMergeFactor = 0; p.Tree.SmoothingIterations = 0; p.ArcLengthStepFactor = 0.5; } },
    { "no smoothing", [](fc::CenterlineParameters& p) { p.Tree.SmoothingIterations = 0; } },
    { "smoothing 2", [](fc::CenterlineParameters& p) { p.Tree.SmoothingIterations = 2; } },
    { "step 0.5", [](fc::CenterlineParameters& p) { p.ArcLengthStepFactor = 0.5; } },
    { "keep non-cross-sections", [](fc::CenterlineParameters& p) { p.Tree.IgnoreNonCrossSections = false; } },
    { "backoff 0", [](fc::CenterlineParameters& p) { p.Tree.JunctionBackoffFactor = 0; } },
    { "backoff 1", [](fc::CenterlineParameters& p) { p.Tree.JunctionBackoffFactor = 1; } },
    { "backoff 1.6", [](fc::CenterlineParameters& p) { p.Tree.JunctionBackoffFactor = 1.6; } },
    { "backoff 2", [](fc::CenterlineParameters& p) { p.Tree.JunctionBackoffFactor = 2; } },
    { "uniform levels", [](fc::CenterlineParameters& p) { p.Placement = fc::LevelPlacement::Uniform; } },
    { "no thinning", [](fc::CenterlineParameters& p) { p.Tree.ThinningAngleDegrees = 180; p.Tree.ThinningDistanceFactor = 0; } },
    { "uniform levels, no thinning", [](fc::CenterlineParameters& p) { p.Placement = fc::LevelPlacement::Uniform; p.Tree.ThinningAngleDegrees = 180; p.Tree.ThinningDistanceFactor = 0; } },
    { "Thres1 180", [](fc::CenterlineParameters& p) { p.Tree.ThinningAngleDegrees = 180; } },
    { "Thres2 0", [](fc::CenterlineParameters& p) { p.Tree.ThinningDistanceFactor = 0; } },
    { "step 1", [](fc::CenterlineParameters& p) { p.ArcLengthStepFactor = 1; } },
    { "mean of triangles", [](fc::CenterlineParameters& p) { p.Tree.Center = fc::IsobarCenter::MeanTriangleCenter; } },
    { "uniform spline", [](fc::CenterlineParameters& p) { p.Spline.Variant = fc::CatmullRomVariant::Uniform; } },
    { "connectivity link", [](fc::CenterlineParameters& p) { p.Tree.Link = fc::TreeLinkRule::Connectivity; } },
    { "uniform 100 levels", [](fc::CenterlineParameters& p) { p.Placement = fc::LevelPlacement::Uniform; p.NumberOfLevels = 100; } },
    { "uniform 400 levels", [](fc::CenterlineParameters& p) { p.Placement = fc::LevelPlacement::Uniform; p.NumberOfLevels = 400; } },
  };
  for (const Variant& v : variants)
  {
    if (!only.empty() && std::find(only.begin(), only.end(), v.Label) == only.end()) continue;
    ReportAortaVariant(run, reference, v, dump);
  }
  return EXIT_SUCCESS;
}

// Tree nodes of the half torus at n first-pass levels, arc-length placement,
// with each node's distance to the analytic centerline.
int TorusNodes(int n)
{
  const fc::Phantom torus = fc::MakeTorusTube(1.0, 4.0, M_PI, 24);
  fc::PipelineParameters parameters;
  parameters.Endpoints = torus.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = 6;
  parameters.Mesh.MinimumCellsAcrossDiameter = 2;
  parameters.Mesh.CheckSelfIntersections = false;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult flow = pipeline.RunFlow(torus.ClosedSurface, parameters);
  fc::CenterlineParameters p;
  p.NumberOfLevels = n;
  const fc::CenterlineExtractionDetails details = fc::ExtractCenterlineDetails(flow.Mesh, flow.Flow.Pressure, p);
  for (const fc::TreeBranch& branch : fc::SplitIntoBranches(details.Tree))
  {
    for (int k : branch.Nodes)
    {
      const fc::CenterlineTreeNode& node = details.Tree.Nodes[k];
      std::printf("node %3d piece %4d p %9.4g r %.3f (%.3f %.3f %.3f) error %.4f\n", k, node.Piece, node.Pressure,
        node.Radius, node.Position.x(), node.Position.y(), node.Position.z(), torus.DistanceToTrueCenterline(node.Position));
    }
  }
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const std::string mode = argc > 1 ? argv[1] : "aorta";
    bool dump = false, keepFineSurface = false, linear = false, extractMesh = false;
    int subdivisions = 0;
    std::vector<std::string> only;
    for (int i = 2; i < argc; ++i)
    {
      if (!std::strcmp(argv[i], "dump")) dump = true;
      else if (!std::strcmp(argv[i], "keep-fine-surface")) keepFineSurface = true;
      else if (!std::strcmp(argv[i], "linear")) linear = true;
      else if (!std::strcmp(argv[i], "extract-mesh")) extractMesh = true;
      else if (!std::strncmp(argv[i], "subdivide=", 10)) subdivisions = std::atoi(argv[i] + 10);
      else only.push_back(argv[i]);
    }
    if (mode == "aorta") return Aorta(dump, only, subdivisions, linear, keepFineSurface, extractMesh);
    if (mode == "torus") return TorusNodes(only.empty() ? 0 : std::stoi(only[0]));
    std::fprintf(stderr, "usage: %s aorta [dump] [subdivide=N] [linear] [keep-fine-surface] [extract-mesh] [variant label...] | tables\n", argv[0]);
    return EXIT_FAILURE;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "error: %s\n", e.what());
    return EXIT_FAILURE;
  }
}
