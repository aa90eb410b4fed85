#include "TetGenExchange.h"

#include "Errors.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

namespace fc {

void SetTriangleFacet(tetgenio::facet& facet, int a, int b, int c)
{
  tetgenio::init(&facet);
  facet.numberofpolygons = 1;
  facet.polygonlist = new tetgenio::polygon[1];
  tetgenio::init(&facet.polygonlist[0]);
  facet.polygonlist[0].numberofvertices = 3;
  facet.polygonlist[0].vertexlist = new int[3]{a, b, c};
}

namespace {

constexpr char Magic[8] = {'F', 'C', 'T', 'E', 'T', 'G', 'E', 'N'};
constexpr char EndMark[8] = {'F', 'C', 'T', 'G', 'E', 'N', 'D', '.'};
constexpr std::uint32_t Version = 1;
constexpr std::uint32_t ByteOrderMark = 0x01020304u;
constexpr std::uint32_t InputKind = 1, OutputKind = 2;
constexpr std::uint32_t MaximumSwitchesLength = 4096;

class Writer {
public:
  Writer(const std::string& path, std::uint32_t kind) : Path(path), Stream(std::filesystem::path(path), std::ios::binary)
  {
    if (!this->Stream)
    {
      throw ComputeError("cannot write the TetGen exchange file " + path);
    }
    this->Bytes(Magic, sizeof(Magic));
    this->Value(Version);
    this->Value(kind);
    this->Value(ByteOrderMark);
  }
  void Bytes(const void* data, size_t size)
  {
    if (size > 0)
    {
      this->Stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    }
  }
  template <typename T> void Value(T value) { this->Bytes(&value, sizeof(T)); }
  template <typename T> void Array(const T* data, std::int64_t count)
  {
    if (count > 0)
    {
      this->Bytes(data, static_cast<size_t>(count) * sizeof(T));
    }
  }
  void Finish()
  {
    this->Bytes(EndMark, sizeof(EndMark));
    this->Stream.close();
    if (this->Stream.fail())
    {
      throw ComputeError("cannot write the TetGen exchange file " + this->Path + " (disk full?)");
    }
  }

private:
  std::string Path;
  std::ofstream Stream;
};

class Reader {
public:
  Reader(const std::string& path, std::uint32_t kind) : Path(path), Stream(std::filesystem::path(path), std::ios::binary)
  {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(std::filesystem::path(path), error);
    if (!this->Stream || error)
    {
      throw ComputeError("cannot read the TetGen exchange file " + path);
    }
    this->Remaining = size;
    char magic[sizeof(Magic)];
    this->Bytes(magic, sizeof(magic));
    if (std::memcmp(magic, Magic, sizeof(Magic)) != 0)
    {
      this->Fail("is not a TetGen exchange file");
    }
    if (this->Value<std::uint32_t>() != Version)
    {
      this->Fail("has another format version");
    }
    if (this->Value<std::uint32_t>() != kind)
    {
      this->Fail(kind == InputKind ? "holds no TetGen input" : "holds no TetGen result");
    }
    if (this->Value<std::uint32_t>() != ByteOrderMark)
    {
      this->Fail("was written with another byte order");
    }
  }
  [[noreturn]] void Fail(const std::string& what) const
  {
    throw ComputeError("the TetGen exchange file " + this->Path + " " + what);
  }
  void Bytes(void* data, std::uintmax_t size)
  {
    if (size > this->Remaining)
    {
      this->Fail("is truncated");
    }
    if (size > 0)
    {
      this->Stream.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
      if (!this->Stream)
      {
        this->Fail("is truncated");
      }
    }
    this->Remaining -= size;
  }
  template <typename T> T Value()
  {
    T value;
    this->Bytes(&value, sizeof(T));
    return value;
  }
  // A count of items of itemSize bytes each that the rest of the file can hold
  // and a tetgenio int can count.
  int Count(std::uintmax_t itemSize, const char* what)
  {
    const std::int64_t count = this->Value<std::int64_t>();
    if (count < 0 || count > INT_MAX || static_cast<std::uintmax_t>(count) * itemSize > this->Remaining)
    {
      this->Fail(std::string("is garbled (") + what + " count " + std::to_string(count) + ")");
    }
    return static_cast<int>(count);
  }
  // new[]: tetgenio frees its arrays with delete[].
  template <typename T> T* NewArray(std::int64_t count)
  {
    T* data = new T[count > 0 ? static_cast<size_t>(count) : 1];
    try
    {
      this->Bytes(data, static_cast<std::uintmax_t>(count) * sizeof(T));
    }
    catch (...)
    {
      delete[] data;
      throw;
    }
    return data;
  }
  bool Flag()
  {
    const std::uint8_t flag = this->Value<std::uint8_t>();
    if (flag > 1)
    {
      this->Fail("is garbled (a flag reads " + std::to_string(flag) + ")");
    }
    return flag == 1;
  }
  void CheckIndices(const int* indices, std::int64_t count, int numberOfPoints, const char* what) const
  {
    for (std::int64_t i = 0; i < count; ++i)
    {
      if (indices[i] < 0 || indices[i] >= numberOfPoints)
      {
        this->Fail(std::string("is garbled (") + what + " refer to point " + std::to_string(indices[i]) + " of " +
          std::to_string(numberOfPoints) + ")");
      }
    }
  }
  void Finish()
  {
    char end[sizeof(EndMark)];
    this->Bytes(end, sizeof(end));
    if (std::memcmp(end, EndMark, sizeof(EndMark)) != 0 || this->Remaining != 0)
    {
      this->Fail("is garbled (no end mark where the counts say the data ends)");
    }
  }

private:
  std::string Path;
  std::ifstream Stream;
  std::uintmax_t Remaining = 0;
};

} // namespace

void WriteTetGenInput(const std::string& path, const std::string& switches, const tetgenio& in)
{
  if (switches.size() > MaximumSwitchesLength)
  {
    throw ComputeError("TetGen switches too long: " + switches);
  }
  Writer writer(path, InputKind);
  writer.Value(static_cast<std::uint32_t>(switches.size()));
  writer.Bytes(switches.data(), switches.size());
  writer.Value(static_cast<std::int64_t>(in.numberofpoints));
  writer.Array(in.pointlist, 3 * static_cast<std::int64_t>(in.numberofpoints));
  const bool hasMetrics = in.numberofpointmtrs == 1 && in.pointmtrlist;
  writer.Value(static_cast<std::uint8_t>(hasMetrics ? 1 : 0));
  if (hasMetrics)
  {
    writer.Array(in.pointmtrlist, in.numberofpoints);
  }
  std::vector<int> triangles;
  triangles.reserve(3 * static_cast<size_t>(std::max(0, in.numberoffacets)));
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    const tetgenio::facet& facet = in.facetlist[f];
    if (facet.numberofpolygons != 1 || facet.polygonlist[0].numberofvertices != 3 || facet.numberofholes != 0)
    {
      throw ComputeError("TetGen input facet " + std::to_string(f) + " is not a single triangle");
    }
    triangles.insert(triangles.end(), facet.polygonlist[0].vertexlist, facet.polygonlist[0].vertexlist + 3);
  }
  writer.Value(static_cast<std::int64_t>(in.numberoffacets));
  writer.Array(triangles.data(), static_cast<std::int64_t>(triangles.size()));
  writer.Value(static_cast<std::uint8_t>(in.facetmarkerlist ? 1 : 0));
  if (in.facetmarkerlist)
  {
    writer.Array(in.facetmarkerlist, in.numberoffacets);
  }
  writer.Finish();
}

