// flowcenterline report on a real pipeline run: the stenosis phantom through
// the whole pipeline (coarse mesh), written as extract writes it plus
// surface.vtp and isobars.vtp, then rendered off screen. Checks every picture
// exists, has the expected size and is not blank, and the page shows them
// with the tables; without isobars.vtp that picture is left out and said so.
// Needs an X display (CTest runs it under xvfb-run -a when available): 77 otherwise.
#include "CenterlineOutputs.h"
#include "CenterlinePolyData.h"
#include "FlowCenterlinePipeline.h"
#include "IsobarOutput.h"
#include "ReportPage.h"
#include "ReportRendering.h"
#include "TubePhantoms.h"
#include "PictureCheck.h"
#include "TestingMacros.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using fctest::CheckPicture;

namespace {
std::string ReadText(const std::string& path)
{
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}
} // namespace

int main()
{
  if (!fc::RenderingAvailable())
  {
    std::printf("SKIPPED: no X display for VTK's off-screen rendering (run under xvfb-run -a)\n");
    return 77;
  }
  const fc::Phantom phantom = fc::MakeStenosisTube(2.0, 30.0, 0.7, 8.0, 24);
  fc::PipelineParameters parameters;
  parameters.Endpoints = phantom.Endpoints;
  parameters.Mesh.CellsAcrossDiameter = 6;
  parameters.Mesh.CheckSelfIntersections = false;
  fc::FlowCenterlinePipeline pipeline;
  const fc::PipelineResult result = pipeline.Run(phantom.ClosedSurface, parameters);

  const std::string extract = fctest::OutputFile("report-extract");
  fc::WriteCenterlineOutputs(result.Centerline, result.Measurements, extract);
  fc::WritePolyDataFile(result.Capped.Surface, extract + "/surface.vtp");
  fc::WriteIsobarSurfaces(result.Mesh, result.Flow.Pressure, extract + "/isobars.vtp");

  const std::string report = fctest::OutputFile("report");
  const fc::ReportFiles files = fc::WriteReport(extract, report);
  for (const std::string& why : files.Skipped) { std::printf("left out: %s\n", why.c_str()); }
  FC_CHECK(files.Skipped.empty());
  FC_CHECK(files.Written.size() == 4);
  FC_CHECK(CheckPicture(report + "/centerline.png", 1200, 900));
  FC_CHECK(CheckPicture(report + "/isobars.png", 1200, 900));
  FC_CHECK(CheckPicture(report + "/radius-2.png", 1000, 500));
  const std::string html = ReadText(report + "/index.html");
  for (const char* expected : { "<img src=\"centerline.png\"", "<img src=\"isobars.png\"", "<img src=\"radius-2.png\"",
         "Diameter reduction (%)", "length_mm", "</html>" })
  {
    if (html.find(expected) == std::string::npos)
    {
      std::fprintf(stderr, "index.html lacks %s\n", expected);
      return EXIT_FAILURE;
    }
  }

  // Without isobars.vtp (nor surface.vtp): the isobar picture is left out and the page says so.
  std::remove((extract + "/isobars.vtp").c_str());
  std::remove((extract + "/surface.vtp").c_str());
  fc::ReportOptions small;
  small.Width = 640;
  small.Height = 480;
  const fc::ReportFiles without = fc::WriteReport(extract, report + "-without-isobars", small);
  FC_CHECK(without.Skipped.size() == 2);
  FC_CHECK(!fctest::FileExists(report + "-without-isobars/isobars.png"));
  FC_CHECK(CheckPicture(report + "-without-isobars/centerline.png", 640, 480));
  FC_CHECK(ReadText(report + "-without-isobars/index.html").find("no <code>isobars.vtp</code>") != std::string::npos);
  return EXIT_SUCCESS;
}
