// The thesis's LQI design against Octave's lqr, the shipped design document, and the design
// options (integral scale, discrete time, lqrd, Bryson weights).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>

#include "fixture.hpp"
#include "rig/control/design.hpp"
#include "rig/control/lqr.hpp"
#include "rig/io/data.hpp"
#include "rig/io/json.hpp"

using namespace rig::control;

namespace {
Design thesis() { return read_design(rig::io::load_json(rig::io::find_data("airsat-lqi", rig::io::DataKind::design).string())); }
} // namespace

TEST_CASE("the thesis's LQI design matches Octave's lqr to 1e-9 relative") {
  const auto oct = rig::test::fixture("thesis_lqr_octave.json");
  // the same plant as the Octave script: Iz from the frame
  const Design d = thesis();
  CHECK(d.plant.model.B(5, 2) == doctest::Approx(1.0 / oct["inertia_kgm2"].get<double>()).epsilon(1e-15));
  const Gains g = design_gains(d);
  const Eigen::MatrixXd K = rig::test::matrix(oct["K"]);
  const Eigen::MatrixXd X = rig::test::matrix(oct["X"]);
  CHECK(rig::test::rel_diff(g.solution.K, K) < 1e-9);
  CHECK(rig::test::rel_diff(g.solution.X, X) < 1e-9);
  CHECK(g.solution.residual < 1e-14);
  // each gain entry that matters, not only the norm
  for (Eigen::Index i = 0; i < K.rows(); ++i)
    for (Eigen::Index j = 0; j < K.cols(); ++j)
      if (std::abs(K(i, j)) > 1e-12) CHECK(g.solution.K(i, j) == doctest::Approx(K(i, j)).epsilon(1e-9));
  CHECK(g.K_state.cols() == 6);
  CHECK(g.K_integral.cols() == 3);
  CHECK(g.method == "lqi-continuous");
  for (Eigen::Index i = 0; i < g.solution.poles.size(); ++i) CHECK(g.solution.poles(i).real() < 0);
}

TEST_CASE("integral_scale multiplies only K_integral, and is echoed") {
  Design d = thesis();
  const Gains g1 = design_gains(d);
  d.integral_scale = 1e-4;
  const Gains g2 = design_gains(d);
  CHECK(rig::test::rel_diff(g2.K_integral, 1e-4 * g1.K_integral) < 1e-15);
  CHECK(rig::test::rel_diff(g2.K_state, g1.K_state) < 1e-15);
  CHECK(rig::test::rel_diff(g2.solution.K, g1.solution.K) < 1e-15);
  CHECK(gains_json(g2, "test")["integral_scale"].get<double>() == 1e-4);
}

TEST_CASE("discrete LQI at 10 Hz: a stable closed loop whose gain tends to the continuous one as dt -> 0") {
  Design d = thesis();
  d.dt_s = 0.1;
  const Gains g = design_gains(d);
  CHECK(g.method == "lqi-discrete-zoh");
  for (Eigen::Index i = 0; i < g.solution.poles.size(); ++i) CHECK(std::abs(g.solution.poles(i)) < 1.0);
  // the integrator rows: z[k+1] = z[k] - dt C x[k]
  CHECK(g.A(6, 0) == doctest::Approx(-0.1));
  CHECK(g.A(6, 6) == 1.0);
  d.dt_s.reset();
  const Gains cont = design_gains(d);
  // lqrd samples the cost with the plant, so its gain tends to the continuous one as dt -> 0
  d.dt_s = 1e-3;
  d.discretization = "lqrd";
  const Gains lq = design_gains(d);
  CHECK(lq.method == "lqi-lqrd");
  CHECK(rig::test::rel_diff(lq.K_state, cont.K_state) < 0.05);
  CHECK(lq.solution.residual < 1e-12);
}

TEST_CASE("lqrd's discrete cost of a double integrator (Van Loan) against its closed form") {
  // A = [0 1; 0 0], B = [0; 1], Q = I, R = 1, dt = h: Qd = [h, h^2/2; h^2/2, h + h^3/3],
  // Nd = [h^3/6; h^2/2 + h^4/8], Rd = 1 h + h^3/3 + h^5/20 (integrals of e^{Fs}' W e^{Fs})
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double h = 0.2;
  const DiscreteCost c = discretize_cost(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1),
                                         Eigen::MatrixXd::Zero(2, 1), h);
  CHECK(c.Qd(0, 0) == doctest::Approx(h).epsilon(1e-14));
  CHECK(c.Qd(0, 1) == doctest::Approx(h * h / 2).epsilon(1e-14));
  CHECK(c.Qd(1, 1) == doctest::Approx(h + h * h * h / 3).epsilon(1e-14));
  CHECK(c.Nd(0, 0) == doctest::Approx(h * h * h / 6).epsilon(1e-14));
  CHECK(c.Nd(1, 0) == doctest::Approx(h * h / 2 + std::pow(h, 4) / 8).epsilon(1e-14));
  CHECK(c.Rd(0, 0) == doctest::Approx(h + std::pow(h, 3) / 3 + std::pow(h, 5) / 20).epsilon(1e-14));
}

