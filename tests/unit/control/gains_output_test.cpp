// The gains as written: negligible entries as exact zeros (JSON and header alike), and the C
// header in the house style (rig/io/c_header.hpp) with literals that read back exactly.
#include <cstdlib>
#include <regex>
#include <string>

#include <doctest/doctest.h>

#include "rig/control/design.hpp"
#include "rig/io/data.hpp"
#include "rig/io/error.hpp"

using namespace rig::control;

namespace {
HeaderOptions header(std::string name = "", std::string scalar = "float") {
  HeaderOptions o;
  o.generator = "lqi-gains 0.1.0 design airsat-lqi";
  o.name = std::move(name);
  o.scalar = std::move(scalar);
  return o;
}
Gains thesis_gains() { return design_gains(read_design(rig::io::load_json(rig::io::find_data("airsat-lqi", rig::io::DataKind::design).string()))); }

// the numbers of one C array initializer "NAME[..][..] = { { a, b }, ... };" in order
std::vector<std::string> literals_of(const std::string& header, const std::string& name) {
  const auto start = header.find(name + "[");
  REQUIRE(start != std::string::npos);
  const auto open = header.find("= {", start), close = header.find("};", start);
  const std::string body = header.substr(open + 3, close - open - 3);
  std::vector<std::string> out;
  const std::regex number(R"([-+0-9.eE]+[fF]?)");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), number); it != std::sregex_iterator(); ++it) out.push_back(it->str());
  return out;
}
} // namespace

TEST_CASE("without_negligible: entries below 1e-15 of their matrix's largest become exactly 0, relative to that matrix") {
  Eigen::MatrixXd K(2, 3);
  K << 2.0, 1e-16, -3e-15, -1.9e-15, 0.0, -4.0;
  const Eigen::MatrixXd Z = without_negligible(K);
  CHECK(Z(0, 0) == 2.0);
  CHECK(Z(1, 2) == -4.0);
  CHECK(Z(0, 1) == 0.0);       // 1e-16 < 4e-15
  CHECK(Z(1, 0) == 0.0);       // |-1.9e-15| < 4e-15
  CHECK(Z(0, 2) == 0.0);       // |-3e-15| < 4e-15
  CHECK(!std::signbit(Z(0, 2))); // exactly +0, not -0
  // the threshold is relative: a matrix of tiny gains keeps them, only its residues go
  Eigen::MatrixXd T(1, 3);
  T << 1e-30, 2e-45, -5e-46;
  const Eigen::MatrixXd U = without_negligible(T);
  CHECK(U(0, 0) == 1e-30);
  CHECK(U(0, 1) == 2e-45);     // 2e-15 of the largest: kept
  CHECK(U(0, 2) == 0.0);
  // all zeros and empty matrices pass unchanged
  CHECK(without_negligible(Eigen::MatrixXd::Zero(2, 2)).isZero(0));
  CHECK(without_negligible(Eigen::MatrixXd(0, 0)).size() == 0);
}

TEST_CASE("the decoupled Airsat's gains are written with exact zeros off its couplings, in JSON and header") {
  const Gains g = thesis_gains();
  // the solve leaves residues where x, y and theta do not couple
  REQUIRE(g.K_state(0, 1) != 0.0);
  REQUIRE(std::abs(g.K_state(0, 1)) < 1e-20);
  const rig::io::OrderedJson j = gains_json(g, "test");
  for (const char* name : {"K", "K_state", "K_integral"}) {
    CAPTURE(name);
    const auto& M = j[name];
    CHECK(M[0][1].get<double>() == 0.0);
    CHECK(M[1][0].get<double>() == 0.0);
    CHECK(M[2][0].get<double>() == 0.0);
    CHECK(M[0][0].get<double>() != 0.0);
    CHECK(M[2][2].get<double>() != 0.0);
  }
  // the small but real theta gains stay
  CHECK(j["K_integral"][2][2].get<double>() == g.K_integral(2, 2));
  CHECK(j["K_state"][0][0].get<double>() == g.K_state(0, 0));
  const std::string h = gains_header(g, header());
  const auto k = literals_of(h, "AIRSAT_K_STATE");
  REQUIRE(k.size() == 18);
  CHECK(k[1] == "0.0f");
  CHECK(k[6] == "0.0f");
  CHECK(h.find("e-2") == std::string::npos); // no 1e-28 left anywhere
}

TEST_CASE("gains header: guard, defines, float arrays whose literals read back to the same float") {
  const Gains g = thesis_gains();
  const std::string h = gains_header(g, header());
  CHECK(h.rfind("/* lqi-gains 0.1.0 design airsat-lqi: ", 0) == 0);
  CHECK(h.find("#ifndef AIRSAT_GAINS_H\n#define AIRSAT_GAINS_H\n") != std::string::npos);
  CHECK(h.find("#define AIRSAT_STATES 6\n#define AIRSAT_INPUTS 3\n#define AIRSAT_INTEGRATED 3\n#define AIRSAT_DT_S 0.0f\n") !=
        std::string::npos);
  CHECK(h.find("static const float AIRSAT_K_STATE[AIRSAT_INPUTS][AIRSAT_STATES] = {") != std::string::npos);
  CHECK(h.find("static const float AIRSAT_K_INTEGRAL[AIRSAT_INPUTS][AIRSAT_INTEGRATED] = {") != std::string::npos);
  const std::string end = "\n#endif /* AIRSAT_GAINS_H */\n";
  REQUIRE(h.size() > end.size());
  CHECK(h.substr(h.size() - end.size()) == end);
  CHECK(h.find("#pragma") == std::string::npos);
  const Eigen::MatrixXd K = without_negligible(g.K_state);
  const auto k = literals_of(h, "AIRSAT_K_STATE");
  REQUIRE(k.size() == 18);
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index c = 0; c < 6; ++c) {
      const std::string& lit = k[static_cast<std::size_t>(i * 6 + c)];
      CAPTURE(lit);
      CHECK(lit.back() == 'f');
      CHECK(std::strtof(lit.c_str(), nullptr) == static_cast<float>(K(i, c)));
    }
}

TEST_CASE("gains header: double literals read back to the same double; a prefix names everything; a bad one is refused") {
  const Gains g = thesis_gains();
  const std::string h = gains_header(g, header("ctl", "double"));
  CHECK(h.find("#ifndef CTL_GAINS_H\n") != std::string::npos);
  CHECK(h.find("#define CTL_DT_S 0.0\n") != std::string::npos);
  CHECK(h.find("static const double ctl_K_STATE[CTL_INPUTS][CTL_STATES] = {") != std::string::npos);
  const Eigen::MatrixXd K = without_negligible(g.K_integral);
  const auto k = literals_of(h, "ctl_K_INTEGRAL");
  REQUIRE(k.size() == 9);
  for (std::size_t n = 0; n < k.size(); ++n) {
    CAPTURE(k[n]);
    CHECK(k[n].back() != 'f');
    CHECK(std::strtod(k[n].c_str(), nullptr) == K(static_cast<Eigen::Index>(n / 3), static_cast<Eigen::Index>(n % 3)));
  }
  // a prefix ending in '_' is not doubled
  CHECK(gains_header(g, header("AIRSAT_")).find(" AIRSAT_K_STATE[AIRSAT_INPUTS]") != std::string::npos);
  for (const char* bad : {"9x", "a-b", "x y", "ä"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS((void)gains_header(g, header(bad)), rig::Error);
  }
  CHECK_THROWS_AS((void)gains_header(g, header("", "half")), rig::Error);
}
