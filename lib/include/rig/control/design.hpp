#pragma once
// The design document (rig.design/1) and the gains it gives (rig.gains/1).
#include <optional>
#include <string>
#include <vector>

#include "rig/control/plant.hpp"
#include "rig/control/riccati.hpp"
#include "rig/io/json.hpp"
#include "rig/io/json_writer.hpp"

namespace rig::control {

//! A state the board does not measure but reads as the backward difference over dt of a
//! measured one (the design's "board_rates": {"omega_j": "theta_j"}).
struct BoardRate {
  std::string state, of;
};

//! What to design: the plant, the weights, the outputs to integrate and the time domain.
struct Design {
  Plant plant;
  std::vector<std::string> integrated;   //!< outputs (or states) whose error is integrated; empty = plain LQR
  Eigen::MatrixXd C_integrated;          //!< the rows of C selecting them
  Eigen::MatrixXd Q, R, N;               //!< weights of the (augmented) state and the inputs
  std::optional<double> dt_s;            //!< discrete design when set
  std::string discretization = "zoh";    //!< with dt: "zoh" (weights taken as discrete) or "lqrd" (cost by Van Loan)
  double integral_scale = 1.0;           //!< multiplies K_integral after the solve (explicit; default none)
  std::vector<BoardRate> board_rates;    //!< how the board reads the states it does not measure
  std::string source;                    //!< the document's name
};

//! Reads a rig.design/1 document; data errors name the member and the expectation. A document
//! with "alias_of" (and only a name and comments beside it) stands for the design it names.
Design read_design(const io::Document& doc);
//! The default design of a plant: the document "<plant>-lqi" in share/rig with its plant replaced.
Design default_design(const Plant& plant);

//! The designed gains and how they were found.
struct Gains {
  std::string plant, method;
  std::optional<double> dt_s;
  std::vector<std::string> states, inputs, integrated;
  Eigen::MatrixXd A, B, Q, R, N;         //!< the problem solved (augmented, discretized)
  RiccatiSolution solution;              //!< X, K (of the solve), poles, residual
  Eigen::MatrixXd K_state, K_integral;   //!< K_integral scaled by integral_scale
  double integral_scale = 1.0;
  //! The design's board_rates and, for a discrete design that has them, the poles of the loop
  //! the board runs on K_state and K_integral (rig/control/board_loop.hpp); empty otherwise.
  std::vector<BoardRate> board_rates;
  Eigen::VectorXcd board_loop_poles;
};

//! Solves a design: LQR or LQI, continuous or discrete.
Gains design_gains(const Design& d);

//! Gain entries smaller than this times the largest entry of their matrix are written as 0: the
//! Riccati solve leaves ~1e-28 where a decoupled plant's gain is exactly zero.
inline constexpr double negligible_gain = 1e-15;
//! K with its negligible entries set to exactly 0 (every gain matrix is written through this).
Eigen::MatrixXd without_negligible(const Eigen::MatrixXd& K);

//! The rig.gains/1 document of a design.
io::OrderedJson gains_json(const Gains& g, const std::string& generator);
//! Reads a rig.gains/1 document (the gains and, where the file keeps them, the solve's record);
//! gain matrices must match the named states, inputs and integrated outputs.
Gains read_gains(const io::Document& doc);
//! Reads a rig.gains/1 file; a missing file exits 66.
Gains load_gains(const std::string& path);

//! How the C header of gains is written (rig/io/c_header.hpp style).
struct HeaderOptions {
  std::string generator;        //!< the provenance, first comment line
  std::string name;             //!< identifier prefix; empty: the plant name in capitals
  std::string scalar = "float"; //!< float or double
  int precision = 0;            //!< significant digits; 0: shortest round trip
};
//! The gains as a C header for the boards: NAME_STATES, NAME_INPUTS, NAME_INTEGRATED, NAME_DT_S and
//! the arrays NAME_K_STATE[inputs][states], NAME_K_INTEGRAL[inputs][integrated].
std::string gains_header(const Gains& g, const HeaderOptions& o);

} // namespace rig::control
