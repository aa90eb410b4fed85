#include "ReportPage.h"
#include "AtomicFile.h"
#include "CenterlineReader.h"
#include "Errors.h"
#include "Json.h"
#include "PathProfile.h"
#include "ReportRendering.h"
#include "SurfaceReader.h"
#include "TextFile.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <filesystem>

namespace fc {

namespace {
bool Exists(const std::string& path)
{
  std::error_code error;
  return std::filesystem::exists(std::filesystem::u8path(path), error);
}

vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  vtkNew<vtkCallbackCommand> silence;
  silence->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  reader->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->AddObserver(vtkCommand::WarningEvent, silence);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput() || reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    throw InputError(path + ": not a readable, non-empty VTK polydata file");
  }
  vtkSmartPointer<vtkPolyData> polyData = reader->GetOutput();
  return polyData;
}

std::string Escape(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string Format(double value, const char* format = "%.2f")
{
  if (!std::isfinite(value))
  {
    return "&ndash;";
  }
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

// RFC 4180 rows (quoted fields with "" escapes).
std::vector<std::vector<std::string>> ReadCsv(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  const std::string text = buffer.str();
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false, any = false;
  for (size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (quoted)
    {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') { field += '"'; ++i; }
      else if (c == '"') { quoted = false; }
      else { field += c; }
      continue;
    }
    if (c == '"') { quoted = true; any = true; }
    else if (c == ',') { rows.back().push_back(field); field.clear(); any = true; }
    else if (c == '\n' || c == '\r')
    {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') { ++i; }
      if (any || !field.empty()) { rows.back().push_back(field); rows.emplace_back(); }
      field.clear();
      any = false;
    }
    else { field += c; any = true; }
  }
  if (any || !field.empty()) { rows.back().push_back(field); }
  if (rows.back().empty()) { rows.pop_back(); }
  return rows;
}

double Number(const JsonValue* value)
{
  return value && value->IsNumber() ? value->AsNumber() : std::nan("");
}

// The stenosis extract measured for each outlet (tree.json "paths").
StenosisMeasurement StenosisFromTree(const JsonValue& tree, int outletId)
{
  StenosisMeasurement m;
  m.OutletId = outletId;
  const JsonValue* paths = tree.Find("paths");
  if (!paths || !paths->IsArray())
  {
    return m;
  }
  for (const JsonValue& path : paths->AsArray())
  {
    const JsonValue* id = path.Find("outlet_id");
    const JsonValue* s = path.Find("stenosis");
    if (!id || !id->IsNumber() || static_cast<int>(id->AsNumber()) != outletId || !s || !s->IsObject())
    {
      continue;
    }
    const JsonValue* valid = s->Find("valid");
    m.Valid = valid && valid->IsBool() && valid->AsBool();
    m.PercentDiameterReduction = Number(s->Find("percent_diameter_reduction"));
    m.MinimumRadius = Number(s->Find("minimum_radius_mm"));
    m.ReferenceRadius = Number(s->Find("reference_radius_mm"));
    m.ProximalReferenceRadius = Number(s->Find("proximal_reference_radius_mm"));
    m.DistalReferenceRadius = Number(s->Find("distal_reference_radius_mm"));
    m.Abscissa = Number(s->Find("abscissa_mm"));
    const JsonValue* array = s->Find("radius_array");
    m.RadiusArrayName = array && array->IsString() ? array->AsString() : std::string();
    m.Valid = m.Valid && std::isfinite(m.PercentDiameterReduction);
  }
  return m;
}
} // namespace

ReportFiles WriteReport(const std::string& extractFolder, const std::string& reportFolder, const ReportOptions& options)
{
  RequireRendering();
  const std::string in = extractFolder.empty() ? std::string(".") : extractFolder;
  const CenterlineResult result = ReadCenterlineFolder(in);
  const JsonValue tree = ReadJsonFile(in + "/tree.json");
  MakeDirectories(reportFolder);
  const std::string out = reportFolder + "/";
  const PictureSize size{ options.Width, options.Height };
  ReportFiles files;

  vtkSmartPointer<vtkPolyData> surface;
  if (Exists(in + "/surface.vtp"))
  {
    surface = ReadPolyData(in + "/surface.vtp");
  }
  else if (!options.SurfaceFile.empty())
  {
    surface = ReadSurface(options.SurfaceFile);
  }
  else
  {
    files.Skipped.push_back("the vessel surface in the 3D views: " + in +
      "/surface.vtp is absent and no --surface was given");
  }

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                     "<title>Centerline report</title>\n<style>\n"
                     "body { font-family: sans-serif; margin: 2em; color: #222; }\n"
                     "table { border-collapse: collapse; margin: 1em 0; font-size: 90%; }\n"
                     "td, th { border: 1px solid #bbb; padding: 3px 8px; text-align: right; }\n"
                     "th { background: #eee; } img { max-width: 100%; border: 1px solid #ddd; }\n"
                     ".severe { background: #f6c0c0; font-weight: bold; }\n</style>\n</head>\n<body>\n"
                     "<h1>Centerline report</h1>\n<p>Extract output: <code>" + Escape(in) + "</code>. " +
    std::to_string(result.Branches.size()) + " branches, " + std::to_string(result.Boundaries.size() - 1) +
    " outlets. Coordinates are the file coordinates of the input surface, mm.</p>\n";

  RenderCenterlineView(surface, result, out + "centerline.png", size);
  files.Written.push_back(out + "centerline.png");
  html += "<h2>Vessel and centerline</h2>\n<p>Centerline coloured by radius; the inlet (green) and outlets (blue) "
          "labelled.</p>\n<img src=\"centerline.png\" alt=\"3D view of the vessel and its centerline\">\n";

  html += "<h2>Isobaric surfaces</h2>\n";
  if (Exists(in + "/isobars.vtp"))
  {
    RenderIsobarView(ReadPolyData(in + "/isobars.vtp"), surface, out + "isobars.png", size);
    files.Written.push_back(out + "isobars.png");
    html += "<p>Surfaces of equal pressure of the simulated steady flow, coloured by pressure.</p>\n"
            "<img src=\"isobars.png\" alt=\"isobaric surfaces coloured by pressure\">\n";
  }
  else
  {
    files.Skipped.push_back("isobars.png: " + in + "/isobars.vtp is absent");
    html += "<p>Not shown: the extract output has no <code>isobars.vtp</code>.</p>\n";
  }

  html += "<h2>Stenosis along each path</h2>\n<p>Percent diameter reduction: " + Escape(StenosisDefinition) +
    ".</p>\n<table>\n<tr><th>Outlet</th><th>Path length (mm)</th><th>Diameter reduction (%)</th>"
    "<th>At (mm from the inlet)</th><th>Narrowest radius (mm)</th><th>Reference radius (mm)</th><th>Radius used</th></tr>\n";
  std::string plots;
  for (const PathProfile& path : BuildPathProfiles(result))
  {
    if (path.Points.size() < 2)
    {
      files.Skipped.push_back("radius plot of " + path.OutletName + ": no centerline reaches it");
      continue;
    }
    const StenosisMeasurement stenosis = StenosisFromTree(tree, path.OutletId);
    const std::string png = "radius-" + std::to_string(path.OutletId) + ".png";
    RenderRadiusPlot(path, stenosis, out + png);
    files.Written.push_back(out + png);
    const bool severe = stenosis.Valid && stenosis.PercentDiameterReduction >= 50;
    html += "<tr><td>" + Escape(path.OutletName) + "</td><td>" + Format(path.Length(), "%.1f") + "</td><td" +
      (severe ? " class=\"severe\"" : "") + ">" + (stenosis.Valid ? Format(stenosis.PercentDiameterReduction, "%.0f") : "&ndash;") +
      "</td><td>" + Format(stenosis.Abscissa, "%.1f") + "</td><td>" + Format(stenosis.MinimumRadius) + "</td><td>" +
      Format(stenosis.ReferenceRadius) + "</td><td>" + Escape(stenosis.RadiusArrayName) + "</td></tr>\n";
    plots += "<h3>Path to " + Escape(path.OutletName) + "</h3>\n<img src=\"" + png + "\" alt=\"radius against arc length to " +
      Escape(path.OutletName) + "\">\n";
  }
  html += "</table>\n" + plots;

  const JsonValue* bifurcations = tree.Find("bifurcations");
  if (bifurcations && bifurcations->IsArray() && bifurcations->Size() > 0)
  {
    html += "<h2>Bifurcations</h2>\n<table>\n<tr><th>Parent branch</th><th>Daughter branches</th>"
            "<th>Daughter&ndash;parent angles (&deg;)</th><th>Angles between daughters (&deg;)</th></tr>\n";
    for (const JsonValue& b : bifurcations->AsArray())
    {
      std::string daughters, parentAngles, pairAngles;
      if (const JsonValue* d = b.Find("daughters"))
        for (const JsonValue& v : d->AsArray()) daughters += (daughters.empty() ? "" : ", ") + Format(Number(&v), "%.0f");
      if (const JsonValue* a = b.Find("daughter_parent_angles_deg"))
        for (const JsonValue& v : a->AsArray()) parentAngles += (parentAngles.empty() ? "" : ", ") + Format(Number(&v), "%.1f");
      if (const JsonValue* p = b.Find("daughter_pair_angles"))
        for (const JsonValue& v : p->AsArray()) pairAngles += (pairAngles.empty() ? "" : ", ") + Format(Number(v.Find("angle_deg")), "%.1f");
      html += "<tr><td>" + Format(Number(b.Find("parent")), "%.0f") + "</td><td>" + daughters + "</td><td>" + parentAngles +
        "</td><td>" + pairAngles + "</td></tr>\n";
    }
    html += "</table>\n";
  }

  html += "<h2>Branch measurements</h2>\n";
  if (Exists(in + "/measurements.csv"))
  {
    const std::vector<std::vector<std::string>> rows = ReadCsv(in + "/measurements.csv");
    html += "<p>From <code>measurements.csv</code>; curvature and torsion away from the branch ends.</p>\n<table>\n";
    for (size_t r = 0; r < rows.size(); ++r)
    {
      html += "<tr>";
      for (const std::string& cell : rows[r])
      {
        std::string shown = cell;
        char* end = nullptr;
        const double value = std::strtod(cell.c_str(), &end);
        if (r > 0 && !cell.empty() && end && *end == '\0' && cell.find('.') != std::string::npos)
        {
          shown = Format(value, std::fabs(value) < 0.1 ? "%.4f" : "%.2f");
        }
        html += (r == 0 ? "<th>" : "<td>") + (r > 0 && shown.find("&") == 0 ? shown : Escape(shown)) + (r == 0 ? "</th>" : "</td>");
      }
      html += "</tr>\n";
    }
    html += "</table>\n";
  }
  else
  {
    files.Skipped.push_back("the measurements table: " + in + "/measurements.csv is absent");
    html += "<p>Not shown: the extract output has no <code>measurements.csv</code>.</p>\n";
  }
  if (!files.Skipped.empty())
  {
    html += "<h2>Left out</h2>\n<ul>\n";
    for (const std::string& why : files.Skipped) { html += "<li>" + Escape(why) + "</li>\n"; }
    html += "</ul>\n";
  }
  html += "</body>\n</html>\n";
  WriteTextFile(html, out + "index.html");
  files.Written.push_back(out + "index.html");
  return files;
}

} // namespace fc
