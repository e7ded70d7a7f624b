// sim-run: the integrated simulator, running the boards' own control code (doc/design.md).
// Thin main: each subcommand's flags become its typed options, then one library call.
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "rig/cli/program.hpp"
#include "rig/cli/traj_flags.hpp"
#include "rig/cli/validators.hpp"
#include "rig/io/error.hpp"
#include "rig/sim/joint_run.hpp"
#include "rig/sim/airsat_serve.hpp"
#include "rig/sim/sim_run_airsat.hpp"
#include "rig/sim/summarize.hpp"
#include "rig/sim/wheel_leg_run.hpp"
#include "rig/sim/wheel_leg_serve.hpp"

namespace {

using rig::cli::finite_number;
using rig::cli::integer_between;
using rig::cli::positive_number;

// every plant's --set: a value of its model or scenario overridden before the document is checked
void add_set_option(CLI::App& app, std::vector<std::string>& set, std::string_view documents) {
  app.add_option("--set", set,
                 fmt::format("override a value of the {} before it is checked; PATH: member names and array indices "
                             "joined by dots; repeatable", documents))
      ->type_name("DOCUMENT.PATH=VALUE")
      ->allow_extra_args(false) // one PATH=VALUE per --set: the next word is the positional input
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

// sim-run airsat's flags
CLI::App* add_airsat(CLI::App& app, rig::sim::AirsatRunOptions& o, bool& cutoff, rig::sim::AirsatServeOptions& serve, std::string& pace) {
  auto* airsat = app.add_subcommand("airsat", "the Airsat free-flyer: LQI board code, valves, reaction wheel (the Airsat thesis)");
  rig::sim::RunOptions& run = o.run;
  airsat->add_option("--gains", o.gains, "LQI gains from lqi-gains (rig.gains/1); - for stdin when the reference is a file")->required();
  airsat->add_option("--model", o.model, "plant model, by name in share/rig or path")->capture_default_str();
  airsat->add_option("--scenario", o.scenario, "scenario (rig.scenario/1), by name in share/rig/scenarios or path");
  airsat->add_option("--seed", run.seed, "seed of sensor noise and random disturbances")
      ->check(integer_between(0, std::numeric_limits<long long>::max()))->capture_default_str();
  airsat->add_option("--dt", run.dt_s, "physics step in s; must divide the control period")->check(positive_number())->capture_default_str();
  airsat->add_option("--log-every", run.log_every, "a log row every N control ticks")
      ->check(integer_between(1, std::numeric_limits<int>::max()))->capture_default_str();
  airsat->add_option("--settle-position", run.settle_position_m, "settle band of the position error, m")->check(positive_number())->capture_default_str();
  airsat->add_option("--settle-heading", run.settle_heading_rad, "settle band of the heading error, rad")->check(positive_number())->capture_default_str();
  airsat->add_option("--max-time", run.max_time_s, "refuse a run that would simulate more than S seconds")->check(positive_number())->capture_default_str();
  airsat->add_flag("--cutoff", cutoff, "chapter 7's motor cut-off (overrides the scenario)");
  add_set_option(*airsat, o.set, "model or the scenario (model.valve.max_duty=0.8, scenario.events.0.torque_Nm=0.07)");
  airsat->add_option("--summary", o.summary, "write a JSON summary of the run to FILE");
  airsat->add_option("-o,--output", o.output, "the log, a CSV (default: stdout); a failed run leaves FILE as it was")->type_name("FILE");
  airsat->add_option("reference", o.reference, "reference CSV (t, x, y, theta, vx, vy, omega); - for stdin")->capture_default_str();
  rig::cli::add_precision_option(*airsat, run.precision);
  airsat->add_option("--serve", serve.port, "emulate the board: its serial line on a pty linked as PORT (pty: no link) or on tcp:HOST:PORT")
      ->type_name("PORT");
  airsat->add_option("--pace", pace, "with --serve: emulated time paced to the wall clock (real), by a factor, or unpaced (none)")
      ->capture_default_str();
  airsat->add_option("--link-faults", serve.link_faults, "with --serve: seeded faults on the host link: drop=P,flip=P,delay=S[,seed=N][,way=both|in|out]")->type_name("FAULTS");
  airsat->add_option("--idle-exit", serve.idle_exit_s, "with --serve: end after S wall-clock seconds without a byte from the host (0: never)")
      ->check(rig::cli::number_between(0, 1e6))->capture_default_str();
  return airsat;
}

// sim-run joint's flags: the single-joint spring rig (rig/sim/joint_run.hpp)
CLI::App* add_joint(CLI::App& app, rig::sim::JointRunOptions& o) {
  auto* joint = app.add_subcommand("joint", "the single-joint spring rig of the wheel-legged robot paper (section 3): settle and rise times");
  joint->add_option("--model", o.model, "rig model (rig.joint-rig/1), by name in share/rig or path")->capture_default_str();
  joint->add_option("--release-angle", o.release_angle_rad, "angle the link is released from, rad from the spring's rest (default: the model's)")
      ->check(finite_number());
  joint->add_option("--duration", o.duration_s, "simulated time in s (default: the model's)")->check(positive_number());
  add_set_option(*joint, o.set, "rig (model.damping_Nms_per_rad.value=0.05)");
  joint->add_option("--dt", o.dt_s, "physics step in s; must divide the sample period")->check(positive_number())->capture_default_str();
  joint->add_option("--summary", o.summary, "write a JSON summary (settle and rise times) to FILE; - for stdout with -o");
  joint->add_option("-o,--output", o.output, "write the log to FILE instead of standard output")->capture_default_str();
  rig::cli::add_precision_option(*joint, o.precision);
  joint->footer(
      "Examples:\n"
      "  sim-run joint > joint.csv\n"
      "  sim-run joint --release-angle 0.2 -o joint.csv --summary -\n"
      "  sim-run joint --set model.friction_Nm.value=0.01 -o joint.csv --summary -\n"
      "See sim-run(1); exit status: 0 ok, 1 diverged, 2 usage, 65 bad model, 66 missing model, 74 I/O error");
  return joint;
}

// sim-run wheel-leg's flags as text: the path's points and the start heading are converted after parsing
struct WheelLegFlags {
  std::string from = "0,0", to, start_heading;
  std::vector<std::string> through;
};

// sim-run wheel-leg's flags: the wheel-legged robot with its boards (rig/sim/wheel_leg_run.hpp)
CLI::App* add_wheel_leg(CLI::App& app, rig::sim::WheelLegRunOptions& o, WheelLegFlags& f, rig::sim::ServeOptions& serve, std::string& pace) {
  auto* wl = app.add_subcommand("wheel-leg", "the wheel-legged robot of the legged-wheeled paper: joint, hip/wheel and main boards in the loop");
  wl->footer(
      "Examples:\n"
      "  sim-run wheel-leg --path line --from 0,0 --to 4,1 --summary line.json > line.csv\n"
      "  sim-run wheel-leg --path arc --through 0,0 0.75,-0.2077 2,0.5 -o arc.csv\n"
      "  sim-run wheel-leg --path line --to 4,1 --scenario wheel-leg-push --set scenario.events.0.duration_s=0.3 --summary s.json > l.csv\n"
      "  sim-run wheel-leg --serve robot > served.csv &   (then: bus-send -p robot ping main; bus-send -p robot stream twist t.csv)\n"
      "See sim-run(1); exit status: 0 ok, 1 diverged, 2 usage, 65 bad input, 66 missing file, 74 I/O error");
  // the path, and where the robot starts on it
  wl->add_option("--path", o.path, "track a path (section 2.6): line (--from, --to) or arc (--through); without it, a twist table");
  wl->add_option("--from", f.from, "line start X,Y in m")->capture_default_str();
  wl->add_option("--to", f.to, "line end X,Y in m");
  wl->add_option("--through", f.through, "three points X,Y X,Y X,Y on the arc, in order")->expected(3);
  wl->add_option("--start-heading", f.start_heading, "tangent (the path's, the default) or the start heading in rad");
  // the robot, what happens to it, and what is written
  wl->add_option("--model", o.model, "robot model (rig.wheel-leg-model/1), by name in share/rig or path")->capture_default_str();
  wl->add_option("--scenario", o.scenario, "scenario (rig.wheel-leg-scenario/1), by name in share/rig/scenarios or path");
  wl->add_option("--summary", o.summary, "write a JSON summary of the run to FILE");
  add_set_option(*wl, o.set, "model or the scenario (scenario.events.0.duration_s=0.3)");
  wl->add_option("-o,--output", o.output, "the log, a CSV (default: stdout); a failed run leaves FILE as it was")->type_name("FILE");
  wl->add_option("twists", o.input, "without --path: a body-twist table (t, v, vn, omega) or a gen-trajectory pose trajectory; - for stdin")
      ->capture_default_str();
  rig::cli::add_precision_option(*wl, o.precision);
  // the emulated robot
  wl->add_option("--serve", serve.port, "emulate the robot's boards: the main board's USB line on a pty linked as PORT (pty: no link) or on tcp:HOST:PORT")
      ->type_name("PORT");
  wl->add_option("--pace", pace, "with --serve: emulated time paced to the wall clock (real), by a factor, or unpaced (none)")->capture_default_str();
  wl->add_option("--idle-exit", serve.idle_exit_s, "with --serve: end after S wall-clock seconds without a byte from the host (0: never)")
      ->check(rig::cli::number_between(0, 1e6))->type_name("S")->capture_default_str();
  wl->add_option("--max-time", serve.max_time_s, "with --serve: end at S seconds of emulated time (0: never)")
      ->check(rig::cli::number_between(0, 1e9))->type_name("S")->capture_default_str();
  wl->add_option("--link-faults", serve.link_faults, "with --serve: seeded faults on the host link: drop=P,flip=P,delay=S[,seed=N][,way=both|in|out]")->type_name("FAULTS");
  wl->add_option("--self-test-fails", serve.self_test_fails,
                 "with --serve: the leg boards' image versions whose self-test fails (their sensors silent on trial), X.Y.Z[,X.Y.Z...]")
      ->type_name("VERSIONS");
  return wl;
}

// the wheel-leg flags' texts as the job's types
void wheel_leg_options(const WheelLegFlags& f, rig::sim::WheelLegRunOptions& o) {
  using rig::cli::parse_point;
  if (o.path == "line") {
    if (f.to.empty()) rig::fail_usage("--path line: expected --to X,Y");
    o.points = {parse_point(f.from, "--from"), parse_point(f.to, "--to")};
  } else if (o.path == "arc") {
    if (f.through.size() != 3) rig::fail_usage("--path arc: expected --through X,Y X,Y X,Y");
    for (const auto& p : f.through) o.points.push_back(parse_point(p, "--through"));
  } else if (!o.path.empty()) {
    rig::fail_usage(fmt::format("--path {}: expected line or arc", o.path));
  }
  if (f.start_heading.empty() || f.start_heading == "tangent") {
    if (f.start_heading == "tangent" && o.path.empty()) rig::fail_usage("--start-heading tangent: a twist table has no path; expected RAD");
    return;
  }
  std::size_t used = 0;
  double rad = 0;
  try {
    rad = std::stod(f.start_heading, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != f.start_heading.size() || !std::isfinite(rad))
    rig::fail_usage(fmt::format("--start-heading {}: expected tangent or a finite angle in rad", f.start_heading));
  o.start_heading_rad = rad;
}

// sim-run summarize's arguments: the summaries of a sweep (rig/sim/summarize.hpp)
CLI::App* add_summarize(CLI::App& app, rig::sim::SummarizeOptions& o) {
  auto* s = app.add_subcommand("summarize", "a sweep's summaries as one CSV row each: the varied inputs (seed, --set), then the results");
  s->add_option("summaries", o.summaries, "summary files (--summary of sim-run), one row each in this order")->type_name("SUMMARY.json");
  rig::cli::add_precision_option(*s, o.precision);
  s->footer(
      "Examples:\n"
      "  sim-run summarize run-1.json run-2.json run-3.json > sweep.csv\n"
      "  scripts/sweep.sh --seeds 1..8 -o out -- airsat --gains g.json ref.csv   (writes out/sweep.csv)\n"
      "See sim-run(1), SWEEPS; exit status: 0 ok, 2 usage, 65 a summary of another plant or unreadable, 66 missing file");
  return s;
}

} // namespace

int main(int argc, char** argv) {
  return rig::cli::run_program("sim-run", [&] {
    CLI::App app{"Simulate a robot with its boards' own control code in the loop."};
    app.require_subcommand(1);
    app.footer(
        "Examples:\n"
        "  gen-trajectory sine --vmax 0.06 --amax 0.002 --duration 100 > ref.csv\n"
        "  lqi-gains design airsat-lqi > gains.json\n"
        "  sim-run airsat --gains gains.json --summary run.json -o run.csv ref.csv\n"
        "  gen-trajectory hold --duration 60 | sim-run airsat --gains gains.json --scenario chapter7-cutoff > run.csv\n"
        "  sim-run airsat --gains gains.json --serve board ref.csv > run.csv &   (then: bus-send -p board --text start)\n"
        "  sim-run airsat --gains gains.json --seed 3 --set scenario.events.0.torque_Nm=0.07 --scenario chapter7 --summary s3.json ref.csv > run3.csv\n"
        "  sim-run summarize s1.json s2.json s3.json > sweep.csv   (a sweep: scripts/sweep.sh, sim-run(1) SWEEPS)\n"
        "See sim-run(1); exit status: 0 ok, 1 diverged, 2 usage, 65 bad input, 66 missing file, 74 I/O error");
    rig::sim::AirsatRunOptions airsat_options;
    bool cutoff = false;
    rig::sim::AirsatServeOptions serve;
    std::string pace = "real";
    CLI::App* airsat = add_airsat(app, airsat_options, cutoff, serve, pace);
    rig::sim::JointRunOptions joint_options;
    CLI::App* joint = add_joint(app, joint_options);
    rig::sim::WheelLegRunOptions wheel_leg;
    WheelLegFlags wheel_leg_flags;
    rig::sim::ServeOptions wheel_leg_serve;
    std::string wheel_leg_pace = "real";
    CLI::App* wheel_leg_app = add_wheel_leg(app, wheel_leg, wheel_leg_flags, wheel_leg_serve, wheel_leg_pace);
    rig::sim::SummarizeOptions summarize_options;
    CLI::App* summarize = add_summarize(app, summarize_options);
    rig::cli::parse(app, argc, argv);

    const rig::io::Streams streams{std::cin, std::cout, std::cerr, rig::io::Provenance::of("sim-run", argc, argv)};
    if (airsat->parsed()) {
      if (cutoff) airsat_options.run.cutoff = true;
      if (!serve.port.empty()) {
        serve.pace = rig::sim::parse_pace(pace);
        return rig::sim::run_served_airsat(airsat_options, serve, streams);
      }
      if (airsat->count("--pace") > 0 || airsat->count("--idle-exit") > 0 || airsat->count("--link-faults") > 0)
        rig::fail_usage("--pace, --idle-exit and --link-faults: only with --serve");
      return rig::sim::sim_run_airsat(airsat_options, streams);
    }
    if (joint->parsed()) return rig::sim::sim_run_joint(joint_options, streams);
    if (summarize->parsed()) return rig::sim::sim_run_summarize(summarize_options, streams);
    if (wheel_leg_app->parsed()) {
      const bool served = !wheel_leg_serve.port.empty();
      for (const char* flag : {"--pace", "--idle-exit", "--max-time", "--link-faults", "--self-test-fails"})
        if (!served && wheel_leg_app->count(flag) > 0) rig::fail_usage(fmt::format("{}: only with --serve", flag));
      if (served) {
        for (const char* flag : {"--path", "--from", "--to", "--through", "--scenario", "twists"})
          if (wheel_leg_app->count(flag) > 0)
            rig::fail_usage(fmt::format("--serve: the host commands the emulated robot; {} is for a run in-process", flag));
        wheel_leg_serve.pace = rig::sim::parse_pace(wheel_leg_pace);
        wheel_leg_options(wheel_leg_flags, wheel_leg);
        return rig::sim::run_served_wheel_leg(wheel_leg, wheel_leg_serve, streams);
      }
      wheel_leg_options(wheel_leg_flags, wheel_leg);
      return rig::sim::sim_run_wheel_leg(wheel_leg, streams);
    }
    return 2; // require_subcommand(1) leaves no other way here
  });
}
