#include "hydro/static_equilibrium.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "hydro/hull_dynamics.h"

namespace icebond::hydro {

HullState restState(const Vector6d& position, double time) {
  HullState s;
  s.time = time;
  s.position = position;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.linear() = rotationFromEuler(position.tail<3>());
  s.pose.translation() = position.head<3>();
  return s;
}

StaticEquilibrium solveStaticEquilibrium(const std::function<Vector6d(const Vector6d&)>& restWrench,
                                         const Vector6d& applied, const Vector6d& start,
                                         const StaticEquilibriumOptions& o) {
  std::vector<int> dofs;
  for (int i = 0; i < 6; ++i)
    if (o.free[i]) dofs.push_back(i);
  const int n = int(dofs.size());
  StaticEquilibrium r;
  r.position = start;
  auto residualOf = [&](const Vector6d& x) {
    const Vector6d w = restWrench(x) + applied;
    Eigen::VectorXd f(n);
    for (int a = 0; a < n; ++a) f(a) = w(dofs[a]);
    return f;
  };
  Eigen::VectorXd f = residualOf(r.position);
  Eigen::MatrixXd jacobian(n, n);
  for (r.iterations = 0; r.iterations < o.maxIterations && n > 0; ++r.iterations) {
    for (int b = 0; b < n; ++b) {
      const double h = dofs[b] < 3 ? o.translationStep : o.rotationStep;
      Vector6d xp = r.position, xm = r.position;
      xp(dofs[b]) += h;
      xm(dofs[b]) -= h;
      jacobian.col(b) = (residualOf(xp) - residualOf(xm)) / (2.0 * h);
    }
    const Eigen::VectorXd step = jacobian.fullPivLu().solve(-f);
    if (!step.allFinite()) break;
    // rows mix forces and moments: each scaled by its diagonal stiffness, so that a norm compares like with like
    const Eigen::VectorXd scale = jacobian.diagonal().cwiseAbs().cwiseMax(1e-300);
    double fraction = 1.0;
    Vector6d trial = r.position;
    Eigen::VectorXd ft = f;
    for (int halving = 0; halving < 30; ++halving, fraction *= 0.5) {
      trial = r.position;
      for (int a = 0; a < n; ++a) trial(dofs[a]) += fraction * step(a);
      ft = residualOf(trial);
      if (ft.allFinite() && ft.cwiseQuotient(scale).norm() <= f.cwiseQuotient(scale).norm()) break;
    }
    r.position = trial;
    f = ft;
    if ((fraction * step).cwiseAbs().maxCoeff() < o.positionTolerance) {
      r.converged = true;
      ++r.iterations;
      break;
    }
  }
  if (n == 0) r.converged = true;
  const Vector6d w = restWrench(r.position) + applied;
  for (int a = 0; a < n; ++a) {
    r.residual(dofs[a]) = w(dofs[a]);
    for (int b = 0; b < n; ++b) r.stiffness(dofs[a], dofs[b]) = -jacobian(a, b);
  }
  return r;
}

}  // namespace icebond::hydro
