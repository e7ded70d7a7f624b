// kin-solve: wheel-legged robot kinematics as a pipe (man/man1/kin-solve.1).
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "rig/io/cli.hpp"
#include "rig/kin/solve.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  return rig::io::run_program("kin-solve", [&] {
    CLI::App app{"Wheel-legged robot kinematics: body twist <-> each leg's steering angle and wheel speed, "
                 "and body posture <-> each leg's joint angles. CSV in, CSV out, row by row."};
    rig::kin::SolveOptions opts;
    std::string input = "-", output = "-";
    std::string centre;
    bool verbose = false;
    app.add_option("input", input, "input CSV table (default: stdin)")->type_name("FILE");
    app.add_option("-o,--output", output, "output CSV table (default: stdout)")->type_name("FILE");
    app.add_option("-m,--model", opts.model, "robot model, a name in share/rig or a path")->type_name("NAME|FILE")->capture_default_str();
    app.add_flag("--inverse", opts.inverse, "from the legs to the body: odometry, or the posture from joint angles");
    app.add_flag("--posture", opts.posture, "z, roll, pitch <-> leg<l>_theta1, leg<l>_theta2 instead of the twist");
    app.add_flag("--integrate", opts.integrate, "with --inverse: also the pose x, y, theta over t");
    std::string units = "rim";
    app.add_option("--units", units, "wheel speed columns: rim (leg<l>_wheel, m/s) or motor (leg<l>_wheel_rad_s, leg<l>_motor_rad_s)")
        ->check(rig::io::one_of({"rim", "motor"}))
        ->type_name("rim|motor")
        ->capture_default_str();
    app.add_option("--centre", centre, "the body point X,Y (m) the twist is given at; spinning turns about it")
        ->check(rig::io::point_check())->type_name("X,Y");
    app.add_option("--hold-speed", opts.hold_speed_mps, "a wheel slower than this (m/s) holds its hip angle")
        ->check(rig::io::non_negative_number())->capture_default_str();
    rig::io::add_precision_option(app, opts.precision);
    app.add_flag("-v,--verbose", verbose, "print the summary of flagged rows even when stderr is not a terminal");
    app.footer(R"(Examples:
  printf 't,v,vn,omega\n0,0.5,0,0\n0.1,0,0.5,0\n' | kin-solve
  kin-solve --units motor < twist.csv > legs.csv
  kin-solve --inverse --integrate < legs.csv > odometry.csv
  printf 'z,roll,pitch\n0.35,0,0.05\n' | kin-solve --posture
  gen-trajectory line --to 4,1 | kin-solve > legs.csv    (a world-frame trajectory is rotated into the body frame)
Exit status: 0 ok, 2 usage, 65 bad input data, 66 missing input or model, 74 I/O error.)");
    rig::io::parse(app, argc, argv);
    opts.units = units == "motor" ? rig::kin::Units::motor : rig::kin::Units::rim;
    if (!centre.empty()) {
      const auto xy = rig::io::parse_point(centre);
      opts.centre = {xy[0], xy[1]};
    }
    opts.summary = verbose || rig::io::stderr_is_terminal();
    rig::io::Input in(input);
    rig::io::Output out(output);
    // a regular file is whole from the start: hold the table until its last row has passed
    opts.hold_whole_output = in.is_regular_file() && out.streams();
    const int status = rig::kin::solve(opts, in.stream(), in.name(), out.stream(), std::cerr,
                                       rig::io::provenance("kin-solve", argc, argv));
    out.commit();
    return status;
  });
}
