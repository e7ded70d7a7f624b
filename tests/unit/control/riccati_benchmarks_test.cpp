// The CAREX and DAREX benchmark collections (SLICOT BB01AD/BB02AD; fixtures/make_benchmarks.py):
// on every example with an exact solution, rig's relative error in X is no worse than the
// better of scipy's and Octave's (fixtures/riccati_peers_octave.json), and <= 1e-12 on the
// well-conditioned ones; without an exact solution, the residual is no worse than the peers'.
#include <filesystem>
#include <fstream>
#include <map>

#include <Eigen/LU>
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rig/control/riccati.hpp"

namespace {

using Json = nlohmann::json;
const std::filesystem::path fixtures = std::filesystem::path(__FILE__).parent_path() / "fixtures";

Json load(const char* name) {
  std::ifstream in(fixtures / name);
  REQUIRE_MESSAGE(in.good(), "missing fixture ", name);
  return Json::parse(in);
}

Eigen::MatrixXd mat(const Json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) m(i, k) = j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
  return m;
}

// examples well conditioned at their default parameters (the collections' descriptions)
bool well_conditioned(const std::string& collection, int index) {
  if (collection == "CAREX") return index == 1 || index == 2 || index == 16;
  return index == 1 || index == 5 || index == 15;
}

// a rounding-level floor: errors below it are all "exact" (a few ulps of the entries)
constexpr double floor_error = 4e-16 * 4;

} // namespace

TEST_CASE("CAREX and DAREX: rig is no worse than the better of scipy and Octave") {
  const Json bench = load("riccati_benchmarks.json");
  const Json octave = load("riccati_peers_octave.json");
  std::map<std::pair<std::string, int>, Json> oct;
  for (const auto& p : octave["problems"]) oct[{p["collection"].get<std::string>(), p["index"].get<int>()}] = p;
  int checked = 0;
  for (const auto& p : bench["problems"]) {
    const std::string coll = p["collection"];
    const int index = p["index"];
    CAPTURE(coll);
    CAPTURE(index);
    rig::control::RiccatiProblem prob{mat(p["A"]), mat(p["B"]), mat(p["Q"]), mat(p["R"]), mat(p["N"])};
    const bool discrete = p["equation"] == "dare";
    // refused by design: R singular (DAREX 3, 4; rig requires R > 0: exit 65), and CAREX 11 at
    // its default eps = 0, whose closed loop A - GX has eigenvalues +-i (Hamiltonian eigenvalues
    // on the imaginary axis, so no stabilizing solution: exit 1); the peers return X anyway
    const bool singular_r = coll == "DAREX" && (index == 3 || index == 4);
    if (singular_r || (coll == "CAREX" && index == 11)) {
      try {
        (void)(discrete ? rig::control::dare(prob) : rig::control::care(prob));
        FAIL("expected a refusal");
      } catch (const rig::Error& e) {
        CHECK(e.code() == (singular_r ? rig::Exit::data : rig::Exit::failed));
        MESSAGE(fmt::format("{} {}: refused ({}); scipy error {:.2e}, octave {:.2e}", coll, index, e.message(),
                            p["scipy"].value("error", -1.0), oct.at({coll, index}).value("error", -1.0)));
      }
      continue;
    }
    const rig::control::RiccatiSolution s = discrete ? rig::control::dare(prob) : rig::control::care(prob);
    const Json& sp = p["scipy"];
    const Json& op = oct.at({coll, index});
    double err = -1.0;
    if (!p["X"].is_null()) {
      const Eigen::MatrixXd Xe = mat(p["X"]);
      err = (s.X - Xe).norm() / Xe.norm();
    } else if (coll == "CAREX" && index == 17) {
      err = std::abs(s.X(0, s.X.cols() - 1) - 1.0);
    }
    const double best_res = std::min(sp.value("residual", 1.0), op.value("residual", 1.0));
    if (err >= 0) {
      const double best = std::min(sp.value("error", 1.0), op.value("error", 1.0));
      MESSAGE(fmt::format("{} {:2}: error rig {:.2e} scipy {:.2e} octave {:.2e}; residual rig {:.2e} best peer {:.2e}", coll, index,
                          err, sp.value("error", -1.0), op.value("error", -1.0), s.residual, best_res));
      CHECK(err <= std::max(best, floor_error));
      if (well_conditioned(coll, index)) CHECK(err <= 1e-12);
    } else {
      MESSAGE(fmt::format("{} {:2}: residual rig {:.2e} scipy {:.2e} octave {:.2e}", coll, index, s.residual,
                          sp.value("residual", -1.0), op.value("residual", -1.0)));
      CHECK(s.residual <= std::max(best_res, floor_error));
    }
    ++checked;
  }
  CHECK(checked >= 28);
}
