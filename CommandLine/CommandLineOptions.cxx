#include "CommandLineOptions.h"
#include "Errors.h"
#include "MemoryGuard.h"
#include "TetGenExecutable.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fc {

namespace {

double ParseNumber(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    throw InputError("--" + option + ": '" + text + "' is not a number");
  }
  return value;
}

int ParseInteger(const std::string& option, const std::string& text)
{
  const double value = ParseNumber(option, text);
  if (value != std::floor(value) || std::fabs(value) > 1e9)
  {
    throw InputError("--" + option + ": '" + text + "' is not a whole number");
  }
  return static_cast<int>(value);
}

Eigen::Vector3d ParsePoint(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
  {
    values.push_back(ParseNumber(option, part));
  }
  if (values.size() != 3)
  {
    throw InputError("--" + option + ": '" + text + "' is not a point X,Y,Z (three numbers separated by commas)");
  }
  return Eigen::Vector3d(values[0], values[1], values[2]);
}

std::vector<double> ParseNumberList(const std::string& option, const std::string& text)
{
  std::vector<double> values;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
  {
    values.push_back(ParseNumber(option, part));
  }
  if (values.empty())
  {
    throw InputError("--" + option + ": no value given");
  }
  return values;
}

template <class Enum>
Enum ParseChoice(const std::string& option, const std::string& text, const std::vector<std::pair<std::string, Enum>>& choices)
{
  std::string known;
  for (const auto& choice : choices)
  {
    if (choice.first == text)
    {
      return choice.second;
    }
    known += (known.empty() ? "" : ", ") + choice.first;
  }
  throw InputError("--" + option + ": '" + text + "' is not one of " + known);
}

} // namespace

