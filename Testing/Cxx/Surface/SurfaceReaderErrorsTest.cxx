// Each unreadable input gives an fc::InputError that names the file and the
// problem.
#include "Errors.h"
#include "SurfaceReader.h"
#include "TestingMacros.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace {

std::string ErrorOf(const std::string& path)
{
  return fctest::ErrorMessage<fc::InputError>([&] { fc::ReadSurface(path); });
}

using fctest::Contains;

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

} // namespace

int main()
{
  const std::string missing = fctest::OutputFile("no-such-surface.stl");
  std::string message = ErrorOf(missing);
  FC_CHECK(Contains(message, missing) && Contains(message, "does not exist"));

  const std::string empty = fctest::OutputFile("empty.vtp");
  WriteText(empty, "");
  message = ErrorOf(empty);
  FC_CHECK(Contains(message, empty) && Contains(message, "empty"));

  const std::string unknown = fctest::OutputFile("surface.xyz");
  WriteText(unknown, "1 2 3\n");
  message = ErrorOf(unknown);
  FC_CHECK(Contains(message, unknown) && Contains(message, "unknown extension '.xyz'"));

  message = ErrorOf(fctest::OutputFile(""));
  FC_CHECK(Contains(message, "folder"));

  // Real files cut short, and garbage.
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkNew<vtkSTLWriter> stl;
  stl->SetInputData(sphere->GetOutput());
  const std::string binary = fctest::OutputFile("whole-binary.stl");
  stl->SetFileName(binary.c_str());
  stl->SetFileTypeToBinary();
  stl->Write();
  const std::string binaryText = ReadText(binary);
  const std::string truncatedBinary = fctest::OutputFile("truncated-binary.stl");
  WriteText(truncatedBinary, binaryText.substr(0, binaryText.size() / 2));
  message = ErrorOf(truncatedBinary);
  FC_CHECK(Contains(message, truncatedBinary) && Contains(message, "could not be read as STL"));

  const std::string ascii = fctest::OutputFile("whole-ascii.stl");
  stl->SetFileName(ascii.c_str());
  stl->SetFileTypeToASCII();
  stl->Write();
  const std::string asciiText = ReadText(ascii);
  const std::string truncatedAscii = fctest::OutputFile("truncated-ascii.stl");
  WriteText(truncatedAscii, asciiText.substr(0, asciiText.size() / 2));
  message = ErrorOf(truncatedAscii);
  FC_CHECK(Contains(message, truncatedAscii) && Contains(message, "STL"));

  vtkNew<vtkXMLPolyDataWriter> vtp;
  vtp->SetInputData(sphere->GetOutput());
  const std::string wholeVtp = fctest::OutputFile("whole.vtp");
  vtp->SetFileName(wholeVtp.c_str());
  vtp->SetDataModeToAscii();
  vtp->Write();
  const std::string vtpText = ReadText(wholeVtp);
  const std::string truncatedVtp = fctest::OutputFile("truncated.vtp");
  WriteText(truncatedVtp, vtpText.substr(0, vtpText.size() / 2));
  message = ErrorOf(truncatedVtp);
  FC_CHECK(Contains(message, truncatedVtp) && Contains(message, "could not be read as VTP"));

  const std::string garbagePly = fctest::OutputFile("garbage.ply");
  WriteText(garbagePly, "this is not a PLY file\n");
  message = ErrorOf(garbagePly);
  FC_CHECK(Contains(message, garbagePly) && Contains(message, "PLY"));

  const std::string garbageVtp = fctest::OutputFile("garbage.vtp");
  WriteText(garbageVtp, "<?xml version=\"1.0\"?>\n<NotVTK>\n");
  message = ErrorOf(garbageVtp);
  FC_CHECK(Contains(message, garbageVtp) && Contains(message, "VTP"));

  const std::string garbageObj = fctest::OutputFile("garbage.obj");
  WriteText(garbageObj, "just some words\nand more\n");
  message = ErrorOf(garbageObj);
  FC_CHECK(Contains(message, garbageObj));

  // Only lines: no triangles.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(1, 1, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[3] = { 0, 1, 2 };
  lines->InsertNextCell(3, line);
  vtkNew<vtkPolyData> polyline;
  polyline->SetPoints(points);
  polyline->SetLines(lines);
  const std::string linesVtp = fctest::OutputFile("lines.vtp");
  vtp->SetInputData(polyline);
  vtp->SetFileName(linesVtp.c_str());
  vtp->Write();
  message = ErrorOf(linesVtp);
  FC_CHECK(Contains(message, linesVtp) && Contains(message, "no triangles"));

  // A NaN coordinate.
  vtkNew<vtkPolyData> withNaN;
  withNaN->DeepCopy(sphere->GetOutput());
  withNaN->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0, 0);
  const std::string nanVtp = fctest::OutputFile("nan.vtp");
  vtp->SetInputData(withNaN);
  vtp->SetFileName(nanVtp.c_str());
  vtp->Write();
  message = ErrorOf(nanVtp);
  FC_CHECK(Contains(message, nanVtp) && Contains(message, "NaN or infinite"));

  // Every triangle degenerate.
  vtkNew<vtkCellArray> flat;
  flat->InsertNextCell(3, line);
  vtkNew<vtkPolyData> collinear;
  vtkNew<vtkPoints> collinearPoints;
  collinearPoints->InsertNextPoint(0, 0, 0);
  collinearPoints->InsertNextPoint(1, 0, 0);
  collinearPoints->InsertNextPoint(2, 0, 0);
  collinear->SetPoints(collinearPoints);
  collinear->SetPolys(flat);
  FC_CHECK_THROWS((fc::PrepareSurface(collinear, "collinear")), fc::InputError);
  return EXIT_SUCCESS;
}
