#include "TreeBuilding.h"
#include "DisjointSets.h"
#include "TetFaces.h"

#include "Errors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace fc {

void ValidateTreeParameters(const TreeParameters& p)
{
  auto require = [](bool ok, const std::string& message) {
    if (!ok)
    {
      throw InputError("centerline tree: " + message);
    }
  };
  require(std::isfinite(p.LinkRadiusFactor) && p.LinkRadiusFactor > 0 && p.LinkRadiusFactor <= 100,
    "the link radius factor (R' / radius) must be in (0, 100], got " + std::to_string(p.LinkRadiusFactor));
  require(std::isfinite(p.OutletReachFactor) && p.OutletReachFactor > 0 && p.OutletReachFactor <= 100,
    "the outlet reach factor must be in (0, 100], got " + std::to_string(p.OutletReachFactor));
  require(std::isfinite(p.ThinningAngleDegrees) && p.ThinningAngleDegrees > 0 && p.ThinningAngleDegrees <= 180,
    "the thinning angle Thres1 must be in (0, 180] degrees, got " + std::to_string(p.ThinningAngleDegrees));
  require(std::isfinite(p.JunctionBackoffFactor) && p.JunctionBackoffFactor >= 0 && p.JunctionBackoffFactor <= 10,
    "the junction back-off factor must be in [0, 10] radii, got " + std::to_string(p.JunctionBackoffFactor));
  require(std::isfinite(p.JunctionMergeFactor) && p.JunctionMergeFactor >= 0 && p.JunctionMergeFactor <= 10,
    "the junction merge factor must be in [0, 10] radii, got " + std::to_string(p.JunctionMergeFactor));
  require(std::isfinite(p.CapPocketRadiusFactor) && p.CapPocketRadiusFactor >= 0 && p.CapPocketRadiusFactor <= 1,
    "the cap pocket radius factor must be in [0, 1], got " + std::to_string(p.CapPocketRadiusFactor));
  require(std::isfinite(p.MinimumRadiusPerCellSize) && p.MinimumRadiusPerCellSize >= 0 && p.MinimumRadiusPerCellSize <= 2,
    "the minimum isobar radius must be in [0, 2] cell sizes, got " + std::to_string(p.MinimumRadiusPerCellSize));
  require(p.SmoothingIterations >= 0 && p.SmoothingIterations <= 100,
    "the number of smoothing iterations must be in [0, 100], got " + std::to_string(p.SmoothingIterations));
  require(std::isfinite(p.ThinningDistanceFactor) && p.ThinningDistanceFactor >= 0 && p.ThinningDistanceFactor < 10,
    "the thinning distance factor (Thres2 / radius) must be in [0, 10), got " + std::to_string(p.ThinningDistanceFactor));
}

namespace {


// Components of each slab between consecutive levels: slab s holds the
// pressures in [L(s-1), L(s)). A tetrahedron covers a contiguous slab range
// and two tetrahedra sharing a face join in the slabs the face covers.
class SlabComponents {
public:
  SlabComponents(const TetMesh& mesh, const TetFaces& faces, const std::vector<double>& pressure,
    const std::vector<double>& levels)
    : Levels(levels), Sets(0)
  {
    const int n = mesh.NumberOfTetrahedra();
    this->First.resize(n + 1);
    this->Low.resize(n);
    this->First[0] = 0;
    for (int t = 0; t < n; ++t)
    {
      double lo = pressure[mesh.Tetrahedra[t][0]], hi = lo;
      for (int k = 1; k < 4; ++k)
      {
        lo = std::min(lo, pressure[mesh.Tetrahedra[t][k]]);
        hi = std::max(hi, pressure[mesh.Tetrahedra[t][k]]);
      }
      this->Low[t] = this->Slab(lo);
      this->First[t + 1] = this->First[t] + this->Slab(hi) - this->Low[t] + 1;
    }
    this->Sets = DisjointSets(this->First[n]);
    for (const TetFaces::Shared& face : faces.Interior)
    {
      const int t = face.T, u = face.U;
      const double lo = std::min({ pressure[face.Vertices[0]], pressure[face.Vertices[1]], pressure[face.Vertices[2]] });
      const double hi = std::max({ pressure[face.Vertices[0]], pressure[face.Vertices[1]], pressure[face.Vertices[2]] });
      for (int s = this->Slab(lo); s <= this->Slab(hi); ++s)
      {
        this->Sets.Join(this->Node(t, s), this->Node(u, s));
      }
    }
  }
  int Slab(double p) const
  {
    return static_cast<int>(std::upper_bound(this->Levels.begin(), this->Levels.end(), p) - this->Levels.begin());
  }
  int Node(int t, int s) const { return this->First[t] + s - this->Low[t]; }
  int Component(int t, int s) { return this->Sets.Find(this->Node(t, s)); }

private:
  const std::vector<double>& Levels;
  std::vector<int> First, Low;
  DisjointSets Sets;
};

double Distance(const CenterlineTreeNode& a, const CenterlineTreeNode& b)
{
  return (a.Position - b.Position).norm();
}

const Boundary* FindInlet(const BoundaryList& boundaries)
{
  for (const Boundary& b : boundaries)
  {
    if (b.Id == InletId) return &b;
  }
  return nullptr;
}

// A piece next to a cap and much narrower than it (TreeParameters::CapPocketRadiusFactor).
bool IsCapPocket(const Eigen::Vector3d& center, double radius, const BoundaryList& boundaries, double factor)
{
  for (const Boundary& b : boundaries)
  {
    if ((center - b.Center).norm() < 2 * b.Radius && radius < factor * b.Radius)
    {
      return true;
    }
  }
  return false;
}

} // namespace

