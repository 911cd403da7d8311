// graybox's Pinocchio-on-casadi::SX extension: C ABI, model loading and parameterization.
//
// PyPI's `pin` wheel ships no `pinocchio.casadi` bindings, but it ships every header needed to
// instantiate Pinocchio's algorithms on casadi::SX. This extension does that and exposes a tiny
// C ABI, called from Python through ctypes: a serialized pinocchio::Model goes in, a serialized
// casadi::Function comes out. It is compiled once per installed pin/casadi version (see
// graybox/symbolic/native_build.py), never once per robot.
//
// The Function is generic: every physical parameter is a symbolic input, so that Python decides
// which are trainable and substitutes constants (folded away by SX) for the others.
//
//   rigid_body(q[nq], v[nv], tau[nv], p[np]) ->
//     M[nv x nv], nle[nv], ddq[nv] (ABA), Minv[nv x nv], J[6 nf x nv], Jdot_v[6 nf],
//     frame_pos[3 nf], ddq_chol[nv] (= M^-1 (tau - nle) by sparse Cholesky),
//     Minv_Jt[nv x 6 nf] (= M^-1 J^T by sparse Cholesky)
//
//   p = [ for joint i = 1..njoints-1: pi_i (10: Pinocchio's dynamic parameters m, mc, I),
//                                     t_i (3: joint placement translation in the parent),
//         for each requested frame f: t_f (3: frame placement translation in its joint),
//         gravity (3: linear gravity in the world frame),
//         armature (nv: reflected rotor inertia added to the mass matrix's diagonal) ]
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "rigid_body.hpp"

#include "pinocchio/serialization.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"

namespace graybox {

VectorSX to_eigen(const SX& s) {
  VectorSX out(s.size1());
  for (casadi_int i = 0; i < s.size1(); ++i) out[i] = s(i);
  return out;
}

SX to_sx(const MatrixSX& m) {
  SX out = SX::zeros(m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out(i, j) = m(i, j);
  return out;
}

namespace {

char* copy_string(const std::string& s) {
  char* out = static_cast<char*>(std::malloc(s.size() + 1));
  std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}

pinocchio::Model load_model(const char* model_text) {
  pinocchio::Model model;
  model.loadFromString(std::string(model_text));
  return model;
}

std::string build_rigid_body(const pinocchio::Model& model_d, const std::vector<int>& frames) {
  ModelSX model = model_d.cast<SX>();
  const int nj = model.njoints, nf = static_cast<int>(frames.size());
  for (int f : frames)
    if (f < 0 || f >= model.nframes) throw std::runtime_error("frame index out of range");

  const int np = 13 * (nj - 1) + 3 * nf + 3 + model.nv;
  SX q = SX::sym("q", model.nq), v = SX::sym("v", model.nv), tau = SX::sym("tau", model.nv);
  SX p = SX::sym("p", np);
  int k = 0;
  for (int i = 1; i < nj; ++i) {
    Eigen::Matrix<SX, 10, 1> pi;
    for (int j = 0; j < 10; ++j) pi[j] = p(k++);
    model.inertias[i] = pinocchio::InertiaTpl<SX>::FromDynamicParameters(pi);
    for (int j = 0; j < 3; ++j) model.jointPlacements[i].translation()[j] = p(k++);
  }
  for (int f : frames)
    for (int j = 0; j < 3; ++j) model.frames[f].placement.translation()[j] = p(k++);
  for (int j = 0; j < 3; ++j) model.gravity.linear()[j] = p(k++);
  for (int j = 0; j < model.nv; ++j) model.armature[j] = p(k++);  // crba, aba add it

  const std::vector<SX> kin = frame_terms(model, q, v, frames);          // J, Jdot_v, pos
  const std::vector<SX> art = articulated_terms(model, q, v, tau);        // ddq, Minv
  const std::vector<SX> chol = cholesky_terms(model, q, v, tau, kin[0]);  // M, nle, ddq, MinvJt
  casadi::Function fn("rigid_body", {q, v, tau, p},
                      {chol[0], chol[1], art[0], art[1], kin[0], kin[1], kin[2], chol[2], chol[3]},
                      {"q", "v", "tau", "p"},
                      {"M", "nle", "ddq", "Minv", "J", "Jdot_v", "frame_pos", "ddq_chol", "Minv_Jt"});
  return fn.serialize();
}

std::string build_integrate(const pinocchio::Model& model_d) {
  ModelSX model = model_d.cast<SX>();
  SX q = SX::sym("q", model.nq), dq = SX::sym("dq", model.nv);
  VectorSX out(model.nq);
  pinocchio::integrate(model, to_eigen(q), to_eigen(dq), out);
  casadi::Function fn("integrate", {q, dq}, {to_sx(out)}, {"q", "dq"}, {"q_next"});
  return fn.serialize();
}

template <class F>
int guarded(char** out, F&& body) {
  try {
    *out = copy_string(body());
    return 0;
  } catch (const std::exception& e) {
    *out = copy_string(e.what());
    return 1;
  }
}

}  // namespace
}  // namespace graybox

extern "C" {

// Each entry point returns 0 and a serialized casadi::Function in *out, or 1 and an error
// message in *out. The caller releases *out with gb_free.
int gb_rigid_body(const char* model_text, const int* frames, int n_frames, char** out) {
  return graybox::guarded(out, [&] {
    return graybox::build_rigid_body(graybox::load_model(model_text),
                                     std::vector<int>(frames, frames + n_frames));
  });
}

int gb_integrate(const char* model_text, char** out) {
  return graybox::guarded(out, [&] { return graybox::build_integrate(graybox::load_model(model_text)); });
}

void gb_free(char* p) { std::free(p); }

const char* gb_abi() { return "graybox-rigid-body/3"; }
}
