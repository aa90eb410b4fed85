// Issue 3 acceptance on branching and curved phantoms through the whole
// pipeline (TetGen mesh, Stokes flow, isobars, tree, splines): helix, 70 %
// stenosis, Y bifurcation, trifurcation with unequal radii. As many paths as
// outlets, one branch node per split, every point inside the lumen, mean
// error <= 1 % of R away from the junctions. And a stenosis meshed on its
// own caps, where levels even in pressure alone would not reach the outlet.
#include "BranchingPhantoms.h"
#include "CenterlineExtraction.h"
#include "FlowSolver.h"
#include "LumenMesher.h"
#include "NamedPhantoms.h"
#include "PhantomModifiers.h"
#include "PipelineAccuracy.h"
#include "TestingMacros.h"
#include "TubePhantoms.h"

#include <cstring>

namespace {

constexpr double CellsAcross = 6;
// Points around the circumference: the mesher keeps the phantom surface as
// it is, so this sets the mesh size (and the test time).
constexpr int Resolution = 24;

int Helix()
{
  const fc::Phantom helix = fc::MakeHelixTube(1.0, 4.0, 8.0, 1.0, Resolution);
  FC_CHECK(fctest::CheckBranchingResult("helix", fctest::RunPhantom(helix, CellsAcross), helix, 0, {}, 0, 0.01));
  return EXIT_SUCCESS;
}

int Stenosis()
{
  const fc::Phantom stenosis = fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, Resolution);
  FC_CHECK(fctest::CheckBranchingResult("70 % stenosis", fctest::RunPhantom(stenosis, CellsAcross), stenosis, 0, {}, 0, 0.01));
  return EXIT_SUCCESS;
}

int Bifurcation()
{
  const fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  const std::vector<Eigen::Vector3d> junctions{ { 0, 0, 6.0 } };
  FC_CHECK(fctest::CheckBranchingResult("Y bifurcation", fctest::RunPhantom(y, CellsAcross), y, 1, junctions, 2.0, 0.01));
  return EXIT_SUCCESS;
}

int Trifurcation()
{
  const fc::Phantom tri = fc::MakeTrifurcation(1.0, { 0.8, 0.6, 0.5 }, 6.0, 6.0, Resolution);
  const std::vector<Eigen::Vector3d> junctions{ { 0, 0, 6.0 } };
  FC_CHECK(fctest::CheckBranchingResult("trifurcation", fctest::RunPhantom(tri, CellsAcross), tri, 1, junctions, 2.0, 0.01));
  return EXIT_SUCCESS;
}

// A rough wall, sigma = 5 % of R: mean error <= 3 % of R.
int NoisyHelix()
{
  fc::Phantom helix = fc::MakeHelixTube(1.0, 4.0, 8.0, 1.0, Resolution);
  fc::AddSurfaceNoise(helix, 0.05 * helix.NominalRadius, 7);
  FC_CHECK(fctest::CheckBranchingResult("helix, noise 5 % R", fctest::RunPhantom(helix, CellsAcross), helix, 0, {}, 0, 0.03));
  return EXIT_SUCCESS;
}

int NoisyBifurcation()
{
  fc::Phantom y = fc::MakeYBifurcation(1.0, 0.8, M_PI / 3, 6.0, 6.0, Resolution);
  fc::AddSurfaceNoise(y, 0.05 * y.NominalRadius, 11);
  const std::vector<Eigen::Vector3d> junctions{ { 0, 0, 6.0 } };
  FC_CHECK(fctest::CheckBranchingResult("Y bifurcation, noise 5 % R", fctest::RunPhantom(y, CellsAcross), y, 1, junctions, 2.0, 0.03));
  return EXIT_SUCCESS;
}

int NoisyStenosis()
{
  fc::Phantom stenosis = fc::MakeStenosisTube(1.0, 12.0, 0.7, 4.0, Resolution);
  fc::AddSurfaceNoise(stenosis, 0.05 * stenosis.NominalRadius, 5);
  FC_CHECK(fctest::CheckBranchingResult("70 % stenosis, noise 5 % R", fctest::RunPhantom(stenosis, CellsAcross), stenosis, 0, {}, 0, 0.03));
  return EXIT_SUCCESS;
}

// The command line's stenosis phantom (R 2 mm, 30 mm long) meshed on its own
// flat caps: levels even in pressure crowd into the throat and leave the wide
// part upstream with gaps wider than R', so the measuring pass adds levels
// even in lumen volume and still reaches the outlet.
int StenosisOnCaps()
{
  const fc::Phantom stenosis = fc::MakeNamedPhantom("stenosis");
  fc::PipelineResult run;
  run.Capped = stenosis.Capped;
  fc::MeshParameters mesh;
  mesh.CheckSelfIntersections = false;
  run.Mesh = fc::MeshLumen(stenosis.Capped, mesh);
  run.Flow = fc::SolveFlow(run.Mesh, fc::FlowParameters());
  run.Centerline = fc::ExtractCenterline(run.Mesh, run.Flow.Pressure, fc::CenterlineParameters());
  FC_CHECK(fctest::CheckBranchingResult("70 % stenosis on its caps", run, stenosis, 0, {}, 0, 0.01));
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char* argv[])
{
  const char* which = argc > 1 ? argv[1] : "all";
  return fctest::RunReportingExceptions([&] {
    int status = EXIT_SUCCESS;
    auto run = [&](const char* name, int (*test)()) {
      if (std::strcmp(which, "all") && std::strcmp(which, name)) return;
      if (test() != EXIT_SUCCESS) status = EXIT_FAILURE;
    };
    run("helix", Helix);
    run("stenosis", Stenosis);
    run("bifurcation", Bifurcation);
    run("trifurcation", Trifurcation);
    run("noisy-helix", NoisyHelix);
    run("noisy-bifurcation", NoisyBifurcation);
    run("noisy-stenosis", NoisyStenosis);
    run("stenosis-on-caps", StenosisOnCaps);
    return status;
  });
}