CenterlineTree BuildIsobarTree(const IsobarSet& isobars, const BoundaryList& boundaries,
  const TreeParameters& parameters, const TetMesh* mesh, const std::vector<double>* pressure)
{
  ValidateTreeParameters(parameters);
  CenterlineTree tree;
  const int numberOfLevels = static_cast<int>(isobars.Levels.size());
  std::vector<std::vector<int>> levelNodes(numberOfLevels);
  std::vector<int> pieceNode(isobars.Pieces.size(), -1);
  for (size_t p = 0; p < isobars.Pieces.size(); ++p)
  {
    const IsobarPiece& piece = isobars.Pieces[p];
    if ((parameters.IgnoreClosedPieces && piece.Closed) || (parameters.IgnoreNonCrossSections && !piece.CrossSection) ||
      !(piece.Area > 0) || piece.EquivalentRadius < parameters.MinimumRadiusPerCellSize * piece.CellSize)
    {
      continue;
    }
    const Eigen::Vector3d center = isobars.Center(static_cast<int>(p), parameters.Center);
    if (IsCapPocket(center, piece.EquivalentRadius, boundaries, parameters.CapPocketRadiusFactor))
    {
      continue;
    }
    CenterlineTreeNode node;
    node.Position = center;
    node.Pressure = piece.Pressure;
    node.Radius = piece.EquivalentRadius;
    node.Piece = static_cast<int>(p);
    pieceNode[p] = static_cast<int>(tree.Nodes.size());
    levelNodes[piece.Level].push_back(pieceNode[p]);
    tree.Nodes.push_back(node);
  }

  // Connectivity rule: the upper slab component of each piece at level m
  // (slab m + 1) must be the lower one of its parent at level m + 1.
  std::vector<int> upperComponent, lowerComponent;
  if (parameters.Link == TreeLinkRule::Connectivity)
  {
    if (!mesh || !pressure)
    {
      throw InputError("centerline tree: the connectivity link rule needs the mesh and the pressure");
    }
    const std::shared_ptr<const TetFaces> faces =
      isobars.MeshFaces ? isobars.MeshFaces : std::make_shared<const TetFaces>(FindTetFaces(*mesh));
    SlabComponents slabs(*mesh, *faces, *pressure, isobars.Levels);
    upperComponent.assign(tree.Nodes.size(), -1);
    lowerComponent.assign(tree.Nodes.size(), -1);
    for (size_t n = 0; n < tree.Nodes.size(); ++n)
    {
      const IsobarPiece& piece = isobars.Pieces[tree.Nodes[n].Piece];
      const int t = isobars.TriangleTetrahedron[piece.FirstTriangle];
      upperComponent[n] = slabs.Component(t, piece.Level + 1);
      lowerComponent[n] = slabs.Component(t, piece.Level);
    }
  }

  for (int m = numberOfLevels - 2; m >= 0; --m)
  {
    for (int child : levelNodes[m])
    {
      CenterlineTreeNode& node = tree.Nodes[child];
      for (int above = m + 1; above < numberOfLevels && node.Parent < 0; ++above)
      {
        double best = std::numeric_limits<double>::infinity();
        for (int candidate : levelNodes[above])
        {
          const CenterlineTreeNode& parent = tree.Nodes[candidate];
          const double d = Distance(node, parent);
          const double limit = parameters.LinkRadiusFactor * std::max(node.Radius, parent.Radius);
          if (d > limit || d >= best)
          {
            continue;
          }
          if (parameters.Link == TreeLinkRule::Connectivity && above == m + 1 &&
            upperComponent[child] != lowerComponent[candidate])
          {
            continue;
          }
          best = d;
          node.Parent = candidate;
        }
      }
      if (node.Parent >= 0)
      {
        tree.Nodes[node.Parent].Children.push_back(child);
      }
    }
  }

  // Root: the parentless node nearest the inlet cap.
  const Boundary* inlet = FindInlet(boundaries);
  double best = std::numeric_limits<double>::infinity();
  for (size_t n = 0; n < tree.Nodes.size(); ++n)
  {
    const CenterlineTreeNode& node = tree.Nodes[n];
    if (node.Parent >= 0)
    {
      continue;
    }
    const double score = inlet ? (node.Position - inlet->Center).norm()
                               : -(isobars.Pieces[node.Piece].Level * 1e9 + node.Radius);
    if (score < best)
    {
      best = score;
      tree.Root = static_cast<int>(n);
    }
  }
  return tree;
}

