// Bryson's rule (Bryson and Ho 1975; the thesis's section 4.2.4 and Table 7.1): each weight is
// the inverse square of the largest acceptable value of its state error or input.
#include <cmath>

#include <fmt/format.h>

#include "rig/control/lqr.hpp"
#include "rig/io/error.hpp"

namespace rig::control {

namespace {
Eigen::MatrixXd inverse_squares(const Eigen::VectorXd& v, const char* name) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(v.size(), v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!(v(i) > 0) || !std::isfinite(v(i)))
      fail_data(fmt::format("{}[{}] is {}: expected a positive, finite maximum", name, i, v(i)));
    D(i, i) = 1.0 / (v(i) * v(i));
  }
  return D;
}
} // namespace

Weights bryson(const Eigen::VectorXd& max_errors, const Eigen::VectorXd& max_inputs) {
  return {inverse_squares(max_errors, "max_errors"), inverse_squares(max_inputs, "max_inputs")};
}

} // namespace rig::control
