#include "MarkupsFcsv.h"
#include "Errors.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fc {

namespace {

std::vector<std::string> SplitCsvLine(const std::string& line)
{
  // Slicer quotes a field holding a comma; quotes inside are doubled.
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i)
  {
    const char c = line[i];
    if (c == '"')
    {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"')
      {
        fields.back() += '"';
        ++i;
      }
      else
      {
        quoted = !quoted;
      }
    }
    else if (c == ',' && !quoted)
    {
      fields.emplace_back();
    }
    else if (c != '\r')
    {
      fields.back() += c;
    }
  }
  return fields;
}

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

} // namespace

std::vector<MarkupsControlPoint> ReadPointListFcsv(const std::string& path)
{
  std::ifstream stream(path);
  if (!stream)
  {
    throw InputError(path + ": cannot be read");
  }
  bool ras = true; // Slicer's default before it wrote the coordinate system
  std::vector<MarkupsControlPoint> points;
  std::string line;
  int number = 0;
  while (std::getline(stream, line))
  {
    ++number;
    if (line.empty() || line == "\r")
    {
      continue;
    }
    if (line[0] == '#')
    {
      const size_t at = line.find("CoordinateSystem");
      if (at != std::string::npos)
      {
        const std::string value = line.substr(line.find('=', at) == std::string::npos ? line.size() : line.find('=', at) + 1);
        ras = value.find("LPS") == std::string::npos && value.find('1') == std::string::npos;
      }
      continue;
    }
    const std::vector<std::string> fields = SplitCsvLine(line);
    MarkupsControlPoint point;
    double x = 0, y = 0, z = 0;
    if (fields.size() < 4 || !ParseDouble(fields[1], x) || !ParseDouble(fields[2], y) || !ParseDouble(fields[3], z))
    {
      throw InputError(path + ", line " + std::to_string(number) + ": not a point list row (id,x,y,z,...)");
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