void PruneToOutlets(CenterlineTree& tree, const IsobarSet& isobars, const BoundaryList& boundaries,
  const std::vector<double>& boundaryPressure, const TreeParameters& parameters)
{
  ValidateTreeParameters(parameters);
  std::vector<int> outlets;
  for (size_t k = 0; k < boundaries.size(); ++k)
  {
    if (boundaries[k].Id >= FirstOutletId) outlets.push_back(static_cast<int>(k));
  }
  if (tree.Root < 0)
  {
    throw ComputeError("centerline tree: no isobar piece was found; is the pressure field flat or the mesh empty?");
  }
  if (outlets.empty())
  {
    throw InputError("centerline tree: no outlet is defined, so no branch can be kept");
  }

  // Leaves of the root's tree, and for each outlet the reaching leaf nearest its cap.
  std::vector<int> stack{ tree.Root }, leaves;
  while (!stack.empty())
  {
    const int n = stack.back();
    stack.pop_back();
    if (tree.Nodes[n].Children.empty()) leaves.push_back(n);
    for (int c : tree.Nodes[n].Children) stack.push_back(c);
  }
  auto lastLevelAbove = [&](double p) {
    // index of the lowest level strictly above p
    return static_cast<int>(std::upper_bound(isobars.Levels.begin(), isobars.Levels.end(), p) - isobars.Levels.begin());
  };
  std::vector<int> chosen(outlets.size(), -1);
  std::vector<double> chosenDistance(outlets.size(), std::numeric_limits<double>::infinity());
  for (int leaf : leaves)
  {
    const CenterlineTreeNode& node = tree.Nodes[leaf];
    int nearest = -1;
    double nearestDistance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < outlets.size(); ++i)
    {
      const double d = (node.Position - boundaries[outlets[i]].Center).norm();
      if (d < nearestDistance)
      {
        nearestDistance = d;
        nearest = static_cast<int>(i);
      }
    }
    const Boundary& outlet = boundaries[outlets[nearest]];
    bool reaches = nearestDistance <= parameters.OutletReachFactor * std::max(node.Radius, outlet.Radius);
    if (!reaches && node.Piece >= 0 && outlets[nearest] < static_cast<int>(boundaryPressure.size()) &&
      std::isfinite(boundaryPressure[outlets[nearest]]))
    {
      reaches = isobars.Pieces[node.Piece].Level == lastLevelAbove(boundaryPressure[outlets[nearest]]);
    }
    if (reaches && nearestDistance < chosenDistance[nearest])
    {
      chosenDistance[nearest] = nearestDistance;
      chosen[nearest] = leaf;
    }
  }

  std::string missing;
  for (size_t i = 0; i < outlets.size(); ++i)
  {
    if (chosen[i] >= 0) continue;
    const Boundary& outlet = boundaries[outlets[i]];
    double d = std::numeric_limits<double>::infinity();
    int nearestLeaf = -1;
    for (int leaf : leaves)
    {
      const double e = (tree.Nodes[leaf].Position - outlet.Center).norm();
      if (e < d) { d = e; nearestLeaf = leaf; }
    }
    const std::string name = outlet.Name.empty() ? "outlet " + std::to_string(outlet.Id - FirstOutletId + 1) : outlet.Name;
    missing += (missing.empty() ? "" : "; ") + name + " at " + FormatPoint(outlet.Center.data()) +
      ": no isobar path reaches it";
    if (nearestLeaf >= 0)
    {
      char buffer[64];
      std::snprintf(buffer, sizeof(buffer), "%.2f", d);
      missing += std::string(" (the nearest branch ends ") + buffer + " mm away at " +
        FormatPoint(tree.Nodes[nearestLeaf].Position.data()) + ")";
    }
  }
  if (!missing.empty())
  {
    throw ComputeError("centerline tree: " + missing +
      ". Check the outlet positions, use more pressure levels, or raise the link radius factor R'.");
  }

  std::vector<char> keep(tree.Nodes.size(), 0);
  for (size_t i = 0; i < outlets.size(); ++i)
  {
    tree.Nodes[chosen[i]].BoundaryId = boundaries[outlets[i]].Id;
    for (int n = chosen[i]; n >= 0 && !keep[n]; n = tree.Nodes[n].Parent)
    {
      keep[n] = 1;
    }
  }
  tree.Compact(keep);
}