std::string ReadTetGenInput(const std::string& path, tetgenio& in)
{
  Reader reader(path, InputKind);
  const std::uint32_t switchesLength = reader.Value<std::uint32_t>();
  if (switchesLength > MaximumSwitchesLength)
  {
    reader.Fail("is garbled (switches of " + std::to_string(switchesLength) + " characters)");
  }
  std::string switches(switchesLength, '\0');
  reader.Bytes(switches.data(), switchesLength);

  in.firstnumber = 0;
  in.numberofpoints = reader.Count(3 * sizeof(REAL), "point");
  in.pointlist = reader.NewArray<REAL>(3 * static_cast<std::int64_t>(in.numberofpoints));
  if (reader.Flag())
  {
    in.numberofpointmtrs = 1;
    in.pointmtrlist = reader.NewArray<REAL>(in.numberofpoints);
  }
  const int numberOfFacets = reader.Count(3 * sizeof(int), "facet");
  std::vector<int> triangles(3 * static_cast<size_t>(numberOfFacets));
  reader.Bytes(triangles.data(), triangles.size() * sizeof(int));
  reader.CheckIndices(triangles.data(), static_cast<std::int64_t>(triangles.size()), in.numberofpoints, "triangles");
  in.numberoffacets = numberOfFacets;
  in.facetlist = new tetgenio::facet[numberOfFacets > 0 ? numberOfFacets : 1];
  for (int f = 0; f < numberOfFacets; ++f)
  {
    SetTriangleFacet(in.facetlist[f], triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2]);
  }
  if (reader.Flag())
  {
    in.facetmarkerlist = reader.NewArray<int>(numberOfFacets);
  }
  reader.Finish();
  return switches;
}

