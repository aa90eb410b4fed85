#include "LocalVesselRadius.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <utility>

namespace fc {

std::vector<double> WallDistance(const TetMesh& mesh, const Eigen::SparseMatrix<double>& adjacency)
{
  const int n = mesh.NumberOfPoints();
  std::vector<double> distance(n, HUGE_VAL);
  std::vector<int> nearest(n, -1); // the wall point each distance is measured to
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  for (size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    if (mesh.FaceBoundaryIds[f] != WallId)
    {
      continue;
    }
    for (int p : mesh.Faces[f])
    {
      if (nearest[p] < 0)
      {
        nearest[p] = p;
        distance[p] = 0;
        front.emplace(0.0, p);
      }
    }
  }
  // Dijkstra's order, but each point takes the Euclidean distance to its
  // neighbour's wall point: near-exact distances instead of path lengths.
  while (!front.empty())
  {
    const Entry top = front.top();
    front.pop();
    const int i = top.second;
    if (top.first > distance[i])
    {
      continue;
    }
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, i); it; ++it)
    {
      const int j = static_cast<int>(it.row());
      const double d = (mesh.Points[j] - mesh.Points[nearest[i]]).norm();
      if (d < distance[j])
      {
        distance[j] = d;
        nearest[j] = nearest[i];
        front.emplace(d, j);
      }
    }
  }
  for (double& d : distance)
  {
    d = std::isfinite(d) ? d : 0; // no wall at all (a closed box of caps): no radius
  }
  return distance;
}

std::vector<double> LocalVesselRadius(const TetMesh& mesh, const Eigen::SparseMatrix<double>& adjacency)
{
  const std::vector<double> distance = WallDistance(mesh, adjacency);
  const int n = mesh.NumberOfPoints();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Farthest from the wall first: a point's uphill neighbour is settled before it.
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return distance[a] > distance[b]; });
  std::vector<double> radius(n, 0);
  for (int i : order)
  {
    int uphill = -1;
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, i); it; ++it)
    {
      const int j = static_cast<int>(it.row());
      if (distance[j] > distance[i] && (uphill < 0 || distance[j] > distance[uphill]))
      {
        uphill = j;
      }
    }
    radius[i] = uphill < 0 ? distance[i] : radius[uphill];
  }
  // A wall point whose neighbours are all on the wall (the tip of a bump, a
  // pocket between bumps) has nothing uphill: it takes the radius of the
  // nearest point that has one, through the mesh. Left at 0, a cluster of
  // them has no conductivity, and the preconditioner cannot be factored.
  std::queue<int> front;
  for (int i = 0; i < n; ++i)
  {
    if (radius[i] > 0) front.push(i);
  }
  while (!front.empty())
  {
    const int i = front.front();
    front.pop();
    for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, i); it; ++it)
    {
      const int j = static_cast<int>(it.row());
      if (radius[j] == 0)
      {
        radius[j] = radius[i];
        front.push(j);
      }
    }
  }
  return radius;
}

} // namespace fc