void ConnectToCaps(CenterlineTree& tree, const BoundaryList& boundaries, const std::vector<double>& boundaryPressure)
{
  if (tree.Root < 0) return;
  auto capPressure = [&](size_t k, int from, int towards) {
    if (k < boundaryPressure.size() && std::isfinite(boundaryPressure[k])) return boundaryPressure[k];
    // Extrapolate linearly in distance from the two nearest nodes.
    const CenterlineTreeNode& a = tree.Nodes[from];
    if (towards < 0) return a.Pressure;
    const CenterlineTreeNode& b = tree.Nodes[towards];
    const double ab = (a.Position - b.Position).norm();
    if (!(ab > 0)) return a.Pressure;
    return a.Pressure + (a.Pressure - b.Pressure) / ab * (boundaries[k].Center - a.Position).norm();
  };
  const size_t original = tree.Nodes.size();
  for (size_t k = 0; k < boundaries.size(); ++k)
  {
    const Boundary& boundary = boundaries[k];
    if (boundary.Id == InletId)
    {
      const int root = tree.Root;
      const int next = tree.Nodes[root].Children.empty() ? -1 : tree.Nodes[root].Children.front();
      CenterlineTreeNode cap;
      cap.Position = boundary.Center;
      cap.Radius = boundary.Radius;
      cap.BoundaryId = boundary.Id;
      cap.Pressure = capPressure(k, root, next);
      cap.Children.push_back(root);
      tree.Nodes.push_back(cap);
      tree.Root = static_cast<int>(tree.Nodes.size()) - 1;
      tree.Nodes[root].Parent = tree.Root;
      continue;
    }
    for (size_t n = 0; n < original; ++n)
    {
      if (tree.Nodes[n].BoundaryId != boundary.Id || !tree.Nodes[n].Children.empty()) continue;
      CenterlineTreeNode cap;
      cap.Position = boundary.Center;
      cap.Radius = boundary.Radius;
      cap.BoundaryId = boundary.Id;
      cap.Pressure = capPressure(k, static_cast<int>(n), tree.Nodes[n].Parent);
      cap.Parent = static_cast<int>(n);
      tree.Nodes[n].BoundaryId = -1;
      tree.Nodes.push_back(cap);
      tree.Nodes[n].Children.push_back(static_cast<int>(tree.Nodes.size()) - 1);
    }
  }
}

