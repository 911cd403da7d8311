// Shared declarations of graybox's Pinocchio-on-casadi::SX extension (see api.cpp).
#pragma once

#include <string>
#include <vector>

#include <casadi/casadi.hpp>

#include "pinocchio/autodiff/casadi.hpp"
#include "pinocchio/multibody.hpp"

namespace graybox {

using SX = casadi::SX;
using ModelSX = pinocchio::ModelTpl<SX>;
using DataSX = pinocchio::DataTpl<SX>;
using VectorSX = Eigen::Matrix<SX, Eigen::Dynamic, 1>;
using MatrixSX = Eigen::Matrix<SX, Eigen::Dynamic, Eigen::Dynamic>;

VectorSX to_eigen(const SX& s);
SX to_sx(const MatrixSX& m);

// Pinocchio fills only the upper triangle of M and Minv: mirror it. Defined in dynamics.cpp.
SX symmetric_from_upper(const MatrixSX& m);

// ddq of ABA, Minv (full, symmetric). Defined in dynamics.cpp.
std::vector<SX> articulated_terms(const ModelSX& model, const SX& q, const SX& v, const SX& tau);

// M (full), nle = b + g, M^-1 (tau - nle) and M^-1 J^T by sparse Cholesky. In cholesky.cpp.
std::vector<SX> cholesky_terms(const ModelSX& model, const SX& q, const SX& v, const SX& tau,
                               const SX& J);

// J [6 nf x nv], Jdot_v [6 nf], frame_pos [3 nf], all LOCAL_WORLD_ALIGNED. Defined in frames.cpp.
std::vector<SX> frame_terms(const ModelSX& model, const SX& q, const SX& v, const std::vector<int>& frames);

}  // namespace graybox
