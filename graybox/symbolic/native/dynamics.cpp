// Joint-space dynamics terms on casadi::SX from Pinocchio's own algorithms.
#include "rigid_body.hpp"

#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/rnea.hpp"

namespace graybox {

namespace {
// Pinocchio fills only the upper triangle of M and Minv.
SX symmetric_from_upper(const MatrixSX& m) {
  SX out = SX::zeros(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = (j >= i) ? m(i, j) : m(j, i);
  return out;
}
}  // namespace

std::vector<SX> dynamics_terms(const ModelSX& model, const SX& q, const SX& v, const SX& tau) {
  DataSX data(model);
  const VectorSX qe = to_eigen(q), ve = to_eigen(v), te = to_eigen(tau);
  pinocchio::crba(model, data, qe, pinocchio::Convention::WORLD);
  SX M = symmetric_from_upper(data.M);
  SX nle = to_sx(pinocchio::nonLinearEffects(model, data, qe, ve));
  SX ddq = to_sx(pinocchio::aba(model, data, qe, ve, te, pinocchio::Convention::WORLD));
  SX Minv = symmetric_from_upper(pinocchio::computeMinverse(model, data, qe));
  return {M, nle, ddq, Minv};
}

}  // namespace graybox