TEST_CASE("Bryson's rule: the thesis's Table 7.1 maxima give diag(1/max^2); a bad maximum names its index") {
  Eigen::VectorXd e(9), u(3);
  e << 0.04, 0.04, 1, 0.004, 0.004, 0.1, 0.04, 0.04, 100;
  u << 0.16, 0.16, 0.15;
  const Weights w = bryson(e, u);
  CHECK(w.Q(0, 0) == doctest::Approx(625));
  CHECK(w.Q(3, 3) == doctest::Approx(62500));
  CHECK(w.Q(8, 8) == doctest::Approx(1e-4));
  CHECK(w.R(2, 2) == doctest::Approx(1 / 0.0225));
  CHECK(w.Q(0, 1) == 0.0);
  e(4) = 0;
  CHECK_THROWS_WITH_AS(bryson(e, u), doctest::Contains("max_errors[4]"), rig::Error);
}

TEST_CASE("the default design of --plant airsat is the thesis design") {
  const Design d = default_design(load_plant("airsat"));
  const Gains a = design_gains(d), b = design_gains(thesis());
  CHECK(rig::test::rel_diff(a.solution.K, b.solution.K) == 0.0);
  CHECK(d.integrated == std::vector<std::string>{"x", "y", "theta"});
}

namespace {
Design shipped(const char* name) {
  rig::io::Document doc = rig::io::load_json(rig::io::find_data(name, rig::io::DataKind::design).string());
  doc.name = name;
  return read_design(doc);
}
} // namespace

TEST_CASE("the two non-rigid joints: stable discrete LQIs from their shipped designs, and stable boards' loops") {
  for (const char* name : {"joint1-lqi", "joint2-lqi"}) {
    CAPTURE(name);
    const Design d = shipped(name);
    const Gains g = design_gains(d);
    REQUIRE(d.dt_s.has_value());
    for (Eigen::Index i = 0; i < g.solution.poles.size(); ++i) CHECK(std::abs(g.solution.poles(i)) < 1.0);
    CHECK(g.K_integral.cols() == 1);
    CHECK(g.solution.residual < 1e-12);
    // the board reads omega_j as the difference of theta_j: one more pole, every one inside the circle
    REQUIRE(g.board_rates.size() == 1);
    CHECK(g.board_rates[0].state == "omega_j");
    CHECK(g.board_rates[0].of == "theta_j");
    REQUIRE(g.board_loop_poles.size() == 5);
    for (Eigen::Index i = 0; i < g.board_loop_poles.size(); ++i) CHECK(std::abs(g.board_loop_poles(i)) < 1.0);
  }
  // the lower joint's motor (no planetary gear) is not the upper one's: other gains
  CHECK(rig::test::rel_diff(design_gains(shipped("joint1-lqi")).solution.K, design_gains(shipped("joint2-lqi")).solution.K) > 0.1);
}

TEST_CASE("joint-lqi, the upper joint design's former name, is an alias: joint1-lqi's gains, under its own name") {
  const Design alias = shipped("joint-lqi"), real = shipped("joint1-lqi");
  CHECK(alias.source == "joint-lqi");
  CHECK(alias.plant.name == real.plant.name);
  const Gains a = design_gains(alias), b = design_gains(real);
  CHECK(a.solution.K == b.solution.K);
  CHECK(a.board_loop_poles == b.board_loop_poles);
  // and as the default design of --plant joint
  CHECK(design_gains(default_design(load_plant("joint"))).solution.K == b.solution.K);
}


namespace {
std::string design_error(const std::string& text) {
  try {
    (void)read_design(rig::io::parse_json(text, "d.json"));
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::data);
    return e.diagnostic("lqi-gains");
  }
  return {};
}
} // namespace

TEST_CASE("board_rates: each names a state of the plant and a measured state; an alias holds nothing else") {
  const std::string head = R"({"schema": "rig.design/1", "plant": {"A": [[0, 1], [0, 0]], "B": [[0], [1]], "states": ["p", "v"]},
"weights": {"Q": [1, 1], "R": [1]}, "dt": 0.1, "board_rates": )";
  CHECK(design_error(head + R"({"v": "p"}})").empty());
  CHECK(design_error(head + R"({"w": "p"}})").find("/board_rates: \"w\" is not a state of the plant (states: p, v)") != std::string::npos);
  CHECK(design_error(head + R"({"v": "q"}})").find("expected a state of the plant (p, v)") != std::string::npos);
  CHECK(design_error(head + R"({"v": "v"}})").find("expected a measured state") != std::string::npos);
  CHECK(design_error(head + R"({"v": "p", "p": "v"}})").find("expected a measured state") != std::string::npos);
  CHECK(design_error(head + R"(["v", "p"]})").find("expected an object") != std::string::npos);
  CHECK(design_error(R"({"schema": "rig.design/1", "alias_of": "joint1-lqi", "dt": 0.1})").find("unknown") != std::string::npos);
  CHECK(design_error(R"({"schema": "rig.design/1", "alias_of": "joint-lqi"})").find("not of another alias") != std::string::npos);
}

