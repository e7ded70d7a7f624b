#include <doctest/doctest.h>

#include <cmath>

#include "rig/io/error.hpp"
#include "rig/traj/path.hpp"

using namespace rig::traj;

TEST_CASE("line: arc length is distance along it, end point exact") {
  const auto line = make_line({1, 2}, {4, 6});
  CHECK(line->length() == doctest::Approx(5).epsilon(1e-15));
  const PathPoint mid = line->at(2.5);
  CHECK(mid.p_world.x() == doctest::Approx(2.5).epsilon(1e-15));
  CHECK(mid.p_world.y() == doctest::Approx(4).epsilon(1e-15));
  CHECK(mid.tangent.x() == doctest::Approx(0.6));
  CHECK(mid.curvature_1pm == 0);
  const PathPoint end = line->at(line->length());
  CHECK(end.p_world.x() == 4);
  CHECK(end.p_world.y() == 6);
  // clamped outside [0, L]
  CHECK(line->at(-1).p_world.x() == 1);
  CHECK(line->at(99).p_world.y() == 6);
}

TEST_CASE("line: the same point twice is a usage error") {
  try {
    (void)make_line({1, 1}, {1, 1});
    FAIL("expected an error");
  } catch (const rig::Error& e) {
    CHECK(e.code() == rig::Exit::usage);
    CHECK(e.message().find("--from") != std::string::npos);
  }
}

TEST_CASE("arc by center: length R*|sweep|, points on the circle, signed curvature") {
  const auto arc = make_arc({1, -1}, 2, 0, -M_PI / 2);
  CHECK(arc->length() == doctest::Approx(M_PI).epsilon(1e-15));
  for (double s = 0; s <= arc->length(); s += 0.1) {
    const PathPoint p = arc->at(s);
    CHECK((p.p_world - Vec2(1, -1)).norm() == doctest::Approx(2).epsilon(1e-14));
    // the tangent is perpendicular to the radius, and turns clockwise
    CHECK(std::fabs(p.tangent.dot(p.p_world - Vec2(1, -1))) < 1e-13);
    CHECK(p.curvature_1pm == doctest::Approx(-0.5));
  }
  const PathPoint end = arc->at(arc->length());
  CHECK(end.p_world.x() == doctest::Approx(1).epsilon(1e-15));
  CHECK(end.p_world.y() == doctest::Approx(-3).epsilon(1e-15));
}

TEST_CASE("arc through three points: the circle through them, in their order") {
  // (0,0) (1,1) (2,0): center (1,0), radius 1, clockwise half circle
  const auto arc = make_arc_through({0, 0}, {1, 1}, {2, 0});
  CHECK(arc->length() == doctest::Approx(M_PI).epsilon(1e-14));
  CHECK(arc->at(arc->length() / 2).p_world.x() == doctest::Approx(1).epsilon(1e-14));
  CHECK(arc->at(arc->length() / 2).p_world.y() == doctest::Approx(1).epsilon(1e-14));
  CHECK(arc->at(0).curvature_1pm == doctest::Approx(-1));
  CHECK(std::fabs(arc->at(arc->length()).p_world.x() - 2) < 1e-14);
  CHECK(std::fabs(arc->at(arc->length()).p_world.y()) < 1e-14);
  // the same points the other way round turn counter-clockwise... through (1,-1) the long way
  const auto ccw = make_arc_through({0, 0}, {1, -1}, {2, 0});
  CHECK(ccw->at(0).curvature_1pm == doctest::Approx(1));
  // a three-quarter arc: the middle point decides which way round
  const auto big = make_arc_through({1, 0}, {-1, 0}, {0, -1});
  CHECK(big->length() == doctest::Approx(1.5 * M_PI).epsilon(1e-14));
}

TEST_CASE("arc through collinear or repeated points is a usage error naming --through") {
  for (auto pts : {std::array<Vec2, 3>{Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}, std::array<Vec2, 3>{Vec2(0, 0), Vec2(0, 0), Vec2(1, 0)},
                   std::array<Vec2, 3>{Vec2(0, 0), Vec2(3, 0), Vec2(1, 0)}}) {
    try {
      (void)make_arc_through(pts[0], pts[1], pts[2]);
      FAIL("expected an error");
    } catch (const rig::Error& e) {
      CHECK(e.code() == rig::Exit::usage);
      CHECK(e.message().find("collinear") != std::string::npos);
    }
  }
}

TEST_CASE("arc by center: bad radius or sweep") {
  CHECK_THROWS_AS((void)make_arc({0, 0}, 0, 0, 1), rig::Error);
  CHECK_THROWS_AS((void)make_arc({0, 0}, -1, 0, 1), rig::Error);
  CHECK_THROWS_AS((void)make_arc({0, 0}, 1, 0, 0), rig::Error);
  CHECK_THROWS_AS((void)make_arc({0, 0}, std::nan(""), 0, 1), rig::Error);
}

TEST_CASE("chain: pieces one after the other, s counted over all") {
  const auto chain = make_chain({make_line({0, 0}, {1, 0}), make_arc({1, 1}, 1, -M_PI / 2, M_PI / 2), make_line({2, 1}, {2, 3})});
  CHECK(chain->length() == doctest::Approx(3 + M_PI / 2).epsilon(1e-15));
  const PathPoint p = chain->at(1 + M_PI / 4);
  CHECK(p.p_world.x() == doctest::Approx(1 + std::sqrt(0.5)));
  CHECK(p.curvature_1pm == doctest::Approx(1));
  CHECK(chain->at(chain->length()).p_world.y() == 3);
  CHECK(chain->at(2.5 + M_PI / 2).p_world.y() == doctest::Approx(2.5));
}
