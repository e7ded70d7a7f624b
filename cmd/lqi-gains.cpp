// lqi-gains: LQR/LQI gains, Riccati solvers and ZOH discretization (man lqi-gains).
#include <iostream>

#include <fmt/format.h>

#include "rig/cli/program.hpp"
#include "rig/cli/validators.hpp"
#include "rig/control/commands.hpp"
#include "rig/io/error.hpp"
#include "rig/io/flag_checks.hpp"

namespace {

// --format json|header
rig::control::GainsFormat gains_format(const std::string& text) {
  if (text == "json") return rig::control::GainsFormat::json;
  if (text == "header") return rig::control::GainsFormat::header;
  rig::fail_usage(fmt::format("--format '{}' is not known; expected json or header", rig::io::clip_text(text)));
}

} // namespace

int main(int argc, char** argv) {
  return rig::cli::run_program("lqi-gains", [&] {
    CLI::App app{"lqi-gains: LQR/LQI gains, CARE/DARE solvers and ZOH discretization"};
    app.footer(R"(examples:
  lqi-gains design airsat-lqi > gains.json           the thesis's Airsat LQI design
  lqi-gains design --plant airsat --format header    the same gains as a C header
  lqi-gains design airsat-lqi --dt 0.1               its discrete design (ZOH, 10 Hz)
  lqi-gains design joint1-lqi                        the upper spring joint's board LQI (200 Hz)
  lqi-gains design joint2-lqi                        the lower spring joint's (its own motor)
  lqi-gains care problem.json                        a bare CARE (rig.riccati/1: A, B, Q, R, N)
  lqi-gains c2d --dt 0.01 model.json                 ZOH of a rig.lti/1 model (A, B)
designs in share/rig: airsat-lqi, airsat-lqi-hold, joint1-lqi, joint2-lqi, joint-lqi (joint1-lqi's former name)
exit status: 0 ok, 1 no stabilizing solution, 2 usage, 65 bad input, 66 missing file, 74 I/O error)");
    app.require_subcommand(0, 1);
    rig::control::DesignOptions design;
    rig::control::RiccatiOptions care, dare;
    rig::control::C2dOptions c2d;
    std::string format = "json", scalar = "float";
    int precision = 0;
    rig::cli::add_precision_option(app, precision);
    // the top level alone with --plant designs that plant's default (lqi-gains --plant airsat)
    app.add_option("--plant", design.plant, "design this plant's default LQI (as 'design --plant')")->type_name("NAME");

    auto* d = app.add_subcommand("design", "solve a design document (rig.design/1) into gains (rig.gains/1)");
    d->add_option("document", design.document, "design document, path or name in share/rig (e.g. airsat-lqi)")->type_name("DESIGN");
    d->add_option("--plant", design.plant, "the plant, a name in share/rig or a model file; alone: its default design")
        ->type_name("NAME");
    d->add_option("--dt", design.dt_s, "sample period in s for a discrete design (0: continuous)")
        ->type_name("S")
        ->check(rig::cli::non_negative_number());
    d->add_option("--integral-scale", design.integral_scale, "multiply K_integral by K > 0 after the solve (default 1)")
        ->type_name("K")
        ->check(rig::cli::positive_number());
    d->add_option("--format", format, "json (rig.gains/1) or header (C)");
    d->add_option("--prefix,--name", design.prefix, "C identifier prefix for --format header (default: PLANT)")
        ->type_name("ID")
        ->check(rig::cli::c_identifier());
    d->add_option("--scalar", scalar, "the header's type: float (default) or double");
    d->add_option("-o,--output", design.output, "output file (default stdout)")->type_name("FILE");

    auto* c = app.add_subcommand("care", "solve A'X + XA - (XB+N) R^-1 (B'X+N') + Q = 0 (rig.riccati/1 in)");
    c->add_option("problem", care.input, "problem file (default stdin)")->type_name("FILE");
    c->add_option("-o,--output", care.output, "output file (default stdout)")->type_name("FILE");
    auto* q = app.add_subcommand("dare", "solve A'XA - X - (A'XB+N)(R+B'XB)^-1(B'XA+N') + Q = 0 (rig.riccati/1 in)");
    q->add_option("problem", dare.input, "problem file (default stdin)")->type_name("FILE");
    q->add_option("-o,--output", dare.output, "output file (default stdout)")->type_name("FILE");
    auto* z = app.add_subcommand("c2d", "ZOH discretization of a rig.lti/1 model (A, B)");
    z->add_option("model", c2d.input, "model file (default stdin)")->type_name("FILE");
    z->add_option("--dt", c2d.dt_s, "sample period in s (default: the model's dt)")->type_name("S")->check(rig::cli::positive_number());
    z->add_option("-o,--output", c2d.output, "output file (default stdout)")->type_name("FILE");
    for (auto* sub : {d, c, q, z}) rig::cli::add_precision_option(*sub, precision);

    rig::cli::parse(app, argc, argv);
    const rig::io::Streams streams{std::cin, std::cout, std::cerr, rig::io::Provenance::of("lqi-gains", argc, argv)};
    design.precision = care.precision = dare.precision = c2d.precision = precision;
    if (c->parsed()) return rig::control::lqi_gains_care(care, streams);
    if (q->parsed()) return rig::control::lqi_gains_dare(dare, streams);
    if (z->parsed()) return rig::control::lqi_gains_c2d(c2d, streams);
    if (d->parsed() || !design.plant.empty()) {
      design.format = gains_format(format);
      design.scalar = rig::io::parse_c_scalar(scalar);
      return rig::control::lqi_gains_design(design, streams);
    }
    // no subcommand: the help on stderr, a usage error
    std::cerr << app.help();
    return 2;
  });
}
