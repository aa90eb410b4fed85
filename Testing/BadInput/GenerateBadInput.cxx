// Writes the bad-input corpus of the reliability tests into one folder.
//
//   GenerateBadInput OUTDIR
//
// Every case is derived from one small straight tube (radius 2 mm, length
// 20 mm along +z, inlet cap centred at the origin, outlet at z = 20), so the
// test list can pass the same --inlet/--outlet to all surface cases. The tiny
// hand-written files (empty, garbage, truncated text) sit beside this source.
#include "TubePhantoms.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string Folder;

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* surface)
{
  vtkNew<vtkPolyData> geometry;
  geometry->SetPoints(surface->GetPoints());
  geometry->SetPolys(surface->GetPolys());
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(geometry);
  return copy;
}

void WriteStl(vtkPolyData* surface, const std::string& name, bool binary = true)
{
  vtkNew<vtkSTLWriter> writer;
  writer->SetFileName((Folder + "/" + name).c_str());
  writer->SetInputData(surface);
  if (binary)
  {
    writer->SetFileTypeToBinary();
  }
  else
  {
    writer->SetFileTypeToASCII();
  }
  if (writer->Write() != 1)
  {
    throw std::runtime_error("cannot write " + name);
  }
}

void WriteVtp(vtkPolyData* surface, const std::string& name, bool ascii = false)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName((Folder + "/" + name).c_str());
  writer->SetInputData(surface);
  if (ascii)
  {
    writer->SetDataModeToAscii();
  }
  else
  {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
  }
  if (writer->Write() != 1)
  {
    throw std::runtime_error("cannot write " + name);
  }
}

std::string ReadBytes(const std::string& name)
{
  std::ifstream in(Folder + "/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteBytes(const std::string& name, const std::string& bytes)
{
  std::ofstream out(Folder + "/" + name, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out)
  {
    throw std::runtime_error("cannot write " + name);
  }
}

// A copy of a file cut to fraction of its length.
void Truncate(const std::string& from, const std::string& to, double fraction)
{
  const std::string bytes = ReadBytes(from);
  WriteBytes(to, bytes.substr(0, static_cast<size_t>(fraction * static_cast<double>(bytes.size()))));
}

void AddTriangle(vtkPolyData* surface, vtkIdType a, vtkIdType b, vtkIdType c)
{
  const vtkIdType ids[3] = { a, b, c };
  surface->GetPolys()->InsertNextCell(3, ids);
}

// Appends a translated copy of source's triangles to target.
void AppendTranslated(vtkPolyData* target, vtkPolyData* source, double dx)
{
  const vtkIdType offset = target->GetNumberOfPoints();
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    double p[3];
    source->GetPoint(i, p);
    target->GetPoints()->InsertNextPoint(p[0] + dx, p[1], p[2]);
  }
  vtkIdType npts;
  const vtkIdType* pts;
  vtkCellArray* polys = source->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    AddTriangle(target, pts[0] + offset, pts[1] + offset, pts[2] + offset);
  }
}

