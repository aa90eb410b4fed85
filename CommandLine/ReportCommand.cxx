// flowcenterline report OUTDIR -o REPORTDIR [--surface FILE] [--size WxH]
// Pictures and an HTML page of what extract wrote in OUTDIR.
#include "Commands.h"
#include "Errors.h"
#ifdef FLOWCENTERLINE_HAVE_REPORT
#include "ReportPage.h"
#endif

#include <cstdio>
#include <cstring>
#include <string>

namespace fc {

namespace {
const char* const ReportUsage =
  "usage: flowcenterline report OUTDIR -o REPORTDIR [--surface FILE] [--size WIDTHxHEIGHT]\n\n"
  "Renders off screen, from what extract wrote in OUTDIR, into REPORTDIR:\n"
  "  centerline.png      the vessel surface with the centerline coloured by radius, endpoints labelled\n"
  "  isobars.png         isobaric surfaces coloured by pressure (when OUTDIR has isobars.vtp)\n"
  "  radius-N.png        radius against arc length along the path to outlet N, the stenosis marked\n"
  "  index.html          the pictures with the stenosis, bifurcation and branch measurement tables\n"
  "The surface is OUTDIR/surface.vtp, else --surface FILE (STL, VTP, OBJ, PLY). This VTK renders\n"
  "through X: on a machine without a screen run under xvfb-run -a.\n";
} // namespace

int RunReportCommand(int argc, char** argv)
{
  std::string folder, output;
#ifdef FLOWCENTERLINE_HAVE_REPORT
  ReportOptions options;
#endif
  for (int i = 2; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h")
    {
      std::printf("%s", ReportUsage);
      return 0;
    }
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        throw InputError(argument + " needs a value");
      }
      return argv[++i];
    };
    if (argument == "-o" || argument == "--output") output = value();
#ifdef FLOWCENTERLINE_HAVE_REPORT
    else if (argument == "--surface") options.SurfaceFile = value();
    else if (argument == "--size")
    {
      const std::string size = value();
      int width = 0, height = 0;
      char extra = 0;
      if (std::sscanf(size.c_str(), "%dx%d%c", &width, &height, &extra) != 2 || width < 64 || height < 64 ||
        width > 8192 || height > 8192)
      {
        throw InputError("--size: '" + size + "' is not WIDTHxHEIGHT in pixels (64 to 8192)");
      }
      options.Width = width;
      options.Height = height;
    }
#endif
    else if (argument.size() > 1 && argument[0] == '-') throw InputError("report: unknown option " + argument + " (see --help)");
    else if (folder.empty()) folder = argument;
    else throw InputError("report: give one extract output folder (got '" + folder + "' and '" + argument + "')");
  }
  if (folder.empty() || output.empty())
  {
    std::fprintf(stderr, "%s", ReportUsage);
    throw InputError(folder.empty() ? "report: give the extract output folder" : "report: give the report folder with -o REPORTDIR");
  }
#ifdef FLOWCENTERLINE_HAVE_REPORT
  const ReportFiles files = WriteReport(folder, output, options);
  for (const std::string& path : files.Written)
  {
    std::fprintf(stderr, "wrote %s\n", path.c_str());
  }
  for (const std::string& why : files.Skipped)
  {
    std::fprintf(stderr, "left out %s\n", why.c_str());
  }
  return 0;
#else
  throw ComputeError("report: this build has no VTK rendering modules (RenderingOpenGL2, ChartsCore, ...)");
#endif
}

} // namespace fc
