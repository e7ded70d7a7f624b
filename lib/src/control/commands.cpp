// The subcommands of lqi-gains: read, solve, write; nothing is written until the solve succeeds.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "rig/control/commands.hpp"
#include "rig/control/design.hpp"
#include "rig/control/zoh.hpp"
#include "rig/io/c_header.hpp"
#include "rig/io/data.hpp"
#include "rig/io/files.hpp"
#include "rig/io/flag_checks.hpp"

namespace rig::control {

namespace {

using io::Document;
using io::Node;
using io::OrderedJson;

void write(const std::string& output, std::ostream& standard_output, OrderedJson doc, int precision) {
  io::round_numbers(doc, precision);
  io::Output out(output, standard_output);
  io::write_json(out.stream(), doc);
  out.commit();
}

// a JSON document from a path or stdin
Document read_input(const std::string& input, std::istream& standard_input) {
  io::Input in(input, standard_input);
  return io::read_json(in.stream(), in.name());
}

int run_riccati(const RiccatiOptions& o, const io::Streams& streams, bool discrete) {
  const Document doc = read_input(o.input, streams.in);
  // a bare problem {"A": .., "B": .., "Q": .., "R": ..} may leave the schema out
  (void)io::accept_schema(doc, {"rig.riccati/1"}, true);
  const Node j = doc.root();
  j.keys({"name", "A", "B", "Q", "R", "N"});
  RiccatiProblem p;
  p.A = j.at("A").matrix();
  p.B = j.at("B").matrix();
  p.Q = j.at("Q").matrix();
  p.R = j.at("R").matrix();
  if (const auto N = j.find("N")) p.N = N->matrix();
  const RiccatiSolution s = discrete ? dare(p, Where{doc.name}) : care(p, Where{doc.name});
  OrderedJson out;
  out["schema"] = "rig.riccati-solution/1";
  out["equation"] = discrete ? "dare" : "care";
  out["method"] = s.method;
  out["X"] = io::rows_json(s.X);
  out["K"] = io::rows_json(without_negligible(s.K));
  out["poles"] = io::complex_json(s.poles);
  out["residual"] = s.residual;
  out["iterations"] = s.iterations;
  out["refinements"] = s.refinements;
  out["generator"] = streams.provenance.text();
  write(o.output, streams.out, std::move(out), o.precision);
  return 0;
}

} // namespace

int lqi_gains_design(const DesignOptions& o, const io::Streams& streams) {
  Design d;
  if (!o.document.empty()) {
    io::Document doc = o.document == "-" ? read_input("-", streams.in)
                                         : read_input(io::find_data(o.document, io::DataKind::design).string(), streams.in);
    if (o.document != "-") doc.name = o.document; // diagnostics and output name the document as given
    d = read_design(doc);
    if (!o.plant.empty()) d.plant = load_plant(o.plant);
  } else if (!o.plant.empty()) {
    d = default_design(load_plant(o.plant));
  } else {
    fail_usage("design: give a design document or --plant NAME");
  }
  if (o.dt_s) {
    if (!(*o.dt_s >= 0) || !std::isfinite(*o.dt_s)) fail_usage(fmt::format("--dt {}: expected a sample period >= 0 s", *o.dt_s));
    if (*o.dt_s > 0) d.dt_s = *o.dt_s;
    else d.dt_s.reset();
  }
  if (o.integral_scale) {
    if (!(*o.integral_scale > 0) || !std::isfinite(*o.integral_scale))
      fail_usage(fmt::format("--integral-scale {}: expected a finite number > 0", *o.integral_scale));
    d.integral_scale = *o.integral_scale;
  }
  const Gains g = design_gains(d);
  // a scale near the largest double overflows the integral gains: refuse it rather than write null
  for (const Eigen::MatrixXd* M : {&g.solution.K, &g.K_state, &g.K_integral})
    if (!M->allFinite())
      fail_operation(fmt::format("the gains overflow a double (integral scale {}): expected a smaller --integral-scale",
                                 io::number_for_message(d.integral_scale)));
  if (o.format == GainsFormat::header) {
    io::Output out(o.output, streams.out);
    const std::string scalar = o.scalar == io::CScalar::double_type ? "double" : "float";
    out.stream() << gains_header(g, HeaderOptions{.generator = streams.provenance.text(), .name = o.prefix, .scalar = scalar,
                                                  .precision = o.precision});
    out.commit();
    return 0;
  }
  OrderedJson doc = gains_json(g, streams.provenance.text());
  doc["design"] = d.source.empty() ? OrderedJson(nullptr) : OrderedJson(d.source);
  write(o.output, streams.out, std::move(doc), o.precision);
  return 0;
}

int lqi_gains_care(const RiccatiOptions& o, const io::Streams& streams) { return run_riccati(o, streams, false); }
int lqi_gains_dare(const RiccatiOptions& o, const io::Streams& streams) { return run_riccati(o, streams, true); }

int lqi_gains_c2d(const C2dOptions& o, const io::Streams& streams) {
  const Document doc = read_input(o.input, streams.in);
  // a bare model {"A": .., "B": ..} may leave the schema out
  (void)io::accept_schema(doc, {"rig.lti/1"}, true);
  const Node j = doc.root();
  const LtiModel model = read_lti(j);
  const Eigen::MatrixXd& A = model.model.A;
  const Eigen::MatrixXd& B = model.model.B;
  double dt = 0;
  if (o.dt_s) dt = *o.dt_s;
  else if (model.dt_s) dt = *model.dt_s;
  else fail_usage("c2d: no sample period: give --dt or \"dt\" in the model");
  Discretized z;
  try {
    z = c2d_zoh(A, B, dt);
  } catch (const Error& e) {
    throw Error(e.code(), e.message(), Where{doc.name});
  }
  OrderedJson out;
  out["schema"] = "rig.lti/1";
  out["A"] = io::rows_json(z.Ad);
  out["B"] = io::rows_json(z.Bd);
  // C and D as given (they do not change under ZOH)
  if (const auto C = j.find("C")) out["C"] = OrderedJson(C->json());
  if (const auto D = j.find("D")) out["D"] = OrderedJson(D->json());
  out["dt"] = dt;
  out["discretization"] = "zoh";
  out["generator"] = streams.provenance.text();
  write(o.output, streams.out, std::move(out), o.precision);
  return 0;
}

} // namespace rig::control
