#include "SurfaceReader.h"
#include "SurfaceCheck.h"

#include "Errors.h"
#include "FaceKey.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkAlgorithm.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkTriangleFilter.h>
#include <vtkExecutive.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLReader.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>
#include <mutex>
#include <unordered_map>
#include <filesystem>

namespace fc {

namespace {

// Collects VTK error and warning text instead of letting it reach the
// console, so that a bad file becomes one InputError and nothing else.
class MessageCollector : public vtkOutputWindow {
public:
  static MessageCollector* New();
  vtkTypeMacro(MessageCollector, vtkOutputWindow);
  void DisplayText(const char* text) override { this->Add(text); }
  void DisplayErrorText(const char* text) override { this->Add(text); ++this->Errors; }
  void DisplayWarningText(const char* text) override { this->Add(text); }
  void DisplayGenericWarningText(const char* text) override { this->Add(text); }
  void DisplayDebugText(const char*) override {}
  std::string FirstError;
  int Errors = 0;

private:
  void Add(const char* text)
  {
    if (this->FirstError.empty() && text)
    {
      this->FirstError = text;
    }
  }
};
vtkStandardNewMacro(MessageCollector);

// Error events sent by the reader itself.
class ErrorObserver : public vtkCommand {
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    ++this->Errors;
    if (this->FirstError.empty() && callData)
    {
      this->FirstError = static_cast<const char*>(callData);
    }
  }
  std::string FirstError;
  int Errors = 0;
};

// Installs a MessageCollector as the global output window for the scope of a
// read, then puts the previous one back. Reads are serialised because the
// output window is global.
class ScopedMessageCapture {
public:
  ScopedMessageCapture()
    : Lock(Mutex())
  {
    this->Previous = vtkOutputWindow::GetInstance();
    this->Previous->Register(nullptr);
    vtkOutputWindow::SetInstance(this->Collector);
  }
  ~ScopedMessageCapture()
  {
    vtkOutputWindow::SetInstance(this->Previous);
    this->Previous->UnRegister(nullptr);
  }
  vtkNew<MessageCollector> Collector;

private:
  static std::mutex& Mutex()
  {
    static std::mutex mutex;
    return mutex;
  }
  std::lock_guard<std::mutex> Lock;
  vtkOutputWindow* Previous = nullptr;
};

std::string LowerExtension(const std::string& path)
{
  const size_t slash = path.find_last_of("/\\");
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

// VTK messages read "ERROR: In <file>, line <n>\nvtkSTLReader (0x55d...): text";
// keep the human part.
std::string CleanVtkMessage(std::string text)
{
  if (text.compare(0, 6, "ERROR:") == 0 || text.compare(0, 8, "Warning:") == 0)
  {
    const size_t newline = text.find('\n');
    text = newline == std::string::npos ? std::string() : text.substr(newline + 1);
  }
  const size_t header = text.find("): ");
  if (header != std::string::npos && header < 80)
  {
    text = text.substr(header + 3);
  }
  const size_t newline = text.find('\n');
  if (newline != std::string::npos)
  {
    text = text.substr(0, newline);
  }
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r'))
  {
    text.pop_back();
  }
  return text;
}

double TriangleArea(const double a[3], const double b[3], const double c[3], double* longestEdge)
{
  const Eigen::Vector3d pa(a), pb(b), pc(c);
  *longestEdge = std::max({ (pb - pa).norm(), (pc - pb).norm(), (pa - pc).norm() });
  return 0.5 * (pb - pa).cross(pc - pa).norm();
}

// Whether (a, b, c) is an even permutation of its ascending order.
bool IsEvenPermutation(vtkIdType a, vtkIdType b, vtkIdType c)
{
  const int inversions = (a > b) + (a > c) + (b > c);
  return inversions % 2 == 0;
}

bool IsDegenerate(vtkPolyData* input, vtkIdType npts, const vtkIdType* pts)
{
  if (npts != 3 || pts[0] == pts[1] || pts[1] == pts[2] || pts[2] == pts[0])
  {
    return true;
  }
  double a[3], b[3], c[3], longest;
  input->GetPoint(pts[0], a);
  input->GetPoint(pts[1], b);
  input->GetPoint(pts[2], c);
  return !(TriangleArea(a, b, c, &longest) > 1e-10 * longest * longest);
}

// Keeps the triangles that have a non-zero area and the points they use, and
// one triangle of each set of corners: copies of a triangle with opposite
// orientations cancel (a flap of no volume, which leaves each of its edges
// shared by four triangles), copies facing the same way are one. Merging the
// points of triangles smaller than the merge tolerance folds them into such
// flaps (marching cubes where the surface passes a grid point), and STL
// writers repeat facets.
vtkSmartPointer<vtkPolyData> RemoveDegenerateTriangles(vtkPolyData* input)
{
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = input->GetPolys();
  // Per cell its corners' key and orientation (0: degenerate, dropped), and
  // per key the net orientation of its copies: +1 per even copy, -1 per odd.
  std::vector<FaceKey> keys;
  std::vector<signed char> signs;
  keys.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
  signs.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
  std::unordered_map<FaceKey, int, FaceKeyHash> orientation;
  polys->InitTraversal();
  while (polys->GetNextCell(npts, pts))
  {
    const bool degenerate = IsDegenerate(input, npts, pts);
    keys.push_back(degenerate ? FaceKey{ 0, 0, 0 }
                              : SortedFaceKey(static_cast<int>(pts[0]), static_cast<int>(pts[1]), static_cast<int>(pts[2])));
    signs.push_back(degenerate ? 0 : IsEvenPermutation(pts[0], pts[1], pts[2]) ? 1 : -1);
    if (!degenerate) orientation[keys.back()] += signs.back();
  }

  vtkNew<vtkIdList> keptCells;
  std::vector<vtkIdType> newPointId(input->GetNumberOfPoints(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  polys->InitTraversal();
  for (vtkIdType cellId = 0; polys->GetNextCell(npts, pts); ++cellId)
  {
    const int sign = signs[static_cast<size_t>(cellId)];
    if (sign == 0) continue;
    int& net = orientation[keys[static_cast<size_t>(cellId)]];
    if (net * sign <= 0) continue; // cancelled, already kept, or facing the other way
    net = 0;
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType& id = newPointId[pts[k]];
      if (id < 0)
      {
        id = points->InsertNextPoint(input->GetPoint(pts[k]));
      }
      ids[k] = id;
    }
    triangles->InsertNextCell(3, ids);
    keptCells->InsertNextId(input->GetNumberOfVerts() + input->GetNumberOfLines() + cellId);
  }
  vtkNew<vtkPolyData> output;
  output->SetPoints(points);
  output->SetPolys(triangles);
  vtkDataArray* faceIds = input->GetCellData()->GetArray("ModelFaceID");
  if (faceIds)
  {
    vtkSmartPointer<vtkDataArray> kept = vtkSmartPointer<vtkDataArray>::Take(faceIds->NewInstance());
    kept->SetName("ModelFaceID");
    kept->SetNumberOfComponents(faceIds->GetNumberOfComponents());
    kept->SetNumberOfTuples(keptCells->GetNumberOfIds());
    faceIds->GetTuples(keptCells, kept);
    output->GetCellData()->AddArray(kept);
  }
  return output;
}

// Signed volume enclosed by the triangles, measured from their centroid; for
// an open tube it still tells whether the normals point outward.
double SignedVolume(vtkPolyData* surface)
{
  double bounds[6];
  surface->GetBounds(bounds);
  const Eigen::Vector3d center(0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  double volume = 0;
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(npts, pts))
  {
    double a[3], b[3], c[3];
    surface->GetPoint(pts[0], a);
    surface->GetPoint(pts[1], b);
    surface->GetPoint(pts[2], c);
    const Eigen::Vector3d pa = Eigen::Vector3d(a) - center, pb = Eigen::Vector3d(b) - center, pc = Eigen::Vector3d(c) - center;
    volume += pa.dot(pb.cross(pc)) / 6.0;
  }
  return volume;
}

vtkSmartPointer<vtkPolyData> RunNormals(vtkPolyData* input, bool autoOrient, bool flip)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(input);
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->SetAutoOrientNormals(autoOrient);
  normals->SetFlipNormals(flip);
  normals->ComputePointNormalsOn();
  normals->ComputeCellNormalsOn();
  normals->NonManifoldTraversalOn();
  normals->Update();
  vtkSmartPointer<vtkPolyData> output = normals->GetOutput();
  return output;
}

// vtkSTLReader stops quietly at the end of a short file. A binary STL states
// its triangle count in the header, and an ASCII one ends with "endsolid":
// check both so that a truncated file is reported, not half read.
std::string CheckStlIntegrity(const std::string& path, long long size)
{
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
  {
    return "the file cannot be opened";
  }
  std::vector<unsigned char> head(std::min<long long>(size, 512));
  const size_t headRead = std::fread(head.data(), 1, head.size(), file);
  unsigned char count[4] = { 0, 0, 0, 0 };
  bool haveCount = false;
  if (size >= 84 && std::fseek(file, 80, SEEK_SET) == 0)
  {
    haveCount = std::fread(count, 1, 4, file) == 4;
  }
  std::string tail;
  if (size > 0)
  {
    const long long tailSize = std::min<long long>(size, 1024);
    tail.resize(static_cast<size_t>(tailSize));
    if (std::fseek(file, static_cast<long>(size - tailSize), SEEK_SET) != 0 ||
      std::fread(&tail[0], 1, tail.size(), file) != tail.size())
    {
      tail.clear();
    }
  }
  std::fclose(file);

  const unsigned long long triangles = static_cast<unsigned long long>(count[0]) | (static_cast<unsigned long long>(count[1]) << 8) |
    (static_cast<unsigned long long>(count[2]) << 16) | (static_cast<unsigned long long>(count[3]) << 24);
  if (haveCount && 84 + 50 * triangles == static_cast<unsigned long long>(size))
  {
    return std::string(); // a complete binary STL
  }
  bool text = headRead > 0;
  for (size_t i = 0; i < headRead; ++i)
  {
    const unsigned char c = head[i];
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t') || c > 126)
    {
      text = false;
      break;
    }
  }
  if (!text)
  {
    if (!haveCount)
    {
      return "the file is too short for a binary STL";
    }
    return "a binary STL whose header announces " + std::to_string(triangles) + " triangles (" +
      std::to_string(84 + 50 * triangles) + " bytes) but the file has " + std::to_string(size) +
      " bytes: it is truncated or corrupt";
  }
  std::string lowerTail = tail;
  std::transform(lowerTail.begin(), lowerTail.end(), lowerTail.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lowerTail.find("endsolid") == std::string::npos)
  {
    return "an ASCII STL without 'endsolid' at its end: it is truncated";
  }
  return std::string();
}

} // namespace

vtkSmartPointer<vtkPolyData> PrepareSurface(vtkPolyData* input, const std::string& what)
{
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
  {
    throw InputError(what + ": the surface has no points");
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw InputError(what + ": point " + std::to_string(i) + " has a NaN or infinite coordinate");
    }
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    throw InputError(what + ": the surface has no triangles (" + std::to_string(input->GetNumberOfPoints()) +
      " points, " + std::to_string(input->GetNumberOfLines()) + " lines, " +
      std::to_string(input->GetNumberOfVerts()) + " vertices)");
  }