void BackOffJunctions(CenterlineTree& tree, const TreeParameters& parameters)
{
  ValidateTreeParameters(parameters);
  if (tree.Root < 0) return;
  std::vector<char> keep(tree.Nodes.size(), 1);
  bool changed = false;
  // Merge splits that follow each other closely, walking down from the root.
  if (parameters.JunctionMergeFactor > 0)
  {
    std::vector<int> stack{ tree.Root };
    while (!stack.empty())
    {
      const int s = stack.back();
      stack.pop_back();
      if (tree.Nodes[s].Children.size() >= 2)
      {
        const double reach = parameters.JunctionMergeFactor * tree.Nodes[s].Radius;
        bool merged = true;
        while (merged)
        {
          merged = false;
          const std::vector<int> children = tree.Nodes[s].Children;
          for (int c : children)
          {
            // Follow the single-child chain from c to the next split.
            double length = (tree.Nodes[c].Position - tree.Nodes[s].Position).norm();
            int n = c;
            std::vector<int> chain{ c };
            while (tree.Nodes[n].Children.size() == 1 && length <= reach)
            {
              const int next = tree.Nodes[n].Children.front();
              length += (tree.Nodes[next].Position - tree.Nodes[n].Position).norm();
              n = next;
              chain.push_back(n);
            }
            if (tree.Nodes[n].Children.size() < 2 || length > reach || tree.Nodes[n].Piece < 0) continue;
            // n is a close split: its daughters become s's, the chain goes.
            std::vector<int>& sc = tree.Nodes[s].Children;
            sc.erase(std::find(sc.begin(), sc.end(), c));
            for (int d : tree.Nodes[n].Children)
            {
              sc.push_back(d);
              tree.Nodes[d].Parent = s;
            }
            for (int k : chain)
            {
              keep[k] = 0;
              tree.Nodes[k].Children.clear();
            }
            changed = merged = true;
            break;
          }
        }
      }
      for (int c : tree.Nodes[s].Children) stack.push_back(c);
    }
  }
  if (!(parameters.JunctionBackoffFactor > 0))
  {
    if (changed) tree.Compact(keep);
    return;
  }
  for (size_t s = 0; s < tree.Nodes.size(); ++s)
  {
    if (tree.Nodes[s].Children.size() < 2 || !keep[s]) continue;
    const std::vector<int> daughters = tree.Nodes[s].Children;
    auto tooClose = [&](int a) {
      const CenterlineTreeNode& node = tree.Nodes[a];
      for (int d : daughters)
      {
        if ((node.Position - tree.Nodes[d].Position).norm() < parameters.JunctionBackoffFactor * node.Radius) return true;
      }
      return false;
    };
    // The split node itself, then its single-child ancestors.
    int junction = static_cast<int>(s);
    while (junction != tree.Root && tree.Nodes[junction].Piece >= 0 && tooClose(junction))
    {
      const int parent = tree.Nodes[junction].Parent;
      if (parent < 0 || tree.Nodes[parent].Piece < 0 || parent == tree.Root ||
        (tree.Nodes[parent].Children.size() != 1 && junction != static_cast<int>(s)))
      {
        break;
      }
      if (tree.Nodes[parent].Children.size() != 1) break;
      junction = parent;
    }
    if (junction == static_cast<int>(s)) continue;
    // Drop the chain below the junction and hang the daughters on it.
    for (int n = static_cast<int>(s); n != junction; n = tree.Nodes[n].Parent) keep[n] = 0;
    tree.Nodes[junction].Children = daughters;
    for (int d : daughters) tree.Nodes[d].Parent = junction;
    changed = true;
  }
  if (changed) tree.Compact(keep);
}

void ThinTree(CenterlineTree& tree, const TreeParameters& parameters)
{
  ValidateTreeParameters(parameters);
  if (tree.Root < 0) return;
  const double cosThres1 = std::cos(parameters.ThinningAngleDegrees * M_PI / 180.0);
  std::vector<char> keep(tree.Nodes.size(), 1);
  for (const TreeBranch& branch : SplitIntoBranches(tree))
  {
    const std::vector<int>& chain = branch.Nodes; // both ends fixed
    const int last = static_cast<int>(chain.size()) - 1;
    std::vector<int> kept{ chain[0] };
    for (int i = 1; i < last; ++i)
    {
      const CenterlineTreeNode& node = tree.Nodes[chain[i]];
      const double thres2 = parameters.ThinningDistanceFactor * node.Radius;
      if ((node.Position - tree.Nodes[kept.back()].Position).norm() < thres2)
      {
        continue;
      }
      if (parameters.ThinningAngleDegrees < 180 && kept.size() >= 2 && i + 2 <= last)
      {
        const Eigen::Vector3d before = tree.Nodes[kept.back()].Position - tree.Nodes[kept[kept.size() - 2]].Position;
        const Eigen::Vector3d after = tree.Nodes[chain[i + 2]].Position - tree.Nodes[chain[i + 1]].Position;
        const double norms = before.norm() * after.norm();
        if (norms > 0 && before.dot(after) / norms < cosThres1)
        {
          continue;
        }
      }
      kept.push_back(chain[i]);
    }
    // The fixed end may crowd the nodes before it: drop those instead.
    const CenterlineTreeNode& end = tree.Nodes[chain[last]];
    while (kept.size() > 1 && (end.Position - tree.Nodes[kept.back()].Position).norm() <
      parameters.ThinningDistanceFactor * std::max(end.Radius, tree.Nodes[kept.back()].Radius))
    {
      kept.pop_back();
    }
    kept.push_back(chain[last]);
    std::vector<char> inKept(chain.size(), 0);
    size_t j = 0;
    for (size_t i = 0; i < chain.size(); ++i)
    {
      if (j < kept.size() && kept[j] == chain[i]) { inKept[i] = 1; ++j; }
    }
    for (size_t i = 1; i + 1 < chain.size(); ++i)
    {
      if (!inKept[i])
      {
        tree.Bypass(chain[i]);
        keep[chain[i]] = 0;
      }
    }
  }
  tree.Compact(keep);
}

