// Frame kinematics on casadi::SX from Pinocchio's own algorithms.
#include "rigid_body.hpp"

#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/kinematics.hpp"

namespace graybox {

std::vector<SX> frame_terms(const ModelSX& model, const SX& q, const SX& v, const std::vector<int>& frames) {
  DataSX data(model);
  const int nv = model.nv, nf = static_cast<int>(frames.size());
  const VectorSX qe = to_eigen(q), ve = to_eigen(v);
  SX J = SX::zeros(6 * nf, nv), Jdot_v = SX::zeros(6 * nf), pos = SX::zeros(3 * nf);
  // The classical acceleration at zero joint acceleration is Jdot * v.
  pinocchio::forwardKinematics(model, data, qe, ve, VectorSX::Constant(nv, SX(0)));
  pinocchio::updateFramePlacements(model, data);
  for (int a = 0; a < nf; ++a) {
    MatrixSX Jf = MatrixSX::Constant(6, nv, SX(0));
    pinocchio::computeFrameJacobian(model, data, qe, frames[a], pinocchio::LOCAL_WORLD_ALIGNED, Jf);
    const auto acc = pinocchio::getFrameClassicalAcceleration(
      model, data, frames[a], pinocchio::LOCAL_WORLD_ALIGNED).toVector();
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < nv; ++c) J(6 * a + r, c) = Jf(r, c);
      Jdot_v(6 * a + r) = acc[r];
    }
    for (int r = 0; r < 3; ++r) pos(3 * a + r) = data.oMf[frames[a]].translation()[r];
  }
  return {J, Jdot_v, pos};
}

}  // namespace graybox