const char* SharedOptionsHelp()
{
  return R"(Endpoints (file coordinates, millimetres):
  --inlet X,Y,Z            a point on or near the inlet end of the vessel, or inside it within
                           about three radii of that end
  --outlet X,Y,Z           a point on or near an outlet end, or inside the vessel near it
                           (repeat for each outlet)
  --endpoints FILE.mrk.json  a Slicer point list: unselected point = inlet, selected = outlets
                           (all selected: the first is the inlet); LPS or RAS as the file says
  --auto-endpoints         find the vessel ends of a closed surface or labelmap (widest = inlet
                           unless --inlet is given); writes them to endpoints.mrk.json for review
  --cap-ids ID,ID,...      ModelFaceID values of the caps, inlet first (default: the faces shaped
                           like flat caps, widest = inlet; every other face is wall)
  With no endpoints, a surface with open ends uses each rim (widest = inlet).

Labelmap input (NRRD, NIfTI .nii/.nii.gz, MetaImage .mha/.mhd, Slicer .seg.nrrd):
  --segment NAME           the segment of a .seg.nrrd (default: the only one)
  --label N                the label value of the lumen
  --threshold LOW[,HIGH]   lumen = voxels with LOW <= value <= HIGH (grey-level images, level sets)
  The surface is built in the image's physical (LPS) space.

Mesh:
  --cells-across N         cells across the local vessel diameter inside the lumen (default 8)
  --straight-cells-across N  extract only: cells across where the cross-section does not change
                           (default 6; at most --cells-across, which holds at bifurcations, stenoses;
                           4 with --straight-wall-refinement 3 is fewer tetrahedra, less accurate)
  --straight-wall-refinement F  extract only: --wall-refinement there (default 2)
  --min-cells-across N     the input surface is kept when it resolves this many (default 4);
                           the wall of a coarser surface is refined to this many
  --wall-refinement F      cell size at the axis / at the wall, >= 1 (default 1.25)
  --radius-edge-ratio F    TetGen quality bound, > 1.1 (default 1.5)
  --max-edge MM            upper bound on edge lengths, mm (default: none)
  --no-intersection-check  skip the self-intersection check before meshing (~30 ms on a 50k-triangle
                           surface): a crossing surface then fails later and may name no place
  --in-process-tetgen      run TetGen in this process, not in flowcenterline-tetgen beside this program
                           (no measurable gain; a TetGen crash then ends the run with no error message)
  --keep-fine-surface      mesh a surface much finer than the mesh size as it is (slower) instead of
                           decimating it toward the mesh size, within 5 % of the thinnest radius
  --tetgen-refines-wall     leave a wall too coarse to keep (a decimated model's slivers) to TetGen's
                           refinement (slower, more tetrahedra) instead of remeshing it to the
                           --min-cells-across size
  --max-memory SIZE        refuse a run whose mesh would need more (e.g. 8G, 512M; default half the RAM)

Flow (lengths mm, speed mm/s, viscosity Pa*s, density kg/m^3, pressure Pa):
  --viscosity MU           dynamic viscosity (default 0.0035, blood)
  --density RHO            density (default 1060, blood)
  --inlet-speed U          mean inflow speed (default 100 mm/s)
  --profile P              inflow profile: uniform (default) or parabolic
  --navier-stokes          include the convective term at the given inlet speed
  --reynolds RE            Navier-Stokes with U = RE * mu / (rho * inlet diameter)
  --solver S               coupled (default: Schur-complement CG, exact velocity solves) or simple
  --tolerance T            relative residual of the pressure solve (default 1e-6)
  --max-iterations N       outer (Picard/SIMPLE) iteration limit (default 200)
  --max-linear-iterations N  Krylov iterations per pressure solve (default 2000)

Centerline:
  --levels N               isobaric levels (default: about one per half radius of length, see below)
  --level-placement P      arclength (default: a center every quarter of the local radius along each branch) or
                           uniform (the paper's eq. 7, evenly spaced in pressure)
  --center C               projected (default: centroid of the isobar projected across its normal), area
                           (area-weighted centroid) or mean (paper eq. 8, mean of triangle centers)
  --retetrahedralize       march on a Delaunay tetrahedralization of the pressure samples (the paper's variant)
  --min-quality Q          with --retetrahedralize: drop tetrahedra with q = 12/sqrt(2) V / l_rms^3 <= Q (default 0.1)
  --link-factor F          R' = F x local radius: largest step between linked isobar centers (default 2.5)
  --thres1 DEG             thinning: drop a node where the path turns more than DEG degrees (default 75)
  --thres2 F               thinning: drop a node closer than F x local radius to the previous one (default 0.25)
  --spline S               centripetal (default) or uniform Catmull-Rom
  --samples N              spline samples per segment between nodes (default 10)

Output:
  -o, --output PATH        output file (flow) or folder (extract)
  --summary-json           print a one-line JSON summary on standard output
  --quiet                  no progress on standard error

Default number of levels: n = ceil(2 V / (pi r^3)) for lumen volume V and mean
cap radius r, clamped to [10, 2000]: one level per half radius of the length
V / (pi r^2). With arc-length placement this is the first, measuring pass.
)";
}

CommandLineOptions ParseCommandLine(int argc, char** argv, int first, const std::vector<std::string>& extraKeys)
{
  CommandLineOptions options;
  PipelineParameters& p = options.Pipeline;
  bool haveInlet = false;
  bool inProcessTetGen = false;
  std::vector<Eigen::Vector3d> outlets;
  for (int i = first; i < argc; ++i)
  {
    std::string argument = argv[i];
    if (argument.size() < 2 || argument[0] != '-')
    {
      options.Positional.push_back(argument);
      continue;
    }
    const std::string key = argument == "-o" ? "output" : argument.substr(argument.rfind('-', 1) == 1 ? 2 : 1);
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw InputError(argument + " needs a value");
      }
      return argv[++i];
    };
    if (key == "inlet")
    {
      if (haveInlet)
      {
        throw InputError("--inlet: give exactly one inlet");
      }
      p.Endpoints.insert(p.Endpoints.begin(), ParsePoint(key, value()));
      haveInlet = true;
    }
    else if (key == "outlet") outlets.push_back(ParsePoint(key, value()));
    else if (key == "endpoints") options.EndpointsFile = value();
    else if (key == "auto-endpoints") options.AutoEndpoints = true;
    else if (key == "segment")
    {
      options.SegmentName = value();
      if (options.SegmentName.empty())
      {
        throw InputError("--segment: give the segment's name");
      }
    }
    else if (key == "label") options.Label = ParseInteger(key, value());
    else if (key == "threshold")
    {
      const std::vector<double> range = ParseNumberList(key, value());
      if (range.size() > 2 || (range.size() == 2 && range[1] < range[0]))
      {
        throw InputError("--threshold: give LOW or LOW,HIGH with LOW <= HIGH");
      }
      options.Threshold = std::make_pair(range[0], range.size() == 2 ? range[1] : HUGE_VAL);
    }
    else if (key == "cap-ids")
    {
      for (double id : ParseNumberList(key, value()))
      {
        if (id != std::floor(id) || std::fabs(id) > 1e9)
        {
          throw InputError("--cap-ids: " + std::to_string(id) + " is not a whole number");
        }
        options.CapIds.push_back(static_cast<int>(id));
      }
    }
    else if (key == "output") options.Output = value();
    else if (key == "summary-json") options.SummaryJson = true;
    else if (key == "quiet") options.Quiet = true;
    else if (key == "cells-across") p.Mesh.CellsAcrossDiameter = ParseNumber(key, value());
    else if (key == "straight-cells-across") p.Mesh.StraightCellsAcrossDiameter = ParseNumber(key, value());
    else if (key == "straight-wall-refinement") p.Mesh.StraightWallRefinement = ParseNumber(key, value());
    else if (key == "min-cells-across") p.Mesh.MinimumCellsAcrossDiameter = ParseNumber(key, value());
    else if (key == "wall-refinement") p.Mesh.WallRefinement = ParseNumber(key, value());
    else if (key == "radius-edge-ratio") p.Mesh.RadiusEdgeRatio = ParseNumber(key, value());
    else if (key == "max-edge") p.Mesh.MaxEdgeLength = ParseNumber(key, value());
    else if (key == "no-intersection-check") p.Mesh.CheckSelfIntersections = false;
    else if (key == "keep-fine-surface") p.Mesh.CoarsenFineSurface = false;
    else if (key == "tetgen-refines-wall") p.Mesh.RemeshCoarseWall = false;
    else if (key == "in-process-tetgen") inProcessTetGen = true;
    else if (key == "max-memory") MemoryGuard::SetLimitBytes(MemoryGuard::ParseSize("--max-memory", value()));
    else if (key == "viscosity") p.Flow.Viscosity = ParseNumber(key, value());
    else if (key == "density") p.Flow.Density = ParseNumber(key, value());
    else if (key == "inlet-speed") p.Flow.InletSpeed = ParseNumber(key, value());
    else if (key == "profile")
      p.Flow.Profile = ParseChoice<FlowParameters::InletProfile>(key, value(),
        { { "uniform", FlowParameters::InletProfile::Uniform }, { "parabolic", FlowParameters::InletProfile::Parabolic } });
    else if (key == "navier-stokes") p.Flow.FlowModel = FlowParameters::Model::NavierStokes;
    else if (key == "reynolds") p.Flow.Reynolds = ParseNumber(key, value());
    else if (key == "solver")
      p.Flow.LinearScheme = ParseChoice<FlowParameters::Solver>(key, value(),
        { { "coupled", FlowParameters::Solver::Coupled }, { "simple", FlowParameters::Solver::Simple } });
    else if (key == "tolerance") p.Flow.LinearTolerance = ParseNumber(key, value());
    else if (key == "max-iterations") p.Flow.MaxIterations = ParseInteger(key, value());
    else if (key == "max-linear-iterations") p.Flow.MaxLinearIterations = ParseInteger(key, value());
    else if (key == "levels") p.Centerline.NumberOfLevels = ParseInteger(key, value());
    else if (key == "level-placement")
      p.Centerline.Placement = ParseChoice<LevelPlacement>(key, value(),
        { { "arclength", LevelPlacement::ArcLength }, { "uniform", LevelPlacement::Uniform } });
    else if (key == "center")
      p.Centerline.Tree.Center = ParseChoice<IsobarCenter>(key, value(),
        { { "projected", IsobarCenter::ProjectedCentroid }, { "area", IsobarCenter::AreaCentroid },
          { "mean", IsobarCenter::MeanTriangleCenter } });
    else if (key == "retetrahedralize") p.Centerline.RetetrahedralizeSamples = true;
    else if (key == "min-quality") p.Centerline.MinimumTetrahedronQuality = ParseNumber(key, value());
    else if (key == "link-factor") p.Centerline.Tree.LinkRadiusFactor = ParseNumber(key, value());
    else if (key == "thres1") p.Centerline.Tree.ThinningAngleDegrees = ParseNumber(key, value());
    else if (key == "thres2") p.Centerline.Tree.ThinningDistanceFactor = ParseNumber(key, value());
    else if (key == "spline")
      p.Centerline.Spline.Variant = ParseChoice<CatmullRomVariant>(key, value(),
        { { "centripetal", CatmullRomVariant::Centripetal }, { "uniform", CatmullRomVariant::Uniform } });
    else if (key == "samples") p.Centerline.Spline.Samples = ParseNumber(key, value());
    else if (std::find(extraKeys.begin(), extraKeys.end(), key) != extraKeys.end()) options.Extra[key] = value();
    else throw InputError("unknown option " + argument + " (see --help)");
  }
  p.Endpoints.insert(p.Endpoints.end(), outlets.begin(), outlets.end());
  options.InletGiven = haveInlet;
  // TetGen in its own process, so that a TetGen crash is an error (exit 3).
  if (!inProcessTetGen)
  {
    p.Mesh.TetGenExecutable = FindTetGenExecutableBeside(argc > 0 ? argv[0] : "");
    if (p.Mesh.TetGenExecutable.empty())
    {
      options.TetGenNote = TetGenExecutableName() + " was not found beside this program: TetGen runs in this "
                                                  "process, where a TetGen crash would end the run";
    }
  }
  if (!outlets.empty() && !haveInlet)
  {
    throw InputError("outlets given without --inlet");
  }
  if (!options.EndpointsFile.empty() && !p.Endpoints.empty())
  {
    throw InputError("--endpoints: give the endpoints either in a file or with --inlet/--outlet, not both");
  }
  if (options.Label && options.Threshold)
  {
    throw InputError("--label and --threshold: give one of them");
  }
  if (!options.Positional.empty())
  {
    options.Input = options.Positional.front();
  }
  return options;
}

} // namespace fc