void SmoothTree(CenterlineTree& tree, const TreeParameters& parameters)
{
  ValidateTreeParameters(parameters);
  if (tree.Root < 0 || parameters.SmoothingIterations == 0) return;
  const std::vector<TreeBranch> branches = SplitIntoBranches(tree);
  // Taubin's lambda|mu pair: a shrinking (1 2 1) / 4 pass, then an inflating
  // one. Alternating noise goes, smooth bends keep their radius (plain
  // averaging pulls a bend of radius 4 R inward by about 0.6 % of R a pass).
  const double factors[2] = { 0.5, -0.53 };
  for (int iteration = 0; iteration < parameters.SmoothingIterations; ++iteration)
  {
    for (const double factor : factors)
    {
      for (const TreeBranch& branch : branches)
      {
        const std::vector<int>& chain = branch.Nodes;
        if (chain.size() < 3) continue;
        std::vector<Eigen::Vector3d> smoothed(chain.size());
        for (size_t i = 1; i + 1 < chain.size(); ++i)
        {
          const Eigen::Vector3d& p = tree.Nodes[chain[i]].Position;
          const Eigen::Vector3d mid = 0.5 * (tree.Nodes[chain[i - 1]].Position + tree.Nodes[chain[i + 1]].Position);
          smoothed[i] = p + factor * (mid - p);
        }
        for (size_t i = 1; i + 1 < chain.size(); ++i) tree.Nodes[chain[i]].Position = smoothed[i];
      }
    }
  }
}

CenterlineTree BuildCenterlineTree(const IsobarSet& isobars, const BoundaryList& boundaries,
  const std::vector<double>& boundaryPressure, const std::vector<double>& boundaryMeanPressure,
  const TreeParameters& parameters, const TetMesh* mesh, const std::vector<double>* pressure)
{
  CenterlineTree tree = BuildIsobarTree(isobars, boundaries, parameters, mesh, pressure);
  PruneToOutlets(tree, isobars, boundaries, boundaryPressure, parameters);
  if (parameters.ConnectCaps)
  {
    ConnectToCaps(tree, boundaries, boundaryMeanPressure);
  }
  BackOffJunctions(tree, parameters);
  ThinTree(tree, parameters);
  SmoothTree(tree, parameters);
  return tree;
}

void BoundaryPressures(const TetMesh& mesh, const std::vector<double>& pressure,
  std::vector<double>& highest, std::vector<double>& mean)
{
  const size_t n = mesh.Boundaries.size();
  highest.assign(n, std::numeric_limits<double>::quiet_NaN());
  mean.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> sum(n, 0), weight(n, 0);
  for (size_t f = 0; f < mesh.Faces.size() && f < mesh.FaceBoundaryIds.size(); ++f)
  {
    for (size_t k = 0; k < n; ++k)
    {
      if (mesh.Boundaries[k].Id != mesh.FaceBoundaryIds[f]) continue;
      const auto& face = mesh.Faces[f];
      const double area = 0.5 * (mesh.Points[face[1]] - mesh.Points[face[0]]).cross(mesh.Points[face[2]] - mesh.Points[face[0]]).norm();
      for (int v : face)
      {
        if (static_cast<size_t>(v) >= pressure.size()) continue;
        highest[k] = std::isfinite(highest[k]) ? std::max(highest[k], pressure[v]) : pressure[v];
        sum[k] += area * pressure[v] / 3;
      }
      weight[k] += area;
    }
  }
  for (size_t k = 0; k < n; ++k)
  {
    if (weight[k] > 0) mean[k] = sum[k] / weight[k];
  }
}

} // namespace fc
