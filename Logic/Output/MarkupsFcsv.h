#pragma once
// Slicer's older point-list format, .fcsv: what Slicer writes for a CLI
// module's point-list parameter unless the module asks for .mrk.json.
//   # Markups fiducial file version = 5.2
//   # CoordinateSystem = LPS        (or RAS, or 0 = RAS / 1 = LPS in older files)
//   # columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID
//   vtkMRMLMarkupsFiducialNode_0,-1.5,2,3,0,0,0,1,1,1,0,F-1,,
#include "Markups.h"

#include <string>
#include <vector>

namespace fc {

// Control points in LPS millimetres (RAS files have x and y negated); `sel`
// is the selected flag. Throws InputError naming path and the line on a
// malformed file.
std::vector<MarkupsControlPoint> ReadPointListFcsv(const std::string& path);

} // namespace fc