void WriteTetGenOutput(const std::string& path, int status, const tetgenio& out)
{
  Writer writer(path, OutputKind);
  writer.Value(static_cast<std::int32_t>(status));
  const bool ok = status == 0;
  const std::int64_t points = ok && out.pointlist ? out.numberofpoints : 0;
  writer.Value(points);
  writer.Array(out.pointlist, 3 * points);
  if (ok && out.numberoftetrahedra > 0 && out.numberofcorners != 4)
  {
    throw ComputeError("TetGen returned tetrahedra with " + std::to_string(out.numberofcorners) + " corners");
  }
  const std::int64_t tetrahedra = ok && out.tetrahedronlist ? out.numberoftetrahedra : 0;
  writer.Value(tetrahedra);
  writer.Array(out.tetrahedronlist, 4 * tetrahedra);
  const std::int64_t faces = ok && out.trifacelist ? out.numberoftrifaces : 0;
  writer.Value(faces);
  writer.Array(out.trifacelist, 3 * faces);
  const bool hasMarkers = faces > 0 && out.trifacemarkerlist;
  writer.Value(static_cast<std::uint8_t>(hasMarkers ? 1 : 0));
  if (hasMarkers)
  {
    writer.Array(out.trifacemarkerlist, faces);
  }
  writer.Finish();
}

int ReadTetGenOutput(const std::string& path, tetgenio& out)
{
  Reader reader(path, OutputKind);
  const int status = reader.Value<std::int32_t>();
  out.firstnumber = 0;
  out.numberofpoints = reader.Count(3 * sizeof(REAL), "point");
  out.pointlist = reader.NewArray<REAL>(3 * static_cast<std::int64_t>(out.numberofpoints));
  out.numberofcorners = 4;
  out.numberoftetrahedra = reader.Count(4 * sizeof(int), "tetrahedron");
  out.tetrahedronlist = reader.NewArray<int>(4 * static_cast<std::int64_t>(out.numberoftetrahedra));
  reader.CheckIndices(out.tetrahedronlist, 4 * static_cast<std::int64_t>(out.numberoftetrahedra), out.numberofpoints,
    "tetrahedra");
  out.numberoftrifaces = reader.Count(3 * sizeof(int), "face");
  out.trifacelist = reader.NewArray<int>(3 * static_cast<std::int64_t>(out.numberoftrifaces));
  if (out.numberofpoints > 0) // TetGen -d lists the faces that cross without output points
  {
    reader.CheckIndices(out.trifacelist, 3 * static_cast<std::int64_t>(out.numberoftrifaces), out.numberofpoints,
      "faces");
  }
  if (reader.Flag())
  {
    out.trifacemarkerlist = reader.NewArray<int>(out.numberoftrifaces);
  }
  reader.Finish();
  if (status != 0 && (out.numberofpoints > 0 || out.numberoftetrahedra > 0))
  {
    reader.Fail("is garbled (a failed run with a mesh)");
  }
  return status;
}

} // namespace fc
