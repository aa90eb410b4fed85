#include "MarkupsFcsv.h"
#include "Csv.h"
#include "Errors.h"

#include <cmath>
#include <cstdlib>

namespace fc {

namespace {

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

} // namespace

std::vector<MarkupsControlPoint> ReadPointListFcsv(const std::string& path)
{
  const CsvText csv = ReadCsvFile(path);
  bool ras = true; // Slicer's default before it wrote the coordinate system
  for (const CsvRecord& comment : csv.Comments)
  {
    const std::string& line = comment.Fields.front();
    const size_t at = line.find("CoordinateSystem");
    if (at != std::string::npos)
    {
      const size_t equals = line.find('=', at);
      const std::string value = equals == std::string::npos ? std::string() : line.substr(equals + 1);
      ras = value.find("LPS") == std::string::npos && value.find('1') == std::string::npos;
    }
  }
  std::vector<MarkupsControlPoint> points;
  for (const CsvRecord& record : csv.Records)
  {
    const std::vector<std::string>& fields = record.Fields;
    MarkupsControlPoint point;
    double x = 0, y = 0, z = 0;
    if (fields.size() < 4 || !ParseDouble(fields[1], x) || !ParseDouble(fields[2], y) || !ParseDouble(fields[3], z))
    {
      throw InputError(path + ", line " + std::to_string(record.Line) + ": not a point list row (id,x,y,z,...)");
    }
    point.Position = ras ? Eigen::Vector3d(-x, -y, z) : Eigen::Vector3d(x, y, z);
    point.Selected = fields.size() <= 9 || fields[9] != "0";
    point.Label = fields.size() > 11 ? fields[11] : std::string();
    point.Description = fields.size() > 12 ? fields[12] : std::string();
    points.push_back(point);
  }
  if (points.empty())
  {
    throw InputError(path + ": the point list holds no points");
  }
  return points;
}

} // namespace fc
