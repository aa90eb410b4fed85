#include "IsobarTopology.h"
#include "DisjointSets.h"

#include "Boundary.h"
#include "FaceKey.h"
#include "TetFaces.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <unordered_map>

namespace fc {

namespace {


// Union-find whose sets carry a flag (the set touches the wanted caps).
struct FlaggedSets {
  DisjointSets Sets;
  std::vector<char> Flag;
  explicit FlaggedSets(size_t n) : Sets(n), Flag(n, 0) {}
  int Find(int i) { return this->Sets.Find(i); }
  void Join(int a, int b)
  {
    const char flag = this->Flag[this->Find(a)] || this->Flag[this->Find(b)];
    this->Flag[this->Sets.Join(a, b)] = flag;
  }
};

struct InteriorFace {
  int T, U;
  double Low, High; // pressure range over the face's vertices
};

// One sweep: `high` true walks the levels downward and grows {p >= level},
// flagging tetrahedra in `capTets`; false walks upward and grows {p < level}.
// ok[piece] &= the piece's side reaches a flagged tetrahedron.
void Sweep(const IsobarSet& isobars, const std::vector<double>& tetLow, const std::vector<double>& tetHigh,
  const std::vector<InteriorFace>& faces, const std::vector<char>& capTets, bool high, std::vector<char>& ok)
{
  const int n = static_cast<int>(tetLow.size());
  // Key of a tetrahedron / face: the pressure at which it enters the set.
  auto tetKey = [&](int t) { return high ? tetHigh[t] : tetLow[t]; };
  auto faceKey = [&](const InteriorFace& f) { return high ? f.High : f.Low; };
  // Tetrahedra and faces bucketed by the level step at which they enter the
  // set (counting sort; sorting them by key cost 4 % of the whole extraction).
  // Bucket b = number of levels <= key: {p >= L_m} takes bucket m + 1 at step
  // m, {p < L_m} bucket m.
  const std::vector<double>& levelValues = isobars.Levels;
  const int bucketCount = static_cast<int>(levelValues.size()) + 1;
  auto bucketOf = [&](double key) {
    return static_cast<int>(std::upper_bound(levelValues.begin(), levelValues.end(), key) - levelValues.begin());
  };
  auto bucketSort = [&](int count, auto keyOf, std::vector<int>& start, std::vector<int>& order) {
    std::vector<int> bucket(count);
    start.assign(bucketCount + 1, 0);
    for (int i = 0; i < count; ++i)
    {
      bucket[i] = bucketOf(keyOf(i));
      ++start[bucket[i] + 1];
    }
    for (int k = 0; k < bucketCount; ++k) start[k + 1] += start[k];
    order.resize(count);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < count; ++i) order[fill[bucket[i]]++] = i;
  };
  std::vector<int> tetStart, tetOrder, faceStart, faceOrder;
  bucketSort(n, [&](int t) { return tetKey(t); }, tetStart, tetOrder);
  bucketSort(static_cast<int>(faces.size()), [&](int f) { return faceKey(faces[f]); }, faceStart, faceOrder);
  // Pieces grouped by level.
  const int levels = static_cast<int>(isobars.Levels.size());
  std::vector<std::vector<int>> levelPieces(levels);
  for (size_t p = 0; p < isobars.Pieces.size(); ++p) levelPieces[isobars.Pieces[p].Level].push_back(static_cast<int>(p));

  FlaggedSets sets(n);
  for (int k = 0; k < levels; ++k)
  {
    const int m = high ? levels - 1 - k : k;
    const int entering = high ? m + 1 : m;
    for (int i = tetStart[entering]; i < tetStart[entering + 1]; ++i)
    {
      const int t = tetOrder[i];
      if (capTets[t]) sets.Flag[sets.Find(t)] = 1; // a cap counts once its tetrahedron is in the set
    }
    for (int i = faceStart[entering]; i < faceStart[entering + 1]; ++i)
    {
      const InteriorFace& f = faces[faceOrder[i]];
      sets.Join(f.T, f.U);
    }
    for (int p : levelPieces[m])
    {
      const IsobarPiece& piece = isobars.Pieces[p];
      if (piece.NumberOfTriangles == 0) continue;
      const int t = isobars.TriangleTetrahedron[piece.FirstTriangle];
      if (!sets.Flag[sets.Find(t)]) ok[p] = 0;
    }
  }
}

} // namespace

