// TetGen in the flowcenterline-tetgen helper: the exchange files round-trip
// and refuse truncated or garbled content; MeshLumen through the helper gives
// the mesh it gives in process; a crash of the helper (forced, or TetGen's own
// on a self-intersecting surface meshed without the check), a missing helper,
// a time limit and a cancel are errors, and no temporary file stays behind.
//
//   TestTetGenHelper HELPER
#include "Errors.h"
#include "LumenMesher.h"
#include "TestingMacros.h"
#include "TetGenExchange.h"
#include "TetGenExecutable.h"
#include "TetGenRunner.h"
#include "BranchingPhantoms.h"
#include "TubePhantoms.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtksys/SystemTools.hxx>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace {

std::vector<char> ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::string& path, const std::vector<char>& bytes, size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(size));
}

// A small PLC: a tetrahedron's four faces, with metrics and markers.
void MakeInput(tetgenio& in)
{
  const double points[] = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const int faces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
  in.firstnumber = 0;
  in.numberofpoints = 4;
  in.pointlist = new REAL[12];
  std::copy(points, points + 12, in.pointlist);
  in.numberofpointmtrs = 1;
  in.pointmtrlist = new REAL[4]{ 0.1, 0.2, 0.3, 0.4 };
  in.numberoffacets = 4;
  in.facetlist = new tetgenio::facet[4];
  in.facetmarkerlist = new int[4]{ 1, 2, 2, 3 };
  for (int f = 0; f < 4; ++f)
  {
    fc::SetTriangleFacet(in.facetlist[f], faces[f][0], faces[f][1], faces[f][2]);
  }
}

// Every shorter length of a valid file, and a few garbled bytes, must be
// refused with a ComputeError (and must not crash or allocate wildly).
template <class Read>
int CheckDamagedFiles(const std::string& path, const Read& read)
{
  const std::vector<char> bytes = ReadBytes(path);
  FC_CHECK(bytes.size() > 40);
  const std::string damaged = path + ".damaged";
  for (size_t size = 0; size < bytes.size(); ++size)
  {
    WriteBytes(damaged, bytes, size);
    bool refused = false;
    try
    {
      read(damaged);
    }
    catch (const fc::ComputeError& error)
    {
      refused = fctest::Contains(error.what(), "truncated") || fctest::Contains(error.what(), "garbled") ||
        fctest::Contains(error.what(), "not a TetGen exchange file");
    }
    if (!refused)
    {
      std::fprintf(stderr, "%s cut to %zu bytes was not refused as truncated\n", path.c_str(), size);
      return EXIT_FAILURE;
    }
  }
  // A longer file: data after the end mark.
  std::vector<char> longer = bytes;
  longer.push_back('x');
  WriteBytes(damaged, longer, longer.size());
  FC_CHECK_THROWS(read(damaged), fc::ComputeError);
  // Each byte in turn set to 0xff: refused, or read as a valid file (a byte
  // of a coordinate); never a crash. The header bytes must be refused.
  int refused = 0;
  for (size_t k = 0; k < bytes.size(); ++k)
  {
    std::vector<char> garbled = bytes;
    garbled[k] = static_cast<char>(garbled[k] == '\xff' ? 0 : 0xff);
    WriteBytes(damaged, garbled, garbled.size());
    try
    {
      read(damaged);
    }
    catch (const fc::ComputeError&)
    {
      ++refused;
      continue;
    }
    FC_CHECK(k >= 20); // magic, version, kind and byte order are checked
  }
  std::printf("%s: all %zu truncations and %d of %zu garbled bytes refused\n", path.c_str(), bytes.size(), refused,
    bytes.size());
  FC_CHECK(refused >= 20);
  FC_CHECK_THROWS(read(path + ".missing"), fc::ComputeError);
  return EXIT_SUCCESS;
}

