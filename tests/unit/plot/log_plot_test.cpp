// log-plot in-process: columns read, figures built from logs, formats chosen, bad input refused
// with its place and exit status, and no file left behind by a failing run.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "rig/io/error.hpp"
#include "rig/plot/log_plot.hpp"

using namespace rig::plot;
namespace fs = std::filesystem;

namespace {

Log log_of(const std::string& text, const std::vector<std::string>& needed, const std::string& label = "run.csv") {
  std::istringstream in(text);
  rig::io::CsvReader reader(in, label);
  Log log = read_log(reader, needed);
  log.label = label;
  return log;
}

// the error a call throws
template <class F>
rig::Error error_of(F&& f) {
  try {
    f();
  } catch (const rig::Error& e) {
    return e;
  }
  FAIL("no error");
  return rig::Error(rig::Exit::ok, "");
}

const std::string run_csv = "# a log\nt,x,y,state\n0,0,0,0\n1,1,0.5,0\n2,2,1,1\n3,3,1.5,1\n4,4,2,2\n";

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("rig-plot-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

} // namespace

TEST_CASE("read_log keeps the needed columns only") {
  const Log log = log_of(run_csv, {"t", "y"});
  CHECK(log.rows == 5);
  REQUIRE(log.values[0]);
  CHECK(!log.values[1]);
  CHECK((*log.values[2])[4] == 2);
}

TEST_CASE("an unknown column is a data error that lists the columns there are") {
  const auto e = error_of([] { log_of(run_csv, {"t", "z"}); });
  CHECK(e.code() == rig::Exit::data);
  CHECK(e.message().find("'z'") != std::string::npos);
  CHECK(e.message().find("t, x, y, state") != std::string::npos);
}

TEST_CASE("empty input, a header without rows and a non-numeric cell are data errors with their place") {
  auto e = error_of([] { log_of("", {"t"}); });
  CHECK(e.code() == rig::Exit::data);
  CHECK(e.message().find("empty input") != std::string::npos);
  e = error_of([] { log_of("t,x\n", {"t"}); });
  CHECK(e.code() == rig::Exit::data);
  CHECK(e.message().find("no rows") != std::string::npos);
  e = error_of([] { log_of("t,x\n0,1\n1,abc\n", {"t"}); });
  CHECK(e.code() == rig::Exit::data);
  CHECK(e.where().line == 3);
  CHECK(e.where().col == 3);
  CHECK(e.message().find("'abc'") != std::string::npos);
}

TEST_CASE("by default every column but t and the events goes against t") {
  PlotOptions o;
  o.events = "state";
  const std::vector<std::string> header{"t", "x", "y", "state"};
  CHECK(needed_columns(o, header) == std::vector<std::string>{"t", "x", "y", "state"});
  const Figure f = build_figure(o, {log_of(run_csv, needed_columns(o, header))});
  REQUIRE(f.panels.size() == 1);
  CHECK(f.x_label == "t [s]");
  CHECK(f.panels[0].y_label == "x, y [m]");
  REQUIRE(f.panels[0].series.size() == 2);
  CHECK(f.panels[0].series[0].label == "x");
  // events where the state changes: at t = 2 and t = 4
  REQUIRE(f.events.size() == 2);
  CHECK(f.events[0].x == 2);
  CHECK(f.events[0].label == "state=1");
  CHECK(f.events[1].x == 4);
  CHECK(f.events[1].label == "state=2");
}

TEST_CASE("without t, series go against the row number") {
  PlotOptions o;
  const std::string csv = "a,b\n5,1\n6,2\n";
  const Figure f = build_figure(o, {log_of(csv, needed_columns(o, {"a", "b"}))});
  CHECK(f.x_label == "row");
  CHECK((*f.panels[0].series[0].x)[1] == 1);
}

TEST_CASE("several logs overlay with their labels; paths are at equal scale; references dashed") {
  PlotOptions o;
  o.paths = {{"x", "y"}, {"x_ref", "y_ref"}};
  const std::string csv = "t,x,y,x_ref,y_ref\n0,0,0,0,0\n1,1,1,1,1.1\n";
  const auto needed = needed_columns(o, {});
  const Figure f = build_figure(o, {log_of(csv, needed, "a"), log_of(csv, needed, "b")});
  REQUIRE(f.panels.size() == 1);
  CHECK(f.panels[0].equal_scale);
  REQUIRE(f.panels[0].series.size() == 4);
  CHECK(f.panels[0].series[0].label == "a: x, y");
  CHECK(f.panels[0].series[3].label == "b: x_ref, y_ref");
  CHECK(f.panels[0].series[0].dash == Dash::solid);
  CHECK(f.panels[0].series[1].dash == Dash::dashed);
  CHECK(f.x_label == "x, x_ref [m]");

  PlotOptions t;
  t.panels = {{"x"}, {"y"}};
  t.hlines = {{1, HLine{1.5, ""}}};
  const auto n2 = needed_columns(t, {"t", "x", "y"});
  const Figure g = build_figure(t, {log_of(csv, n2, "ref"), log_of(csv, n2, "sim")});
  REQUIRE(g.panels.size() == 2);
  CHECK(g.panels[0].series[0].label == "ref");
  CHECK(g.panels[0].series[1].label == "sim");
  CHECK(g.panels[0].hlines.empty());
  REQUIRE(g.panels[1].hlines.size() == 1);
  CHECK(g.panels[1].hlines[0].label == "1.5");
}

TEST_CASE("the format comes from --format, the extension, or whether stdout is a terminal") {
  CHECK(choose_format({"a.PNG", {}, {}}, false) == Picture::png);
  CHECK(choose_format({"a.pdf", {}, {}}, true) == Picture::pdf);
  CHECK(choose_format({"", {}, {}}, false) == Picture::svg);
  CHECK(choose_format({"-", {}, {}}, true) == Picture::text);
  CHECK(choose_format({"x.out", Picture::png, {}}, false) == Picture::png);
  CHECK(error_of([] { choose_format({"a.jpg", {}, {}}, false); }).code() == rig::Exit::usage);
}

namespace {
// log-plot's job on a string input, with no terminal
int run_log_plot(const PlotOptions& plot, const OutputOptions& output, std::istream& in, std::ostream& out) {
  return log_plot(LogPlotOptions{.plot = plot, .output = output}, {in, out, out, {"log-plot", {}}});
}
} // namespace

TEST_CASE("a failing run leaves no file; an unwritable path is an I/O error") {
  const fs::path dir = temp_dir();
  std::ostringstream out;
  PlotOptions plot;
  plot.panels = {{"x"}};
  OutputOptions output;
  output.path = (dir / "bad.svg").string();
  std::istringstream bad("t,x\n0,1\n1,oops\n");
  CHECK(error_of([&] { run_log_plot(plot, output, bad, out); }).code() == rig::Exit::data);
  CHECK(fs::is_empty(dir)); // neither the picture nor its temporary file
  output.path = (dir / "no" / "such" / "folder.svg").string();
  std::istringstream good("t,x\n0,1\n1,2\n");
  CHECK(error_of([&] { run_log_plot(plot, output, good, out); }).code() == rig::Exit::io);
  CHECK(out.str().empty());
  // and a good run writes the file whole
  output.path = (dir / "good.svg").string();
  std::istringstream again("t,x\n0,1\n1,2\n");
  CHECK(run_log_plot(plot, output, again, out) == 0);
  CHECK(fs::file_size(dir / "good.svg") > 1000);
  fs::remove_all(dir);
}

TEST_CASE("options that cannot be drawn are usage errors") {
  std::ostringstream out;
  std::istringstream in(run_csv);
  PlotOptions plot;
  plot.paths = {{"x", "y"}};
  plot.events = "state";
  CHECK(error_of([&] { run_log_plot(plot, {}, in, out); }).code() == rig::Exit::usage);
  PlotOptions small;
  OutputOptions tiny;
  tiny.page.width_px = 10;
  CHECK(error_of([&] { run_log_plot(small, tiny, in, out); }).code() == rig::Exit::usage);
}

TEST_CASE("a few columns share one panel; many go to panels by unit, none holding more than eight") {
  CHECK(default_panels({"x", "y", "theta"}) == std::vector<std::vector<std::string>>{{"x", "y", "theta"}});
  // 41 columns without units: six panels of nearly equal size, every column once, in order
  std::vector<std::string> many;
  for (int i = 1; i <= 41; ++i) many.push_back(fmt::format("ch{:02}", i));
  const auto p = default_panels(many);
  CHECK(p.size() == 6);
  std::vector<std::string> all;
  for (const auto& panel : p) {
    CHECK(panel.size() >= 6);
    CHECK(panel.size() <= panel_columns_max);
    all.insert(all.end(), panel.begin(), panel.end());
  }
  CHECK(all == many);
  // mixed units: each panel one unit, unless small groups share one
  std::vector<std::string> legs;
  for (int l = 0; l < 4; ++l)
    for (const char* c : {"_steer", "_wheel", "_theta1", "_theta2"}) legs.push_back(fmt::format("leg{}{}", l, c));
  legs.push_back("voltage");
  const auto q = default_panels(legs);
  REQUIRE(q.size() == 3);
  CHECK(q[0].size() == 6); // twelve angles in two panels
  CHECK(q[1].size() == 6);
  CHECK(q[2] == std::vector<std::string>{"leg0_wheel", "leg1_wheel", "leg2_wheel", "leg3_wheel", "voltage"});
  // so many columns that more than eight share a panel, in at most panels_max panels
  std::vector<std::string> huge;
  for (int i = 0; i < 200; ++i) huge.push_back(fmt::format("c{}", i));
  CHECK(default_panels(huge).size() <= panels_max);
}

TEST_CASE("the series of a panel never look alike: colours first, then dashes") {
  std::set<std::tuple<double, double, double, int>> looks;
  for (std::size_t k = 0; k < 30; ++k) {
    const Color c = palette(k);
    looks.insert({c.r, c.g, c.b, static_cast<int>(dash_of(k, false))});
  }
  CHECK(looks.size() == 30);
  CHECK(dash_of(3, true) == Dash::dashed);
  // the default plot of a 41-column log: no panel repeats a colour
  std::string csv = "t";
  for (int i = 1; i <= 41; ++i) csv += fmt::format(",ch{:02}", i);
  csv += "\n0";
  for (int i = 1; i <= 41; ++i) csv += ",0";
  csv += "\n1";
  for (int i = 1; i <= 41; ++i) csv += fmt::format(",{}", i);
  csv += "\n";
  std::istringstream in(csv);
  rig::io::CsvReader reader(in, "wide.csv");
  const PlotOptions o;
  Log log = read_log(reader, needed_columns(o, reader.columns()));
  const Figure f = build_figure(o, {log});
  CHECK(f.panels.size() > 1);
  std::size_t series = 0;
  for (const auto& panel : f.panels) {
    std::set<std::tuple<double, double, double>> colours;
    for (const auto& s : panel.series) colours.insert({s.color.r, s.color.g, s.color.b});
    CHECK(colours.size() == panel.series.size());
    series += panel.series.size();
  }
  CHECK(series == 41);
}

TEST_CASE("a log of one row makes a figure with its one point") {
  const Log log = log_of("t,voltage\n2.5,12.6\n", {"t", "voltage"});
  CHECK(log.rows == 1);
  const Figure f = build_figure(PlotOptions{}, {log});
  REQUIRE(f.panels.size() == 1);
  REQUIRE(f.panels[0].series.size() == 1);
  CHECK(f.panels[0].series[0].y->size() == 1);
  const auto l = layout(f, Page{}).panels.at(0);
  CHECK(l.y.lo < 12.6);
  CHECK(l.y.hi > 12.6);
}
