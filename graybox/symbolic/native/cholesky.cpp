// Mass matrix, nonlinear effects and sparse (tree-structured) Cholesky solves on casadi::SX.
//
// M^-1 (tau - b - g) and M^-1 J^T through Pinocchio's U D U^T factorization of the CRBA mass
// matrix exploit the kinematic tree's sparsity; on a floating-base quadruped they take far
// fewer SX operations than ABA plus computeMinverse.
#include "rigid_body.hpp"

#include "pinocchio/algorithm/cholesky.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/rnea.hpp"

namespace graybox {

std::vector<SX> cholesky_terms(const ModelSX& model, const SX& q, const SX& v, const SX& tau,
                               const SX& J) {
  DataSX data(model);
  const VectorSX qe = to_eigen(q), ve = to_eigen(v), te = to_eigen(tau);
  pinocchio::crba(model, data, qe, pinocchio::Convention::WORLD);
  SX M = symmetric_from_upper(data.M);
  VectorSX nle = pinocchio::nonLinearEffects(model, data, qe, ve);
  pinocchio::cholesky::decompose(model, data);
  VectorSX rhs = te - nle;
  pinocchio::cholesky::solve(model, data, rhs);
  MatrixSX jt(model.nv, J.size1());
  for (casadi_int r = 0; r < J.size1(); ++r)
    for (casadi_int c = 0; c < model.nv; ++c) jt(c, r) = J(r, c);
  for (Eigen::Index r = 0; r < jt.cols(); ++r) {
    VectorSX col = jt.col(r);
    pinocchio::cholesky::solve(model, data, col);
    jt.col(r) = col;
  }
  return {M, to_sx(nle), to_sx(rhs), to_sx(jt)};
}

}  // namespace graybox