int CheckExchangeFiles(const std::string& folder)
{
  // Input: points, metrics, facets, markers and switches come back as written.
  const std::string inputPath = folder + "/input.fctg";
  {
    tetgenio in;
    MakeInput(in);
    fc::WriteTetGenInput(inputPath, "pzQmq1.5", in);
    tetgenio back;
    FC_CHECK(fc::ReadTetGenInput(inputPath, back) == "pzQmq1.5");
    FC_CHECK(back.numberofpoints == 4 && back.numberoffacets == 4 && back.numberofpointmtrs == 1);
    FC_CHECK(std::equal(in.pointlist, in.pointlist + 12, back.pointlist));
    FC_CHECK(std::equal(in.pointmtrlist, in.pointmtrlist + 4, back.pointmtrlist));
    FC_CHECK(std::equal(in.facetmarkerlist, in.facetmarkerlist + 4, back.facetmarkerlist));
    for (int f = 0; f < 4; ++f)
    {
      FC_CHECK(back.facetlist[f].numberofpolygons == 1 && back.facetlist[f].polygonlist[0].numberofvertices == 3);
      FC_CHECK(std::equal(in.facetlist[f].polygonlist[0].vertexlist, in.facetlist[f].polygonlist[0].vertexlist + 3,
        back.facetlist[f].polygonlist[0].vertexlist));
    }
  }
  // Output: TetGen's real result on that PLC comes back as it was.
  const std::string outputPath = folder + "/output.fctg";
  {
    tetgenio in, out;
    MakeInput(in);
    fc::RunTetGen("pzQ", in, out, fc::TetGenProcess());
    FC_CHECK(out.numberoftetrahedra >= 1 && out.numberoftrifaces == 4);
    fc::WriteTetGenOutput(outputPath, 0, out);
    tetgenio back;
    FC_CHECK(fc::ReadTetGenOutput(outputPath, back) == 0);
    FC_CHECK(back.numberofpoints == out.numberofpoints && back.numberoftetrahedra == out.numberoftetrahedra &&
      back.numberoftrifaces == out.numberoftrifaces && back.numberofcorners == 4);
    FC_CHECK(std::equal(out.pointlist, out.pointlist + 3 * out.numberofpoints, back.pointlist));
    FC_CHECK(std::equal(out.tetrahedronlist, out.tetrahedronlist + 4 * out.numberoftetrahedra, back.tetrahedronlist));
    FC_CHECK(std::equal(out.trifacelist, out.trifacelist + 3 * out.numberoftrifaces, back.trifacelist));
    FC_CHECK(back.trifacemarkerlist && std::equal(out.trifacemarkerlist, out.trifacemarkerlist + 4, back.trifacemarkerlist));
    // A failed run: only the status.
    fc::WriteTetGenOutput(folder + "/failed.fctg", 3, out);
    tetgenio failed;
    FC_CHECK(fc::ReadTetGenOutput(folder + "/failed.fctg", failed) == 3);
    FC_CHECK(failed.numberofpoints == 0 && failed.numberoftetrahedra == 0);
  }
  // One kind of file is not the other.
  {
    tetgenio wrong;
    FC_CHECK_THROWS(fc::ReadTetGenOutput(inputPath, wrong), fc::ComputeError);
    tetgenio wrongToo;
    FC_CHECK_THROWS(fc::ReadTetGenInput(outputPath, wrongToo), fc::ComputeError);
  }
  // A tetrahedron corner past the last point: refused before MeshLumen uses it.
  {
    tetgenio in, out;
    MakeInput(in);
    fc::RunTetGen("pzQ", in, out, fc::TetGenProcess());
    out.tetrahedronlist[1] = out.numberofpoints;
    fc::WriteTetGenOutput(folder + "/bad-index.fctg", 0, out);
    tetgenio back;
    const std::string message =
      fctest::ErrorMessage<fc::ComputeError>([&] { fc::ReadTetGenOutput(folder + "/bad-index.fctg", back); });
    FC_CHECK(fctest::Contains(message, "garbled"));
  }
  FC_CHECK(CheckDamagedFiles(inputPath, [](const std::string& path) {
    tetgenio in;
    fc::ReadTetGenInput(path, in);
  }) == EXIT_SUCCESS);
  FC_CHECK(CheckDamagedFiles(outputPath, [](const std::string& path) {
    tetgenio out;
    fc::ReadTetGenOutput(path, out);
  }) == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}

std::map<int, int> FacesPerBoundary(const fc::TetMesh& mesh)
{
  std::map<int, int> count;
  for (int id : mesh.FaceBoundaryIds)
  {
    ++count[id];
  }
  return count;
}

int CheckSameMesh(const fc::Phantom& phantom, const std::string& helper)
{
  fc::MeshParameters inProcess;
  fc::MeshParameters throughHelper;
  throughHelper.TetGenExecutable = helper;
  const fc::TetMesh a = fc::MeshLumen(phantom.Capped, inProcess);
  const fc::TetMesh b = fc::MeshLumen(phantom.Capped, throughHelper);
  std::printf("%s: %d tetrahedra, %zu boundary faces in process; %d, %zu through the helper\n", phantom.Name.c_str(),
    a.NumberOfTetrahedra(), a.Faces.size(), b.NumberOfTetrahedra(), b.Faces.size());
  FC_CHECK(a.NumberOfTetrahedra() > 100);
  FC_CHECK(a.NumberOfTetrahedra() == b.NumberOfTetrahedra());
  FC_CHECK(a.NumberOfPoints() == b.NumberOfPoints());
  FC_CHECK(a.Faces.size() == b.Faces.size());
  FC_CHECK(FacesPerBoundary(a) == FacesPerBoundary(b));
  // TetGen is deterministic and the files hold the exact doubles: the same mesh.
  FC_CHECK(a.Points == b.Points);
  FC_CHECK(a.Tetrahedra == b.Tetrahedra);
  FC_CHECK(a.Faces == b.Faces);
  FC_CHECK(a.FaceBoundaryIds == b.FaceBoundaryIds);
  return EXIT_SUCCESS;
}

// The tube with a band of wall pushed through the opposite wall, or with its
// inlet cap's inner vertices pushed sideways out through the wall.
fc::CappedSurface SelfIntersectingTube(bool pokeCap)
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0);
  vtkSmartPointer<vtkPolyData> surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(tube.Capped.Surface);
  vtkDataArray* tags = surface->GetCellData()->GetArray(fc::BoundaryIdArrayName);
  std::vector<char> onInlet(surface->GetNumberOfPoints(), 0), onWall(surface->GetNumberOfPoints(), 0);
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* pts;
    surface->GetCellPoints(c, npts, pts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      (tags->GetTuple1(c) == fc::InletId ? onInlet : onWall)[pts[i]] = 1;
    }
  }
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    double p[3];
    surface->GetPoint(v, p);
    if (pokeCap && onInlet[v] && !onWall[v] && std::hypot(p[0], p[1]) < 0.7)
    {
      surface->GetPoints()->SetPoint(v, p[0] + 1.5, p[1], p[2] + 1.0);
    }
    if (!pokeCap && onWall[v] && p[2] > 4 && p[2] < 6 && p[0] > 0.3)
    {
      surface->GetPoints()->SetPoint(v, p[0] - 2.0, p[1], p[2]);
    }
  }
  return fc::CappedSurface{ surface, tube.Capped.Boundaries };
}

