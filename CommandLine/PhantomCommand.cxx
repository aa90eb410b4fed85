// flowcenterline phantom NAME -o FILE: writes one of the project's tubes with
// an analytic centerline, and prints the --inlet/--outlet options for it.
#include "AtomicFile.h"
#include "Commands.h"
#include "Errors.h"
#include "NamedPhantoms.h"
#include "VtkXmlFile.h"

#include <vtkNew.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace fc {

int RunPhantomCommand(int argc, char** argv)
{
  if (argc < 3 || !std::strcmp(argv[2], "--help") || !std::strcmp(argv[2], "-h"))
  {
    std::printf("usage: flowcenterline phantom NAME -o FILE.stl|FILE.vtp\n\n"
                "Writes a vessel phantom with an analytic centerline (millimetres) and prints the\n"
                "endpoint options to pass to extract. NAME: straight, torus, helix, stenosis, y, trifurcation.\n");
    return argc < 3 ? 1 : 0;
  }
  std::string output;
  for (int i = 3; i < argc; ++i)
  {
    if ((!std::strcmp(argv[i], "-o") || !std::strcmp(argv[i], "--output")) && i + 1 < argc)
    {
      output = argv[++i];
    }
    else
    {
      throw InputError(std::string("phantom: unknown option ") + argv[i]);
    }
  }
  if (output.empty())
  {
    throw InputError("phantom: give the output file with -o FILE.stl");
  }
  const Phantom phantom = MakeNamedPhantom(argv[2]);
  if (output.size() > 4 && output.substr(output.size() - 4) == ".stl")
  {
    RequireWritableFolder(output);
    AtomicFile file(output);
    vtkNew<vtkSTLWriter> writer;
    writer->SetFileName(file.TemporaryPath().c_str());
    writer->SetInputData(phantom.ClosedSurface);
    writer->SetFileTypeToBinary();
    if (writer->Write() != 1)
    {
      throw InputError(output + ": the phantom could not be written");
    }
    file.Commit();
  }
  else
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    WriteVtkXmlFile(writer, phantom.ClosedSurface, output);
  }
  for (size_t i = 0; i < phantom.Endpoints.size(); ++i)
  {
    const Eigen::Vector3d& p = phantom.Endpoints[i];
    std::printf("%s %.6g,%.6g,%.6g%s", i == 0 ? "--inlet" : "--outlet", p.x(), p.y(), p.z(),
      i + 1 < phantom.Endpoints.size() ? " " : "\n");
  }
  return 0;
}

} // namespace fc
