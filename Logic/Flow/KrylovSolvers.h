#pragma once
// Matrix-free Krylov methods for the pressure Schur complement, which is never
// formed: each product costs three velocity solves. Operators are callables
// y = op(x); monitor(iteration, relativeResidual) may throw to stop.
#include <Eigen/Core>
#include <cmath>

namespace fc {

struct KrylovResult {
  int Iterations = 0;
  double RelativeResidual = 0;
  bool Converged = false;
};

namespace krylov {

// b = 0: x = 0 is the solution, with no iteration.
inline bool SolvedByZero(const Eigen::VectorXd& b, Eigen::VectorXd& x, KrylovResult& result)
{
  if (b.norm() != 0)
  {
    return false;
  }
  x.setZero();
  result.Converged = true;
  return true;
}

// Records and reports the residual of this iteration; true when the
// iterations must stop: converged, or the residual is no longer finite.
template <class Monitor>
bool Stop(KrylovResult& result, double residualNorm, double bNorm, double tolerance, const Monitor& monitor)
{
  result.RelativeResidual = residualNorm / bNorm;
  monitor(result.Iterations, result.RelativeResidual);
  result.Converged = result.RelativeResidual < tolerance;
  return result.Converged || !std::isfinite(result.RelativeResidual);
}

// The iteration limit reached: the final residual decides.
inline KrylovResult Finish(KrylovResult result, double residualNorm, double bNorm, double tolerance)
{
  result.RelativeResidual = residualNorm / bNorm;
  result.Converged = result.RelativeResidual < tolerance;
  return result;
}

} // namespace krylov

// Preconditioned conjugate gradients for a symmetric positive definite operator.
template <class Operator, class Preconditioner, class Monitor>
KrylovResult PreconditionedConjugateGradient(const Operator& apply, const Preconditioner& precondition,
  const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int maxIterations, const Monitor& monitor)
{
  KrylovResult result;
  if (krylov::SolvedByZero(b, x, result))
  {
    return result;
  }
  const double bNorm = b.norm();
  Eigen::VectorXd r = b - apply(x);
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd d = z;
  double rz = r.dot(z);
  for (result.Iterations = 0; result.Iterations < maxIterations; ++result.Iterations)
  {
    if (krylov::Stop(result, r.norm(), bNorm, tolerance, monitor))
    {
      return result;
    }
    const Eigen::VectorXd q = apply(d);
    const double alpha = rz / d.dot(q);
    x += alpha * d;
    r -= alpha * q;
    z = precondition(r);
    const double rzNext = r.dot(z);
    d = z + (rzNext / rz) * d;
    rz = rzNext;
  }
  return krylov::Finish(result, r.norm(), bNorm, tolerance);
}

// Right-preconditioned BiCGSTAB for the non-symmetric (Oseen) Schur complement.
template <class Operator, class Preconditioner, class Monitor>
KrylovResult PreconditionedBiCGStab(const Operator& apply, const Preconditioner& precondition,
  const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int maxIterations, const Monitor& monitor)
{
  KrylovResult result;
  if (krylov::SolvedByZero(b, x, result))
  {
    return result;
  }
  const double bNorm = b.norm();
  Eigen::VectorXd r = b - apply(x);
  const Eigen::VectorXd rHat = r;
  double rho = 1, alpha = 1, omega = 1;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd p = Eigen::VectorXd::Zero(b.size());
  for (result.Iterations = 0; result.Iterations < maxIterations; ++result.Iterations)
  {
    if (krylov::Stop(result, r.norm(), bNorm, tolerance, monitor))
    {
      return result;
    }
    const double rhoNext = rHat.dot(r);
    if (rhoNext == 0)
    {
      return result; // breakdown
    }
    const double beta = (rhoNext / rho) * (alpha / omega);
    rho = rhoNext;
    p = r + beta * (p - omega * v);
    const Eigen::VectorXd pHat = precondition(p);
    v = apply(pHat);
    alpha = rho / rHat.dot(v);
    const Eigen::VectorXd s = r - alpha * v;
    const Eigen::VectorXd sHat = precondition(s);
    const Eigen::VectorXd t = apply(sHat);
    const double tt = t.dot(t);
    omega = tt > 0 ? t.dot(s) / tt : 0;
    x += alpha * pHat + omega * sHat;
    r = s - omega * t;
    if (omega == 0)
    {
      return result;
    }
  }
  return krylov::Finish(result, r.norm(), bNorm, tolerance);
}

// SIMPLE pressure correction in pressure space, with exact momentum solves:
// each iteration solves the pressure-correction equation z = M^-1 r (M the
// SIMPLE operator, a Laplacian of d = V / a_P), corrects the pressure by
// alpha z and the velocity by the exact momentum response to it, with the
// relaxation factor alpha chosen to minimise the continuity residual (no
// hand-tuned under-relaxation). apply is the Schur operator (the continuity
// residual's response to a pressure change). Converges to the coupled
// solution, at a rate set by how far M is from the Schur complement.
template <class Operator, class Preconditioner, class Monitor>
KrylovResult SimplePressureCorrection(const Operator& apply, const Preconditioner& correct,
  const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int maxIterations, const Monitor& monitor)
{
  KrylovResult result;
  if (krylov::SolvedByZero(b, x, result))
  {
    return result;
  }
  const double bNorm = b.norm();
  Eigen::VectorXd r = b - apply(x);
  for (result.Iterations = 0; result.Iterations < maxIterations; ++result.Iterations)
  {
    if (krylov::Stop(result, r.norm(), bNorm, tolerance, monitor))
    {
      return result;
    }
    const Eigen::VectorXd z = correct(r);
    const Eigen::VectorXd q = apply(z);
    const double qq = q.dot(q);
    if (!(qq > 0))
    {
      return result;
    }
    const double alpha = r.dot(q) / qq;
    x += alpha * z;
    r -= alpha * q;
  }
  return krylov::Finish(result, r.norm(), bNorm, tolerance);
}

} // namespace fc