// Raw NRRD: a text header and uint8 voxels (one 0/1 label map).
void WriteLabelNrrd(const std::string& name, int nx, int ny, int nz, const std::vector<unsigned char>& voxels,
  const std::string& segmentName, size_t keepBytes = std::string::npos)
{
  std::ostringstream header;
  header << "NRRD0004\n"
         << "type: unsigned char\n"
         << "dimension: 3\n"
         << "space: left-posterior-superior\n"
         << "sizes: " << nx << " " << ny << " " << nz << "\n"
         << "space directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)\n"
         << "kinds: domain domain domain\n"
         << "encoding: raw\n"
         << "space origin: (0,0,0)\n"
         << "Segment0_ID:=Segment_1\n"
         << "Segment0_Name:=" << segmentName << "\n"
         << "Segment0_LabelValue:=1\n"
         << "Segment0_Layer:=0\n"
         << "Segment0_Extent:=0 " << nx - 1 << " 0 " << ny - 1 << " 0 " << nz - 1 << "\n"
         << "\n";
  std::string bytes = header.str() + std::string(voxels.begin(), voxels.end());
  if (keepBytes != std::string::npos)
  {
    bytes.resize(keepBytes);
  }
  WriteBytes(name, bytes);
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::cerr << "usage: GenerateBadInput OUTDIR\n";
    return 1;
  }
  Folder = argv[1];
  try
  {
    const fc::Phantom tube = fc::MakeStraightTube(2.0, 20.0, 16);
    vtkPolyData* base = tube.ClosedSurface;
    const vtkIdType numberOfPoints = base->GetNumberOfPoints();

    // A good reference copy, for the endpoint cases and the tests that must pass.
    WriteStl(base, "tube.stl");

    // Truncated files: binary and ASCII STL, ASCII and raw appended VTP.
    WriteStl(base, "full-ascii.stl.tmp", false);
    Truncate("tube.stl", "truncated-binary.stl", 0.5);
    Truncate("full-ascii.stl.tmp", "truncated-ascii.stl", 0.6);
    std::remove((Folder + "/full-ascii.stl.tmp").c_str());
    WriteVtp(base, "full-ascii.vtp.tmp", true);
    Truncate("full-ascii.vtp.tmp", "truncated-ascii.vtp", 0.5);
    std::remove((Folder + "/full-ascii.vtp.tmp").c_str());
    WriteVtp(base, "full-appended.vtp.tmp");
    Truncate("full-appended.vtp.tmp", "truncated-appended.vtp", 0.8);
    std::remove((Folder + "/full-appended.vtp.tmp").c_str());

    // Non-finite coordinates (VTP keeps doubles exactly; STL floats too).
    {
      auto surface = Copy(base);
      surface->GetPoints()->SetPoint(numberOfPoints / 2, std::nan(""), 1.0, 10.0);
      WriteVtp(surface, "nan-coordinate.vtp");
      surface->GetPoints()->SetPoint(numberOfPoints / 2, 2.0, std::numeric_limits<double>::infinity(), 10.0);
      WriteStl(surface, "infinite-coordinate.stl");
    }

    // Huge coordinates: one vertex thrown to 1e30, and the whole tube at 1e30.
    {
      auto surface = Copy(base);
      surface->GetPoints()->SetPoint(numberOfPoints / 2, 1e30, 0.0, 10.0);
      WriteVtp(surface, "huge-vertex.vtp");
      auto shifted = Copy(base);
      for (vtkIdType i = 0; i < numberOfPoints; ++i)
      {
        double p[3];
        shifted->GetPoint(i, p);
        shifted->GetPoints()->SetPoint(i, p[0] + 1e30, p[1], p[2]);
      }
      WriteVtp(shifted, "huge-coordinates.vtp");
    }

    // Only zero-area triangles: every vertex flattened onto the axis.
    {
      auto surface = Copy(base);
      for (vtkIdType i = 0; i < numberOfPoints; ++i)
      {
        double p[3];
        surface->GetPoint(i, p);
        surface->GetPoints()->SetPoint(i, 0.0, 0.0, p[2]);
      }
      WriteStl(surface, "zero-area-triangles.stl");
    }

    // Self-intersecting: the +x half of the wall between z = 6 and 14 is
    // pushed through the opposite wall.
    {
      auto surface = Copy(base);
      for (vtkIdType i = 0; i < numberOfPoints; ++i)
      {
        double p[3];
        surface->GetPoint(i, p);
        if (p[0] > 0.1 && p[2] > 6 && p[2] < 14)
        {
          surface->GetPoints()->SetPoint(i, p[0] - 6.0, p[1], p[2]);
        }
      }
      WriteStl(surface, "self-intersecting.stl");
    }

    // Non-manifold: a fin triangle on an existing wall edge (three triangles share it).
    {
      auto surface = Copy(base);
      vtkIdType npts;
      const vtkIdType* pts;
      vtkIdType a = -1, b = -1;
      vtkCellArray* polys = surface->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
      {
        double pa[3], pb[3];
        surface->GetPoint(pts[0], pa);
        surface->GetPoint(pts[1], pb);
        if (pa[2] > 8 && pa[2] < 12 && pb[2] > 8 && pb[2] < 12)
        {
          a = pts[0];
          b = pts[1];
          break;
        }
      }
      double pa[3];
      surface->GetPoint(a, pa);
      const vtkIdType tip = surface->GetPoints()->InsertNextPoint(pa[0] * 3, pa[1] * 3, pa[2]);
      AddTriangle(surface, a, b, tip);
      WriteStl(surface, "non-manifold.stl");
    }

    // Two separate closed tubes in one file.
    {
      auto surface = Copy(base);
      AppendTranslated(surface, base, 10.0);
      WriteStl(surface, "two-components.stl");
    }

    // Holes in the wall: a few triangles in the middle removed (closed with
    // a note, not bad input), and a gash across half the vessel (an open rim
    // across the vessel that no endpoint is near: bad input).
    for (const bool gash : { false, true })
    {
      auto surface = Copy(base);
      vtkNew<vtkCellArray> kept;
      vtkIdType npts;
      const vtkIdType* pts;
      int removed = 0;
      vtkCellArray* polys = surface->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
      {
        double p[3];
        surface->GetPoint(pts[0], p);
        if ((gash || removed < 4) && p[2] > 9 && p[2] < 11 && p[0] > 0)
        {
          ++removed;
          continue;
        }
        kept->InsertNextCell(npts, pts);
      }
      surface->SetPolys(kept);
      WriteStl(surface, gash ? "hole-in-wall.stl" : "small-hole-in-wall.stl");
    }

    // Segmentations (label maps, 0.5 mm voxels).
    {
      const int n = 12;
      std::vector<unsigned char> single(n * n * n, 0);
      single[(n / 2 * n + n / 2) * n + n / 2] = 1;
      WriteLabelNrrd("one-voxel.seg.nrrd", n, n, n, single, "Vessel");
      std::vector<unsigned char> column(n * n * n, 0);
      for (int k = 0; k < n; ++k)
      {
        for (int j = 4; j < 8; ++j)
        {
          for (int i = 4; i < 8; ++i)
          {
            column[(k * n + j) * n + i] = 1;
          }
        }
      }
      WriteLabelNrrd("odd-name.seg.nrrd", n, n, n, column, "Vessel; \"left\" = 1 \xc3\xa9 \\ /");
      WriteLabelNrrd("truncated.seg.nrrd", n, n, n, column, "Vessel", 400);
    }
  }
  catch (const std::exception& error)
  {
    std::cerr << "GenerateBadInput: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
