// flowcenterline-benchmark [--aorta SURFACE] [--pipes N1,N2,...] [--solver coupled|simple]
//                          [--no-centerline] [--verbose] [--repeat K] [--output-folder DIR]
// flowcenterline-benchmark --peer PROGRAM [--cases A,B,...] [--runs N] [--peer-timeout S]
//                          [--flowcenterline PROGRAM] [--extract-options "..."]
//
// With --peer: the whole `flowcenterline extract` process against a peer
// centerline program taking the same arguments, on the shapes of
// BenchmarkShapes (PeerComparison.h); nothing else runs.
//
// Per stage (read, boundary cut, TetGen, flow, centerline, write): wall time
// and peak resident memory, the peak reset between stages (write "5" to
// /proc/self/clear_refs, read VmHWM from /proc/self/status). Runs the VMTK
// aorta (when the shared data is there) and generated straight pipes of about
// the requested numbers of tetrahedra, then fits cost ~ N^k over the pipes.
#include "AtomicFile.h"
#include "BenchmarkShapes.h"
#include "PeerComparison.h"
#include "BoundaryCutter.h"
#include "CenterlineExtraction.h"
#include "CenterlinePolyData.h"
#include "Errors.h"
#include "FlowFieldWriter.h"
#include "FlowSolver.h"
#include "FlowCenterlinePipeline.h"
#include "LabelmapPhantoms.h"
#include "LabelmapSurface.h"
#include "LumenMesher.h"
#include "NamedPhantoms.h"
#include "SurfaceReader.h"
#include "TetGenExecutable.h"
#include "VesselInput.h"
#include "TubePhantoms.h"

#include <vtkLoopSubdivisionFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <sys/resource.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Peak resident set size since the last reset, in bytes (0 when unknown).
long long PeakResidentBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      return std::atoll(line.c_str() + 6) * 1024LL;
    }
  }
  return 0;
}

long long CurrentResidentBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmRSS:") == 0)
    {
      return std::atoll(line.c_str() + 6) * 1024LL;
    }
  }
  return 0;
}

// User + system CPU seconds of the whole process (all threads): under a
// shared, loaded machine this is the steadier figure; wall time is what a
// user waits.
double ProcessCpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

void ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