bool IsEmptyFolder(const std::string& folder)
{
  return std::filesystem::is_empty(std::filesystem::path(folder));
}

int CheckFailures(const std::string& helper, const std::string& temporary)
{
  const fc::Phantom tube = fc::MakeStraightTube(1.0, 10.0);
  fc::MeshParameters parameters;
  parameters.TetGenExecutable = helper;

  // A crash of the helper: a ComputeError that says so, no files left.
  vtksys::SystemTools::PutEnv("FLOWCENTERLINE_TETGEN_TEST_CRASH=1");
  const std::string crashed =
    fctest::ErrorMessage<fc::ComputeError>([&] { fc::MeshLumen(tube.Capped, parameters); });
  vtksys::SystemTools::UnPutEnv("FLOWCENTERLINE_TETGEN_TEST_CRASH");
  FC_CHECK(fctest::Contains(crashed, "TetGen crashed on this surface"));
  // The clean tube has no self-intersection to blame.
  FC_CHECK(fctest::Contains(crashed, "no self-intersection was found"));
  FC_CHECK(IsEmptyFolder(temporary));

  // TetGen crashes only when it must keep the surface (-Y): meshed again
  // with the wall refined, the same lumen, and a progress line says so.
  {
    std::vector<std::string> details;
    const fc::Progress progress([&](const std::string&, double, const std::string& detail) { details.push_back(detail); });
    vtksys::SystemTools::PutEnv("FLOWCENTERLINE_TETGEN_TEST_CRASH=keep");
    const fc::TetMesh retried = fc::MeshLumen(tube.Capped, parameters, progress);
    vtksys::SystemTools::UnPutEnv("FLOWCENTERLINE_TETGEN_TEST_CRASH");
    const fc::TetMesh kept = fc::MeshLumen(tube.Capped, parameters);
    bool said = false, kepts = false;
    for (const std::string& detail : details)
    {
      said = said || fctest::Contains(detail, "meshing again with the wall refined");
      kepts = kepts || fctest::Contains(detail, "TetGen -pzQmY");
    }
    std::printf("kept surface crashed: meshed again, %d tetrahedra, volume %.4f (kept: %d, %.4f)\n",
      retried.NumberOfTetrahedra(), retried.Volume(), kept.NumberOfTetrahedra(), kept.Volume());
    FC_CHECK(kepts && said);
    FC_CHECK(retried.NumberOfTetrahedra() > 0 && std::fabs(retried.Volume() - kept.Volume()) < 0.01 * kept.Volume());
    FC_CHECK(IsEmptyFolder(temporary));
  }

  // Self-intersecting surfaces meshed without the check: TetGen's error or
  // its crash, either way an error naming the self-intersection.
  for (const bool pokeCap : { false, true })
  {
    fc::MeshParameters unchecked = parameters;
    unchecked.CheckSelfIntersections = false;
    const fc::CappedSurface crossing = SelfIntersectingTube(pokeCap);
    const std::string message =
      fctest::ErrorMessage<fc::ComputeError>([&] { fc::MeshLumen(crossing, unchecked); });
    FC_CHECK(fctest::Contains(message, "self-intersect"));
    // With the check: found before meshing, with a point near the crossing.
    const std::string checked = fctest::ErrorMessage<fc::ComputeError>([&] { fc::MeshLumen(crossing, parameters); });
    FC_CHECK(fctest::Contains(checked, "self-intersects") && fctest::Contains(checked, "near ("));
    FC_CHECK(IsEmptyFolder(temporary));
  }

  // No helper there: an error naming it.
  {
    fc::MeshParameters missing;
    missing.TetGenExecutable = temporary + "/no-such-helper";
    const std::string message = fctest::ErrorMessage<fc::ComputeError>([&] { fc::MeshLumen(tube.Capped, missing); });
    FC_CHECK(fctest::Contains(message, "no-such-helper"));
    FC_CHECK(IsEmptyFolder(temporary));
  }
  // A time limit no run can meet: stopped, with the limit in the message.
  {
    fc::MeshParameters hurried = parameters;
    hurried.TetGenTimeoutSeconds = 1e-6;
    const std::string message = fctest::ErrorMessage<fc::ComputeError>([&] { fc::MeshLumen(tube.Capped, hurried); });
    FC_CHECK(fctest::Contains(message, "time limit"));
    FC_CHECK(IsEmptyFolder(temporary));
  }
  // A cancel while TetGen's files are written: Cancelled, nothing left.
  {
    std::atomic<bool> cancel{ false };
    const fc::Progress progress(
      [&cancel](const std::string&, double, const std::string& detail) {
        if (detail.rfind("TetGen", 0) == 0)
        {
          cancel = true; // reported just before TetGen starts
        }
      },
      &cancel);
    FC_CHECK_THROWS(fc::MeshLumen(tube.Capped, parameters, progress), fc::Cancelled);
    FC_CHECK(IsEmptyFolder(temporary));
  }
  return EXIT_SUCCESS;
}