  // Only the geometry and the face ids travel on.
  vtkNew<vtkPolyData> shallow;
  shallow->SetPoints(input->GetPoints());
  shallow->SetPolys(input->GetPolys());
  shallow->SetStrips(input->GetStrips());
  if (vtkDataArray* faceIds = input->GetCellData()->GetArray("ModelFaceID"))
  {
    if (input->GetNumberOfVerts() + input->GetNumberOfLines() == 0)
    {
      shallow->GetCellData()->AddArray(faceIds);
    }
  }

  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(shallow);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();

  double bounds[6];
  input->GetBounds(bounds);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangulate->GetOutputPort());
  // Points closer than 1e-9 of the diagonal are one (below float precision,
  // so repeated STL corners and double-to-float copies merge). A larger
  // tolerance folds the triangles smaller than it, which marching cubes makes
  // where the surface passes a grid point, into flaps and self-intersections:
  // on a noisy marching-cubes stenosis (PipelineFlatEndsTest stenosis 0.05 0
  // 0.06) 1e-6 made both, 1e-9 and 0 neither.
  clean->PointMergingOn();
  clean->ToleranceIsAbsoluteOff();
  clean->SetTolerance(1e-9);
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->ConvertStripsToPolysOn();
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  clean->Update();

  vtkSmartPointer<vtkPolyData> triangles = RemoveDegenerateTriangles(clean->GetOutput());
  if (triangles->GetNumberOfPolys() == 0)
  {
    throw InputError(what + ": the surface has no triangles of non-zero area");
  }

  const SurfaceDefects defects = AnalyseSurface(triangles);
  const bool closed = defects.NumberOfBoundaryEdges == 0 && defects.NumberOfNonManifoldEdges == 0;
  vtkSmartPointer<vtkPolyData> oriented = RunNormals(triangles, closed, false);
  if (!closed && SignedVolume(oriented) < 0)
  {
    oriented = RunNormals(triangles, false, true);
  }
  return oriented;
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  const std::string what = "surface file '" + path + "'";
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(fs::u8path(path), error);
  if (!fs::exists(status))
  {
    throw InputError(what + ": the file does not exist");
  }
  if (fs::is_directory(status))
  {
    throw InputError(what + ": this is a folder, not a file");
  }
  const std::uintmax_t fileSize = fs::file_size(fs::u8path(path), error);
  if (fileSize == 0 && !error)
  {
    throw InputError(what + ": the file is empty");
  }

  const std::string extension = LowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string format;
  if (extension == ".stl")
  {
    const std::string problem = CheckStlIntegrity(path, static_cast<long long>(fileSize));
    if (!problem.empty())
    {
      throw InputError(what + ": the file could not be read as STL (" + problem + ")");
    }
    vtkNew<vtkSTLReader> stl;
    stl->SetFileName(path.c_str());
    reader = stl;
    format = "STL";
  }
  else if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> vtp;
    vtp->SetFileName(path.c_str());
    reader = vtp;
    format = "VTP";
  }
  else if (extension == ".obj")
  {
    vtkNew<vtkOBJReader> obj;
    obj->SetFileName(path.c_str());
    reader = obj;
    format = "OBJ";
  }
  else if (extension == ".ply")
  {
    vtkNew<vtkPLYReader> ply;
    ply->SetFileName(path.c_str());
    reader = ply;
    format = "PLY";
  }
  else
  {
    throw InputError(what + ": unknown extension '" + extension +
      "' (surfaces are read from .stl, .vtp, .obj or .ply files)");
  }

  vtkSmartPointer<vtkPolyData> data;
  std::string failure;
  {
    // Observed errors are neither logged nor printed.
    ScopedMessageCapture capture;
    vtkNew<ErrorObserver> observer;
    vtkNew<ErrorObserver> warnings;
    reader->AddObserver(vtkCommand::ErrorEvent, observer);
    reader->AddObserver(vtkCommand::WarningEvent, warnings);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    reader->GetExecutive()->AddObserver(vtkCommand::WarningEvent, warnings);
    if (vtkXMLReader* xml = vtkXMLReader::SafeDownCast(reader))
    {
      xml->SetReaderErrorObserver(observer);
      xml->SetParserErrorObserver(observer);
    }
    reader->Update();
    data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (observer->Errors > 0)
    {
      failure = CleanVtkMessage(observer->FirstError);
      // The pipeline's "Algorithm ... returned failure" says less than the
      // reader's own warning.
      if (failure.compare(0, 10, "Algorithm ") == 0 && warnings->Errors > 0)
      {
        failure = CleanVtkMessage(warnings->FirstError);
      }
    }
    else if (warnings->Errors > 0 && (!data || data->GetNumberOfPoints() == 0))
    {
      failure = CleanVtkMessage(warnings->FirstError);
    }
    else if (capture.Collector->Errors > 0)
    {
      failure = CleanVtkMessage(capture.Collector->FirstError);
    }
    else if (reader->GetErrorCode() != 0)
    {
      failure = "read error code " + std::to_string(reader->GetErrorCode());
    }
  }
  if (!failure.empty())
  {
    throw InputError(what + ": the file could not be read as " + format + " (" + failure + ")");
  }
  if (!data || data->GetNumberOfPoints() == 0)
  {
    throw InputError(what + ": the file could not be read as " + format + " (no points found)");
  }
  return PrepareSurface(data, what);
}

} // namespace fc