// Gives the heap the previous case freed back to the system, so that a case's
// memory figures do not include what an earlier, larger case left mapped.
void ReleaseFreedMemory()
{
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

struct StageFigure {
  std::string Name;
  double Seconds = 0;
  double CpuSeconds = 0;
  long long PeakBytes = 0;  // VmHWM during the stage
  long long StartBytes = 0; // VmRSS at its start
};

struct CaseFigures {
  std::string Name;
  int Tetrahedra = 0;
  int Points = 0;
  int LinearIterations = 0;
  std::vector<StageFigure> Stages;
  std::vector<double> FlowSplit; // wall s: assembly, factorisation, iterations
  double MeshPreparation = -1;   // wall s of the TetGen stage before TetGen runs
  double FlowSeconds(bool cpu = false) const
  {
    double s = 0;
    for (const auto& stage : this->Stages)
    {
      if (stage.Name == "boundary cut" || stage.Name == "TetGen" || stage.Name == "flow")
      {
        s += cpu ? stage.CpuSeconds : stage.Seconds;
      }
    }
    return s;
  }
  long long Peak() const
  {
    long long peak = 0;
    for (const auto& stage : this->Stages)
    {
      peak = std::max(peak, stage.PeakBytes);
    }
    return peak;
  }
};

template <class Work>
void Measure(CaseFigures& figures, const std::string& name, Work&& work)
{
  ResetPeak();
  StageFigure stage;
  stage.Name = name;
  stage.StartBytes = CurrentResidentBytes();
  const double cpuStart = ProcessCpuSeconds();
  const auto start = std::chrono::steady_clock::now();
  work();
  stage.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stage.CpuSeconds = ProcessCpuSeconds() - cpuStart;
  stage.PeakBytes = PeakResidentBytes();
  figures.Stages.push_back(stage);
}

struct Options {
  std::string Aorta = "";
  std::vector<double> PipeTetrahedra = { 1e4, 1e5, 1e6 };
  std::vector<std::string> Phantoms = fc::PhantomNames();
  std::vector<double> AortaSubdivisions = { 1, 2 };
  bool TreeLabelmap = true;
  fc::FlowParameters Flow;
  fc::MeshParameters Mesh;
  bool Centerline = true;
  bool Verbose = false;
  std::string OutputFolder = "";
  std::string Peer = "";
  fcbench::PeerOptions PeerRun;
  std::vector<std::string> Cases = fcbench::BenchmarkShapeNames();
  // --compare-tetgen-helper: the mesh again through flowcenterline-tetgen.
  std::string TetGenHelper;
};

void Print(const CaseFigures& figures)
{
  std::printf("\n%s: %d tetrahedra, %d points, %d linear iterations\n", figures.Name.c_str(), figures.Tetrahedra,
    figures.Points, figures.LinearIterations);
  std::printf("  %-14s %9s %9s %12s %12s\n", "stage", "wall s", "cpu s", "peak MB", "start MB");
  for (const auto& stage : figures.Stages)
  {
    std::printf("  %-14s %9.3f %9.3f %12.1f %12.1f\n", stage.Name.c_str(), stage.Seconds, stage.CpuSeconds,
      stage.PeakBytes / 1048576.0,
      stage.StartBytes / 1048576.0);
  }
  if (figures.MeshPreparation >= 0 && !figures.Stages.empty())
  {
    for (const auto& stage : figures.Stages)
    {
      if (stage.Name == "TetGen")
      {
        std::printf("  TetGen = size field + self-intersection check %.3f s + TetGen %.3f s (wall)\n",
          figures.MeshPreparation, stage.Seconds - figures.MeshPreparation);
      }
    }
  }
  if (figures.FlowSplit.size() == 3)
  {
    std::printf("  flow = assembly %.3f s + factorisation %.3f s + iterations %.3f s (wall)\n", figures.FlowSplit[0],
      figures.FlowSplit[1], figures.FlowSplit[2]);
  }
  if (figures.FlowSeconds() > 0)
  {
    std::printf("  boundary cut + TetGen + flow (the `flow` command less read/write): %.3f s wall, %.3f s cpu\n",
      figures.FlowSeconds(), figures.FlowSeconds(true));
  }
  if (figures.Tetrahedra > 0)
  {
    std::printf("  peak %.1f MB = %.0f bytes per tetrahedron\n", figures.Peak() / 1048576.0,
      double(figures.Peak()) / figures.Tetrahedra);
  }
  std::fflush(stdout);
}

// Runs the stages after the capped surface exists.
void RunFromCapped(CaseFigures& figures, const fc::CappedSurface& capped, const fc::MeshParameters& meshParameters,
  const Options& options)
{
  fc::TetMesh mesh;
  // MeshLumen reports the TetGen switches just before TetGen's run: split
  // the stage there into preparation (size field, self-intersection check)
  // and TetGen itself.
  double preparation = -1;
  const auto meshStart = std::chrono::steady_clock::now();
  const fc::Progress meshProgress([&](const std::string&, double, const std::string& detail) {
    if (preparation < 0 && detail.compare(0, 6, "TetGen") == 0)
    {
      preparation = std::chrono::duration<double>(std::chrono::steady_clock::now() - meshStart).count();
    }
  });
  Measure(figures, "TetGen", [&] { mesh = fc::MeshLumen(capped, meshParameters, meshProgress); });
  figures.MeshPreparation = preparation;
  if (!options.TetGenHelper.empty())
  {
    // The same mesh with TetGen in its own process (the tool's default), as a
    // peer of the in-process run above; not part of the flow total.
    fc::MeshParameters helper = meshParameters;
    helper.TetGenExecutable = options.TetGenHelper;
    Measure(figures, "TetGen helper", [&] { fc::MeshLumen(capped, helper); });
  }
  figures.Tetrahedra = mesh.NumberOfTetrahedra();
  figures.Points = mesh.NumberOfPoints();
  fc::FlowField flow;
  // The solver reports "factoring" after assembly and its first iteration
  // after the factorisations: split the flow stage there.
  using Clock = std::chrono::steady_clock;
  const Clock::time_point never = Clock::time_point::min();
  Clock::time_point factoring = never, iterating = never;
  const Clock::time_point flowStart = Clock::now();
  const fc::Progress progress([&](const std::string&, double, const std::string& detail) {
    if (factoring == never && detail == "factoring")
    {
      factoring = Clock::now();
    }
    if (iterating == never && detail.find("iteration") != std::string::npos)
    {
      iterating = Clock::now();
    }
    if (options.Verbose && detail.compare(0, 9, "iteration") != 0)
    {
      std::printf("    %.3f s  %s  (resident %.1f MB, peak %.1f MB)\n",
        std::chrono::duration<double>(Clock::now() - flowStart).count(), detail.c_str(),
        CurrentResidentBytes() / 1048576.0, PeakResidentBytes() / 1048576.0);
    }
  });
  Measure(figures, "flow", [&] { flow = fc::SolveFlow(mesh, options.Flow, progress); });
  if (factoring != never && iterating != never)
  {
    const Clock::time_point flowEnd = flowStart + std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(figures.Stages.back().Seconds));
    auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    figures.FlowSplit = { seconds(flowStart, factoring), seconds(factoring, iterating), seconds(iterating, flowEnd) };
  }
  figures.LinearIterations = flow.LinearIterations;
  fc::CenterlineResult centerline;
  bool haveCenterline = false;
  if (options.Centerline)
  {
    try
    {
      Measure(figures, "centerline", [&] {
        centerline = fc::ExtractCenterline(mesh, flow.Pressure, fc::CenterlineParameters());
      });
      haveCenterline = true;
    }
    catch (const std::exception& error)
    {
      std::printf("  (centerline failed: %s)\n", error.what());
    }
  }
  if (!options.OutputFolder.empty())
  {
    Measure(figures, "write", [&] {
      const std::string stem = options.OutputFolder + "/" + figures.Name;
      fc::WriteFlowField(stem + "-flow.vtu", mesh, flow);
      if (haveCenterline)
      {
        fc::WriteCenterlinePolyData(centerline, stem + "-centerline.vtp");
      }
    });
  }
}