TEST_CASE("a design document: duplicate and unknown keys refused at their line:col, in the design and its plant") {
  const std::string plant = R"({"A": [[0, 1], [0, 0]], "B": [[0], [1]]})";
  const auto doc = [&](const std::string& weights, const std::string& p) {
    return "{\"schema\": \"rig.design/1\",\n\"plant\": " + p + ",\n\"weights\": " + weights + "}";
  };
  CHECK(design_error(doc(R"({"Q": [1, 1], "R": [1]})", plant)).empty());
  CHECK(design_error(doc(R"({"Q": [1, 1], "R": [1], "R": [2]})", plant)) ==
        "lqi-gains: d.json:3:36: /weights: duplicate key \"R\": it was given at 3:26 already");
  CHECK(design_error(doc(R"({"Q": [1, 1], "R": [1], "N_": [[0], [0]]})", plant)) ==
        "lqi-gains: d.json:3:36: /weights: unknown key \"N_\": did you mean \"N\"? expected one of Q, R, N, Q_max, R_max, bryson");
  // the plant given inline, as matrices
  CHECK(design_error(doc(R"({"Q": [1, 1], "R": [1]})", R"({"A": [[0, 1], [0, 0]], "B": [[0], [1]], "input": ["u"]})")) ==
        "lqi-gains: d.json:2:51: /plant: unknown key \"input\": did you mean \"inputs\"? expected one of name, A, B, C, D, states, inputs, outputs, "
        "dt, discretization, generator");
  CHECK(design_error(doc(R"({"Q": [1, 1], "R": [1]})", R"({"A": [[0, 1], [0, 0]], "A": [[0]], "B": [[0], [1]]})"))
            .find("d.json:2:34: /plant: duplicate key \"A\": it was given at 2:11 already") != std::string::npos);
  // a value is named by its path
  CHECK(design_error("{\"schema\": \"rig.design/1\", \"plant\": " + plant + ", \"weights\": {\"Q\": [1, 1], \"R\": [1]}, \"dt\": -1}") ==
        "lqi-gains: d.json:1:121: /dt is -1: expected a positive sample period in seconds, or null");
}

TEST_CASE("plant documents: each shape by its schema, the former rig.model/1 by its name, strictly") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "rig-plant-test";
  fs::create_directories(dir);
  const auto plant_error = [&](const std::string& text) {
    const fs::path f = dir / "p.json";
    std::ofstream(f) << text;
    try {
      (void)load_plant(f.string());
    } catch (const rig::Error& e) {
      return e.diagnostic("lqi-gains");
    }
    return std::string();
  };
  const std::string joint = R"("motor": {"R_ohm": 2, "k_Nm_per_sqrtW": 7, "Bv_Nms": 0.6}, "joint": {"K_Nm_per_rad": 10, "B_Nms_per_rad": 0.03, "J_kgm2": 0.003})";
  CHECK(plant_error(R"({"schema": "rig.joint-model/1", "name": "joint", )" + joint + "}").empty());
  CHECK(plant_error(R"({"schema": "rig.model/1", "name": "joint", )" + joint + "}").empty());
  // the former schema is ambiguous without the name
  CHECK(plant_error(R"({"schema": "rig.model/1", )" + joint + "}").find("not a plant") != std::string::npos);
  CHECK(plant_error(R"({"schema": "rig.joint-model/1", "motor": {"R_ohm": 2, "k_Nm_per_sqrtW": 7, "Bv_Nms": 0.6, "Bv_Nm": 1}, "joint": {}})")
            .find("p.json:1:91: /motor: unknown key \"Bv_Nm\": did you mean \"Bv_Nms\"?") != std::string::npos);
  CHECK(plant_error(R"({"schema": "rig.airsat-model/1", "body": {"mass_kg": 9.56, "inertia_kgm2": 0.2, "mass_kg": 9}})")
            .find("p.json:1:81: /body: duplicate key \"mass_kg\": it was given at 1:43 already") != std::string::npos);
  CHECK(plant_error(R"({"schema": "rig.airsat-model/1", "body": {"mass_kg": 9.56, "inertia": 0.2}})")
            .find("/body: unknown key \"inertia\"") != std::string::npos);
  CHECK(plant_error(R"({"schema": "rig.lti/1", "A": [[0]], "B": [[1]], "dtt": 1})").find("p.json:1:49: /: unknown key \"dtt\"") !=
        std::string::npos);
  // a bare document of matrices is a plant too, but not a discrete one (c2d's output)
  CHECK(plant_error(R"({"A": [[0]], "B": [[1]]})").empty());
  CHECK(plant_error(R"({"schema": "rig.lti/1", "A": [[1]], "B": [[0.1]], "dt": 0.1})") ==
        "lqi-gains: " + (dir / "p.json").string() + ":1:57: /dt is 0.1: expected a continuous plant (no dt); a discrete design takes the design's dt");
  CHECK(plant_error(R"({"A": [[0]], "B": [[1]], "D": [[0, 0]]})").find("/D/0: expected 1 numbers in a row, got 2") != std::string::npos);
  fs::remove_all(dir);
}