void MarkCrossSections(IsobarSet& isobars, const TetMesh& mesh, const std::vector<double>& pressure)
{
  const int n = mesh.NumberOfTetrahedra();
  if (isobars.Pieces.empty() || n == 0 || static_cast<int>(pressure.size()) != mesh.NumberOfPoints()) return;

  std::unordered_map<FaceKey, int, FaceKeyHash> capFaces; // boundary face -> boundary id
  for (size_t f = 0; f < mesh.Faces.size() && f < mesh.FaceBoundaryIds.size(); ++f)
  {
    if (mesh.FaceBoundaryIds[f] == WallId) continue;
    capFaces.emplace(SortedFaceKey(mesh.Faces[f][0], mesh.Faces[f][1], mesh.Faces[f][2]), mesh.FaceBoundaryIds[f]);
  }
  std::vector<double> tetLow(n), tetHigh(n);
  std::vector<char> inletTets(n, 0), outletTets(n, 0);
  bool haveInlet = false, haveOutlet = false;
  for (int t = 0; t < n; ++t)
  {
    const auto& tet = mesh.Tetrahedra[t];
    tetLow[t] = tetHigh[t] = pressure[tet[0]];
    for (int k = 1; k < 4; ++k)
    {
      tetLow[t] = std::min(tetLow[t], pressure[tet[k]]);
      tetHigh[t] = std::max(tetHigh[t], pressure[tet[k]]);
    }
  }
  if (!isobars.MeshFaces)
  {
    isobars.MeshFaces = std::make_shared<const TetFaces>(FindTetFaces(mesh));
  }
  const TetFaces& tetFaces = *isobars.MeshFaces;
  std::vector<InteriorFace> interior;
  interior.reserve(tetFaces.Interior.size());
  for (const TetFaces::Shared& face : tetFaces.Interior)
  {
    const int a = face.Vertices[0], b = face.Vertices[1], d = face.Vertices[2];
    const double lo = std::min({ pressure[a], pressure[b], pressure[d] });
    const double hi = std::max({ pressure[a], pressure[b], pressure[d] });
    interior.push_back({ face.T, face.U, lo, hi });
  }
  for (const TetFaces::Single& face : tetFaces.Boundary)
  {
    const auto cap = capFaces.find({ face.Vertices[0], face.Vertices[1], face.Vertices[2] });
    if (cap == capFaces.end()) continue;
    const int t = face.T;
    if (cap->second == InletId) { inletTets[t] = 1; haveInlet = true; }
    else if (cap->second >= FirstOutletId) { outletTets[t] = 1; haveOutlet = true; }
  }
  std::vector<char> ok(isobars.Pieces.size(), 1);
  if (haveInlet) Sweep(isobars, tetLow, tetHigh, interior, inletTets, true, ok);
  if (haveOutlet) Sweep(isobars, tetLow, tetHigh, interior, outletTets, false, ok);
  // A piece through a tetrahedron on a cap is cut by the cap: part of a
  // cross-section, its center off the axis (the cap center stands for it).
  for (size_t i = 0; i < isobars.TrianglePiece.size() && i < isobars.TriangleTetrahedron.size(); ++i)
  {
    const int t = isobars.TriangleTetrahedron[i];
    if (t >= 0 && t < n && (inletTets[t] || outletTets[t])) ok[isobars.TrianglePiece[i]] = 0;
  }
  for (size_t p = 0; p < isobars.Pieces.size(); ++p) isobars.Pieces[p].CrossSection = ok[p] != 0;
}

} // namespace fc
