#pragma once
// Discrete operators of the vertex-centred finite volume scheme.
//
// Each mesh point owns the median-dual control volume around it (a quarter of
// every tetrahedron it belongs to). Fields are linear inside each tetrahedron,
// so a flux through the dual faces inside a tetrahedron reduces to the
// tetrahedron's constant gradient: the diffusion flux of u between points i and
// j is mu * V_T * grad N_i . grad N_j, the net volume flux out of control volume
// j is V_T/4 * div u_T, and the pressure force on control volume i is
// V_T/4 * grad p_T. These are the operators below.
#include "TetMesh.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace fc {

class DualMeshOperators {
public:
  using SparseMatrix = Eigen::SparseMatrix<double>;
  using Field3 = Eigen::Matrix<double, Eigen::Dynamic, 3>; // one row per point

  explicit DualMeshOperators(const TetMesh& mesh);

  int NumberOfPoints() const { return this->PointCount; }
  int NumberOfTetrahedra() const { return static_cast<int>(this->Volumes.size()); }

  double Volume(int t) const { return this->Volumes[t]; }
  // Row k: gradient of the linear shape function of the tet's k-th point.
  const Eigen::Matrix<double, 4, 3>& ShapeGradients(int t) const { return this->Gradients[t]; }
  const std::array<int, 4>& Tetrahedron(int t) const { return this->Mesh.Tetrahedra[t]; }
  // Longest edge of tetrahedron t.
  double EdgeLength(int t) const { return this->LongestEdges[t]; }
  // Inradius of tetrahedron t (3 V / surface area): small for slivers, unlike
  // the longest edge, so scales built from it stay in proportion to the volume.
  double Inradius(int t) const { return this->Inradii[t]; }
  // Control volume of each point (sum of V_T / 4).
  const Eigen::VectorXd& ControlVolumes() const { return this->LumpedMass; }

  // sum_T c_T V_T grad N_i . grad N_j; c_T = 1 when coefficients is null.
  SparseMatrix Laplacian(const std::vector<double>* coefficients = nullptr) const;

  // Net volume flux out of each control volume, V_T/4 * div u_T summed
  // (the transpose of PressureForce).
  Eigen::VectorXd Divergence(const Field3& u) const { return this->Divergence(u, 0, this->NumberOfTetrahedra()); }
  // The part of it from tetrahedra [firstTet, endTet) (two halves can run on two threads).
  Eigen::VectorXd Divergence(const Field3& u, int firstTet, int endTet) const;
  // Transpose of Divergence: sum_T V_T mean(p)_T grad N_i. As a momentum source
  // it is the pressure force on each control volume, with the pressure on the
  // domain boundary taken as 0 where the velocity is free (the outlets).
  Field3 DivergenceTranspose(const Eigen::VectorXd& p) const
  {
    return this->DivergenceTranspose(p, 0, this->NumberOfTetrahedra());
  }
  Field3 DivergenceTranspose(const Eigen::VectorXd& p, int firstTet, int endTet) const;
  // Volume-weighted gradient integral of each control volume, sum_T V_T/4 grad p_T.
  Field3 GradientIntegral(const Eigen::VectorXd& p) const;

  // Rhie-Chow-type stabilisation: c(p, q) = sum_T tau_T V_T (grad p_T - Pi_T p).(grad q_T - Pi_T q),
  // Pi_T the tet mean of the volume-averaged point gradients. It vanishes for
  // linear pressure, so it adds no error to a Poiseuille flow, and damps the
  // checkerboard modes equal-order interpolation would otherwise allow.
  Eigen::VectorXd ApplyStabilization(const std::vector<double>& tau, const Eigen::VectorXd& p) const;

private:
  const TetMesh& Mesh;
  int PointCount = 0;
  std::vector<double> Volumes;
  std::vector<double> LongestEdges;
  std::vector<double> Inradii;
  std::vector<Eigen::Matrix<double, 4, 3>> Gradients;
  Eigen::VectorXd LumpedMass;
  SparseMatrix Pattern; // point adjacency, zeros
  std::vector<int> IncidenceStart; // per point, into Incidence
  std::vector<int> Incidence;      // 4 t + k: point k of tetrahedron t
};

} // namespace fc
