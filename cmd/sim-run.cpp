// sim-run: the integrated simulator, running the boards' own control code (DESIGN.md).
#include <iostream>
#include <limits>
#include <optional>

#include <CLI/CLI.hpp>

#include "rig/io/cli.hpp"
#include "rig/io/csv.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_run.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/joint_run.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/run_streams.hpp"
#include "rig/sim/scenario.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  return rig::io::run_program("sim-run", [&] {
    CLI::App app{"Simulate a robot with its boards' own control code in the loop."};
    app.require_subcommand(1);
    app.footer(
        "Examples:\n"
        "  gen-trajectory sine --vmax 0.06 --amax 0.002 --duration 100 > ref.csv\n"
        "  lqi-gains design airsat-lqi > gains.json\n"
        "  sim-run airsat --gains gains.json --summary run.json < ref.csv > run.csv\n"
        "  gen-trajectory hold --duration 60 | sim-run airsat --gains gains.json --scenario chapter7-cutoff > run.csv\n"
        "See sim-run(1); exit status: 0 ok, 1 diverged, 2 usage, 65 bad input, 66 missing file, 74 I/O error");
    auto* airsat = app.add_subcommand("airsat", "the Airsat free-flyer: LQI board code, valves, reaction wheel (thesis 002)");
    std::string gains_path, model = "airsat", scenario_name, summary_path, input = "-";
    rig::sim::RunOptions opt;
    bool cutoff = false;
    airsat->add_option("--gains", gains_path, "LQI gains from lqi-gains (rig.gains/1); - for stdin when the reference is a file")->required();
    airsat->add_option("--model", model, "plant model, by name in share/rig or path")->capture_default_str();
    airsat->add_option("--scenario", scenario_name, "scenario (rig.scenario/1), by name in share/rig/scenarios or path");
    airsat->add_option("--seed", opt.seed, "seed of sensor noise and random disturbances")
        ->check(rig::io::integer_between(0, std::numeric_limits<long long>::max()))->capture_default_str();
    airsat->add_option("--dt", opt.dt_s, "physics step in s; must divide the control period")->check(rig::io::positive_number())->capture_default_str();
    airsat->add_option("--log-every", opt.log_every, "a log row every N control ticks")
        ->check(rig::io::integer_between(1, std::numeric_limits<int>::max()))->capture_default_str();
    airsat->add_option("--settle-position", opt.settle_position_m, "settle band of the position error, m")->check(rig::io::positive_number())->capture_default_str();
    airsat->add_option("--settle-heading", opt.settle_heading_rad, "settle band of the heading error, rad")->check(rig::io::positive_number())->capture_default_str();
    airsat->add_option("--max-time", opt.max_time_s, "refuse a run that would simulate more than S seconds")->check(rig::io::positive_number())->capture_default_str();
    airsat->add_flag("--cutoff", cutoff, "chapter 7's motor cut-off (overrides the scenario)");
    airsat->add_option("--summary", summary_path, "write a JSON summary of the run to FILE");
    airsat->add_option("reference", input, "reference CSV (t, x, y, theta, vx, vy, omega); - for stdin")->capture_default_str();
    rig::io::add_precision_option(*airsat, opt.precision);

    // sim-run joint: the single-joint spring rig (rig/sim/joint_run.hpp)
    auto* joint = app.add_subcommand("joint", "the single-joint spring rig of the wheel-legged robot paper (section 3): settle and rise times");
    rig::sim::JointRunOptions joint_opt;
    joint->add_option("--model", joint_opt.model, "rig model (rig.joint-rig/1), by name in share/rig or path")->capture_default_str();
    joint->add_option("--release-angle", joint_opt.release_angle_rad, "angle the link is released from, rad from the spring's rest (default: the model's)")
        ->check(rig::io::finite_number());
    joint->add_option("--duration", joint_opt.duration_s, "simulated time in s (default: the model's)")->check(rig::io::positive_number());
    joint->add_option("--dt", joint_opt.dt_s, "physics step in s; must divide the sample period")->check(rig::io::positive_number())->capture_default_str();
    joint->add_option("--summary", joint_opt.summary, "write a JSON summary (settle and rise times) to FILE; - for stdout with -o");
    joint->add_option("-o,--output", joint_opt.output, "write the log to FILE instead of standard output")->capture_default_str();
    rig::io::add_precision_option(*joint, joint_opt.precision);
    joint->footer(
        "Examples:\n"
        "  sim-run joint > joint.csv\n"
        "  sim-run joint --release-angle 0.2 -o joint.csv --summary -\n"
        "See sim-run(1); exit status: 0 ok, 1 diverged, 2 usage, 65 bad model, 66 missing model, 74 I/O error");

    rig::io::parse(app, argc, argv);
    if (joint->parsed())
      return rig::sim::sim_run_joint(joint_opt, rig::io::Streams{std::cin, std::cout, std::cerr, rig::io::Provenance::of("sim-run", argc, argv)});
    if (cutoff) opt.cutoff = true;
    rig::sim::check_run_streams(input, gains_path, summary_path);

    const rig::sim::AirsatModel m = rig::sim::load_airsat_model(model);
    const auto gains = rig::sim::load_gains(gains_path, m.control_period_s);
    const rig::sim::Scenario sc = scenario_name.empty() ? rig::sim::Scenario{} : rig::sim::load_scenario(scenario_name);
    // the whole reference, every row checked, before the log's first byte
    rig::io::Input in(input);
    rig::io::CsvReader reader(in.stream(), in.name());
    const rig::sim::Reference ref(reader);
    std::optional<rig::io::Output> summary;
    if (!summary_path.empty()) summary.emplace(summary_path);
    const auto result = rig::sim::run_airsat(m, gains, sc, opt, ref, std::cout, rig::io::provenance("sim-run", argc, argv));
    if (summary) {
      rig::sim::write_summary(summary->stream(), result);
      summary->commit();
    }
    return 0;
  });
}