std::vector<double> ParseList(const std::string& text)
{
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(std::atof(item.c_str()));
  }
  return values;
}

} // namespace

// The surface points at the aorta's three ends, inlet first.
std::vector<Eigen::Vector3d> AortaEndpoints()
{
  return { { 221.48, 181.08, 22.50 }, { 235.55, 98.44, 30.27 }, { 209.18, 100.82, 33.00 } };
}

// The whole job as `flowcenterline extract` runs it (fc::FlowCenterlinePipeline,
// its coarsening of fine surfaces included) on a surface ready for it.
void RunWholePipeline(CaseFigures& figures, vtkPolyData* surface, const std::vector<Eigen::Vector3d>& endpoints,
  const Options& options)
{
  fc::PipelineParameters parameters;
  parameters.Endpoints = endpoints;
  parameters.Mesh = options.Mesh;
  parameters.Flow = options.Flow;
  fc::FlowCenterlinePipeline pipeline;
  fc::PipelineResult result;
  Measure(figures, "pipeline", [&] { result = pipeline.Run(surface, parameters); });
  figures.Tetrahedra = result.Mesh.NumberOfTetrahedra();
  figures.Points = result.Mesh.NumberOfPoints();
  figures.LinearIterations = result.Flow.LinearIterations;
  Print(figures);
  std::printf("  pipeline stages, wall s:");
  for (const auto& [stage, seconds] : result.StageSeconds)
  {
    std::printf(" %s %.3f", stage.c_str(), seconds);
  }
  std::printf("\n  input %lld triangles, meshed surface %lld; %zu branches\n", (long long)surface->GetNumberOfPolys(),
    (long long)result.Capped.Surface->GetNumberOfPolys(), result.Centerline.Branches.size());
}