int Run(const std::string& helper)
{
  FC_CHECK(vtksys::SystemTools::FileExists(helper, true));
  // The helper's temporary folders go to a folder of this test's own.
  const std::string temporary = fctest::OutputFile("TetGenHelperTemporary");
  std::filesystem::remove_all(temporary);
  std::filesystem::create_directories(temporary);
  vtksys::SystemTools::PutEnv("TMPDIR=" + temporary);
  vtksys::SystemTools::PutEnv("TMP=" + temporary);
  vtksys::SystemTools::PutEnv("TEMP=" + temporary);
  FC_CHECK(std::filesystem::equivalent(std::filesystem::temp_directory_path(), temporary));

  const std::string files = fctest::OutputFile("TetGenHelperFiles");
  std::filesystem::create_directories(files);
  FC_CHECK(CheckExchangeFiles(files) == EXIT_SUCCESS);

  FC_CHECK(CheckSameMesh(fc::MakeStraightTube(1.0, 10.0), helper) == EXIT_SUCCESS);
  FC_CHECK(CheckSameMesh(fc::MakeYBifurcation(), helper) == EXIT_SUCCESS);
  FC_CHECK(CheckSameMesh(fc::MakeStenosisTube(1.0, 12.0), helper) == EXIT_SUCCESS);
  FC_CHECK(IsEmptyFolder(temporary));

  FC_CHECK(CheckFailures(helper, temporary) == EXIT_SUCCESS);

  // The helper is found beside a program in its folder, not beside one elsewhere.
  const std::string folder = vtksys::SystemTools::GetFilenamePath(helper);
  FC_CHECK(vtksys::SystemTools::SameFile(fc::FindTetGenExecutable({ temporary, folder }), helper));
  FC_CHECK(fc::FindTetGenExecutable({ temporary }).empty());
  FC_CHECK(vtksys::SystemTools::SameFile(fc::FindTetGenExecutableBeside(folder + "/flowcenterline"), helper));
  return EXIT_SUCCESS;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: TestTetGenHelper PATH-OF-flowcenterline-tetgen\n");
    return EXIT_FAILURE;
  }
  const std::string helper = argv[1];
  return fctest::RunReportingExceptions([&] { return Run(helper); });
}
