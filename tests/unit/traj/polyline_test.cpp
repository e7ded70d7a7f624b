#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

#include "rig/io/error.hpp"
#include "rig/traj/polyline.hpp"

using namespace rig::traj;

namespace {
std::vector<Waypoint> pts(std::initializer_list<Vec2> list) {
  std::vector<Waypoint> out;
  int i = 0;
  for (const auto& p : list) out.push_back({p, rig::Where{"test", static_cast<std::size_t>(++i), 1}});
  return out;
}
} // namespace

TEST_CASE("polyline: a right-angle corner blended by a quarter circle") {
  const auto legs = make_polyline(pts({{0, 0}, {1, 0}, {1, 1}}), 0.2);
  REQUIRE(legs.size() == 1);
  const auto& path = *legs.front();
  CHECK(path.length() == doctest::Approx(2 - 0.4 + 0.2 * M_PI / 2).epsilon(1e-14));
  Vec2 t_prev = path.at(0).tangent;
  for (int i = 0; i <= 1000; ++i) {
    const PathPoint p = path.at(path.length() * i / 1000.0);
    const Vec2 q = p.p_world;
    // on the first leg, the blend arc about (0.8, 0.2), or the second leg
    const bool on_leg1 = std::fabs(q.y()) < 1e-14 && q.x() <= 0.8 + 1e-14;
    const bool on_arc = std::fabs((q - Vec2(0.8, 0.2)).norm() - 0.2) < 1e-14 && q.x() >= 0.8 - 1e-14 && q.y() <= 0.2 + 1e-14;
    const bool on_leg2 = std::fabs(q.x() - 1) < 1e-14 && q.y() >= 0.2 - 1e-14;
    CHECK((on_leg1 || on_arc || on_leg2));
    // tangent-continuous: the direction turns by at most the arc's share of one step
    CHECK((p.tangent - t_prev).norm() < 2 * path.length() / 1000.0 / 0.2);
    t_prev = p.tangent;
  }
  CHECK(path.at(path.length()).p_world == Vec2(1, 1));
}

TEST_CASE("polyline: collinear waypoints need no arc; radius 0 stops at each corner") {
  const auto straight = make_polyline(pts({{0, 0}, {1, 0}, {3, 0}}), 0.5);
  REQUIRE(straight.size() == 1);
  CHECK(straight.front()->length() == doctest::Approx(3));
  const auto sharp = make_polyline(pts({{0, 0}, {1, 0}, {1, 2}}), 0);
  REQUIRE(sharp.size() == 2);
  CHECK(sharp[0]->length() == doctest::Approx(1));
  CHECK(sharp[1]->length() == doctest::Approx(2));
}

TEST_CASE("polyline: errors name the waypoint") {
  const auto code_of = [](const std::vector<Waypoint>& w, double r) {
    try {
      (void)make_polyline(w, r);
    } catch (const rig::Error& e) {
      return std::pair(e.code(), e.where().line);
    }
    return std::pair(rig::Exit::ok, std::size_t{0});
  };
  // a repeated waypoint (the third)
  CHECK(code_of(pts({{0, 0}, {1, 0}, {1, 0}}), 0.1) == std::pair(rig::Exit::data, std::size_t{3}));
  // a reversal at the second
  CHECK(code_of(pts({{0, 0}, {1, 0}, {0, 0}}), 0.1) == std::pair(rig::Exit::data, std::size_t{2}));
  // a radius too large for the 1 m legs around a right angle (needs 2 m of each)
  CHECK(code_of(pts({{0, 0}, {1, 0}, {1, 1}}), 2) == std::pair(rig::Exit::data, std::size_t{2}));
  CHECK(code_of(pts({{0, 0}}), 0.1).first == rig::Exit::data);
}

TEST_CASE("waypoints from CSV: x and y by name, errors at file:line:col") {
  std::istringstream ok("# made by hand\nid,y,x\n1,0,0\n2,0,1\n3,1,1\n");
  const auto w = read_waypoints(ok, "w.csv");
  REQUIRE(w.size() == 3);
  CHECK(w[2].p_world == Vec2(1, 1));
  CHECK(w[2].where.line == 5);
  const auto fails = [](const std::string& text) {
    std::istringstream in(text);
    try {
      (void)read_waypoints(in, "w.csv");
    } catch (const rig::Error& e) {
      return e;
    }
    return rig::Error(rig::Exit::ok, "");
  };
  const rig::Error missing = fails("x,z\n0,0\n1,1\n");
  CHECK(missing.code() == rig::Exit::data);
  CHECK(missing.message().find("'y'") != std::string::npos);
  const rig::Error nan = fails("x,y\n0,0\n1,nan\n");
  CHECK(nan.code() == rig::Exit::data);
  CHECK(nan.where().line == 3);
  CHECK(nan.where().col == 3);
  const rig::Error word = fails("x,y\n0,0\none,1\n");
  CHECK(word.code() == rig::Exit::data);
  CHECK(word.where().line == 3);
  CHECK(fails("x,y\n0,0\n").code() == rig::Exit::data);
}
