#pragma once
// Reads back what `flowcenterline extract` wrote, so that later commands
// (path, report) work from the output folder without re-running the flow:
// the branches from centerline.vtp, the boundaries from tree.json.
#include "CenterlineResult.h"

#include <string>

namespace fc {

// centerlineVtp: a centerline.vtp (cell arrays BranchId, ParentBranchId,
// EndBoundaryId; point arrays Radius, EquivalentRadius, Pressure, Abscissa
// when present). treeJson: its tree.json (boundaries). Throws InputError
// naming the file when either is missing or is not what extract writes.
CenterlineResult ReadCenterlineResult(const std::string& centerlineVtp, const std::string& treeJson);
// The same from an extract output folder (folder/centerline.vtp, folder/tree.json).
CenterlineResult ReadCenterlineFolder(const std::string& folder);

} // namespace fc
