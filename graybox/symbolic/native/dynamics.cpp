// Joint-space dynamics on casadi::SX by Pinocchio's articulated-body algorithms.
#include "rigid_body.hpp"

#include "pinocchio/algorithm/aba.hpp"

namespace graybox {

SX symmetric_from_upper(const MatrixSX& m) {
  SX out = SX::zeros(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = (j >= i) ? m(i, j) : m(j, i);
  return out;
}

std::vector<SX> articulated_terms(const ModelSX& model, const SX& q, const SX& v, const SX& tau) {
  DataSX data(model);
  const VectorSX qe = to_eigen(q), ve = to_eigen(v), te = to_eigen(tau);
  SX ddq = to_sx(pinocchio::aba(model, data, qe, ve, te, pinocchio::Convention::WORLD));
  SX Minv = symmetric_from_upper(pinocchio::computeMinverse(model, data, qe));
  return {ddq, Minv};
}

}  // namespace graybox