int main(int argc, char** argv)
{
  if (argc > 1 && std::string(argv[1]) == "--measure-child")
  {
    return fcbench::MeasureChildMain(argc, argv, 2);
  }
  Options options;
#ifdef FLOWCENTERLINE_PROGRAM
  options.PeerRun.Ours = FLOWCENTERLINE_PROGRAM;
#endif
  options.PeerRun.Self = std::filesystem::absolute(argv[0]).string();
  const char* data = std::getenv("FLOWCENTERLINE_SHARED_DATA");
  options.Aorta = std::string(data ? data : "/work/shared/data") + "/vmtk/aorta-surface.vtp";
  options.OutputFolder = "/tmp/flowcenterline-benchmark";
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--aorta" && hasValue)
    {
      options.Aorta = argv[++i];
    }
    else if (arg == "--no-aorta")
    {
      options.Aorta.clear();
    }
    else if (arg == "--pipes" && hasValue)
    {
      options.PipeTetrahedra = ParseList(argv[++i]);
    }
    else if (arg == "--fine-aorta" && hasValue)
    {
      options.AortaSubdivisions = ParseList(argv[++i]);
    }
    else if (arg == "--no-tree")
    {
      options.TreeLabelmap = false;
    }
    else if (arg == "--keep-fine-surface")
    {
      options.Mesh.CoarsenFineSurface = false;
    }
    else if (arg == "--phantoms" && hasValue)
    {
      options.Phantoms.clear();
      std::stringstream names(argv[++i]);
      for (std::string name; std::getline(names, name, ',');)
      {
        if (!name.empty())
        {
          options.Phantoms.push_back(name);
        }
      }
    }
    else if (arg == "--solver" && hasValue)
    {
      const std::string s = argv[++i];
      options.Flow.LinearScheme = s == "simple" ? fc::FlowParameters::Solver::Simple : fc::FlowParameters::Solver::Coupled;
    }
    else if (arg == "--reynolds" && hasValue)
    {
      options.Flow.Reynolds = std::atof(argv[++i]);
    }
    else if (arg == "--tolerance" && hasValue)
    {
      options.Flow.LinearTolerance = std::atof(argv[++i]);
    }
    else if (arg == "--cells-across" && hasValue)
    {
      options.Mesh.CellsAcrossDiameter = std::atof(argv[++i]);
    }
    else if (arg == "--peer" && hasValue)
    {
      options.Peer = argv[++i];
    }
    else if (arg == "--flowcenterline" && hasValue)
    {
      options.PeerRun.Ours = argv[++i];
    }
    else if (arg == "--extract-options" && hasValue)
    {
      std::stringstream words(argv[++i]);
      for (std::string word; words >> word;)
      {
        options.PeerRun.OursExtra.push_back(word);
      }
    }
    else if (arg == "--runs" && hasValue)
    {
      options.PeerRun.Runs = std::max(1, std::atoi(argv[++i]));
    }
    else if (arg == "--peer-timeout" && hasValue)
    {
      options.PeerRun.TimeoutSeconds = std::atof(argv[++i]);
    }
    else if (arg == "--cases" && hasValue)
    {
      options.Cases.clear();
      std::stringstream names(argv[++i]);
      for (std::string name; std::getline(names, name, ',');)
      {
        if (!name.empty())
        {
          options.Cases.push_back(name);
        }
      }
    }
    else if (arg == "--size-field" && hasValue)
    {
      // centerline: the mesh `extract` makes; pressure (default here): `flow`'s.
      options.Mesh.Purpose = std::string(argv[++i]) == "centerline" ? fc::MeshParameters::SizeField::Centerline
                                                                    : fc::MeshParameters::SizeField::Pressure;
    }
    else if (arg == "--straight-cells-across" && hasValue)
    {
      options.Mesh.StraightCellsAcrossDiameter = std::atof(argv[++i]);
    }
    else if (arg == "--verbose")
    {
      options.Verbose = true;
    }
    else if (arg == "--no-centerline")
    {
      options.Centerline = false;
    }
    else if (arg == "--output-folder" && hasValue)
    {
      options.OutputFolder = argv[++i];
    }
    else if (arg == "--no-write")
    {
      options.OutputFolder.clear();
    }
    else if (arg == "--compare-tetgen-helper")
    {
      options.TetGenHelper = fc::FindTetGenExecutableBeside(argv[0]);
      if (options.TetGenHelper.empty())
      {
        std::fprintf(stderr, "flowcenterline-benchmark: %s not found\n", fc::TetGenExecutableName().c_str());
        return EXIT_FAILURE;
      }
    }
    else
    {
      std::printf("usage: flowcenterline-benchmark [--aorta SURFACE | --no-aorta] [--pipes N1,N2,...] [--phantoms A,B,...]\n"
                  "  [--solver coupled|simple] [--reynolds RE] [--tolerance T] [--cells-across C]\n"
                  "  [--size-field pressure|centerline] [--straight-cells-across C] [--no-centerline] [--verbose] [--output-folder DIR | --no-write]\n"
                  "  [--compare-tetgen-helper]\n"
                  "Prints wall time and peak memory (VmHWM, reset between stages) per stage for the VMTK aorta\n"
                  "and generated straight pipes (R = 1 mm) of about N tetrahedra (default 1e4,1e5,1e6),\n"
                  "and the fitted exponent k of cost ~ N^k over the pipes; then the phantoms of `flowcenterline\n"
                  "phantom` (default all: straight,torus,helix,stenosis,y,trifurcation; --phantoms \"\" for none);\n"
                  "then the whole pipeline on the aorta Loop-subdivided N times (--fine-aorta, default 1,2; \"\" for\n"
                  "none; --keep-fine-surface meshes it as given) and on a labelmap of a branching tree with its\n"
                  "ends found automatically (--no-tree).\n"
                  "With --peer PROGRAM (a centerline program taking SURFACE --inlet X,Y,Z --outlet X,Y,Z ... -o OUT):\n"
                  "only the whole `flowcenterline extract` process (--flowcenterline PROGRAM, default the one built\n"
                  "here; --extract-options \"...\" for more options) against PROGRAM on the same surface files and\n"
                  "endpoints, alternating, --runs N times (default 3; a peer run over --peer-timeout S, default 300,\n"
                  "is not repeated), on --cases A,B,... (default vmtk-aorta,helix-tube-300mm,s-tube-200mm,\n"
                  "long-aorta,tree-12,segmented-arch,y,stenosis; any phantom name too): medians of wall time and peak memory, and\n"
                  "the ratios ours / peer. --compare-tetgen-helper meshes each case again with TetGen in\n"
                  "flowcenterline-tetgen (stage \"TetGen helper\"), the tool's default, beside the in-process run.\n");
      return arg == "--help" || arg == "-h" ? EXIT_SUCCESS : EXIT_FAILURE;
    }
  }
  if (!options.OutputFolder.empty())
  {
    fc::MakeDirectories(options.OutputFolder);
  }

  try
  {
    if (!options.Peer.empty())
    {
      if (options.PeerRun.Ours.empty())
      {
        throw fc::InputError("--peer needs --flowcenterline PROGRAM (no flowcenterline was built with this benchmark)");
      }
      options.PeerRun.Peer = options.Peer;
      options.PeerRun.Folder = options.OutputFolder.empty() ? "/tmp/flowcenterline-benchmark" : options.OutputFolder;
      std::vector<fcbench::BenchmarkShape> shapes;
      for (const std::string& name : options.Cases)
      {
        if (name == "vmtk-aorta" && !std::ifstream(options.Aorta).good())
        {
          std::printf("vmtk-aorta skipped: %s not found\n", options.Aorta.c_str());
          continue;
        }
        shapes.push_back(fcbench::MakeBenchmarkShape(name, options.Aorta));
      }
      return fcbench::ComparePeer(shapes, options.PeerRun) ? EXIT_SUCCESS : EXIT_FAILURE;
    }
    if (!options.Aorta.empty() && std::ifstream(options.Aorta).good())
    {
      ReleaseFreedMemory();
      CaseFigures figures;
      figures.Name = "aorta";
      vtkSmartPointer<vtkPolyData> surface;
      Measure(figures, "read", [&] { surface = fc::ReadSurface(options.Aorta); });
      fc::CappedSurface capped;
      Measure(figures, "boundary cut", [&] { capped = fc::CutAndCapBoundaries(surface, AortaEndpoints()); });
      RunFromCapped(figures, capped, options.Mesh, options);
      Print(figures);
    }
    else if (!options.Aorta.empty())
    {
      std::printf("aorta skipped: %s not found\n", options.Aorta.c_str());
    }

    // Straight pipes, R = 1 mm: 8 cells across give ~4,450 tetrahedra per mm
    // of length (pipe-1000k: 563,984 in 126.6 mm), growing with the cube of
    // the cells across; below 2 mm the mesh is refined instead of the pipe
    // shortened.
    const double TetrahedraPerMillimetre = 4450 * std::pow(options.Mesh.CellsAcrossDiameter / 8.0, 3);
    std::vector<double> sizes, costs, peaks;
    for (double target : options.PipeTetrahedra)
    {
      fc::MeshParameters meshParameters = options.Mesh;
      double length = target / TetrahedraPerMillimetre;
      if (length < 2)
      {
        meshParameters.CellsAcrossDiameter *= std::cbrt(length / 2);
        length = 2;
      }
      ReleaseFreedMemory();
      CaseFigures figures;
      char name[64];
      std::snprintf(name, sizeof(name), "pipe-%.0fk", target / 1000);
      figures.Name = name;
      fc::CappedSurface capped;
      Measure(figures, "generate", [&] { capped = fc::MakeStraightTube(1.0, length).Capped; });
      RunFromCapped(figures, capped, meshParameters, options);
      Print(figures);
      sizes.push_back(figures.Tetrahedra);
      costs.push_back(figures.FlowSeconds(true));
      peaks.push_back(double(figures.Peak()));
    }
    if (sizes.size() >= 2)
    {
      // Least-squares slope of log(cost) over log(N).
      auto slope = [&](const std::vector<double>& y) {
        double mx = 0, my = 0;
        for (size_t i = 0; i < sizes.size(); ++i)
        {
          mx += std::log(sizes[i]);
          my += std::log(y[i]);
        }
        mx /= sizes.size();
        my /= sizes.size();
        double sxy = 0, sxx = 0;
        for (size_t i = 0; i < sizes.size(); ++i)
        {
          sxy += (std::log(sizes[i]) - mx) * (std::log(y[i]) - my);
          sxx += (std::log(sizes[i]) - mx) * (std::log(sizes[i]) - mx);
        }
        return sxx > 0 ? sxy / sxx : 0.0;
      };
      std::printf("\npipes: TetGen + flow cpu time ~ N^%.2f, peak memory ~ N^%.2f (N = tetrahedra)\n", slope(costs),
        slope(peaks));
    }

    // The phantoms (issue 3's shapes), from their capped surfaces.
    for (const std::string& name : options.Phantoms)
    {
      ReleaseFreedMemory();
      CaseFigures figures;
      figures.Name = name;
      fc::Phantom phantom;
      Measure(figures, "generate", [&] { phantom = fc::MakeNamedPhantom(name); });
      RunFromCapped(figures, phantom.Capped, options.Mesh, options);
      Print(figures);
    }

    // A surface much finer than the mesh needs: the aorta subdivided.
    for (double subdivisions : options.AortaSubdivisions)
    {
      if (options.Aorta.empty() || !std::ifstream(options.Aorta))
      {
        break;
      }
      ReleaseFreedMemory();
      CaseFigures figures;
      figures.Name = "aorta, " + std::to_string(static_cast<int>(subdivisions)) + " Loop subdivision(s)";
      vtkSmartPointer<vtkPolyData> fine;
      Measure(figures, "read+subdivide", [&] {
        vtkNew<vtkLoopSubdivisionFilter> subdivide;
        subdivide->SetInputData(fc::ReadSurface(options.Aorta));
        subdivide->SetNumberOfSubdivisions(static_cast<int>(subdivisions));
        subdivide->Update();
        fine = fc::PrepareSurface(subdivide->GetOutput(), "subdivided aorta");
      });
      RunWholePipeline(figures, fine, AortaEndpoints(), options);
    }

    // A segmentation of a branching tree, ends found automatically.
    if (options.TreeLabelmap)
    {
      ReleaseFreedMemory();
      CaseFigures figures;
      figures.Name = "tree labelmap (fc::MakeTreeLabelmap)";
      fc::VesselInput input;
      Measure(figures, "labelmap surface", [&] {
        const fc::BinaryLabelmap labelmap = fc::LabelmapFromImageData(fc::MakeTreeLabelmap(), "tree labelmap");
        const fc::LabelmapSurface extracted = fc::ExtractLabelmapSurface(labelmap, fc::LabelmapSurfaceParameters());
        fc::VesselInputOptions automatic;
        automatic.AutoEndpoints = true;
        input = fc::ResolveEndpoints(fc::PrepareSurface(extracted.Surface, "tree labelmap surface"), automatic, "tree labelmap");
      });
      RunWholePipeline(figures, input.Surface, input.Endpoints, options);
    }
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "flowcenterline-benchmark: %s\n", error.what());
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
