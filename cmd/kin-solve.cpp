// kin-solve: wheel-legged robot kinematics as a pipe (man/man1/kin-solve.1).
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "rig/cli/program.hpp"
#include "rig/cli/validators.hpp"
#include "rig/kin/solve.hpp"

int main(int argc, char** argv) {
  return rig::cli::run_program("kin-solve", [&] {
    CLI::App app{"Wheel-legged robot kinematics: body twist <-> each leg's steering angle and wheel speed, "
                 "and body posture <-> each leg's joint angles. CSV in, CSV out, row by row."};
    rig::kin::KinSolveOptions o;
    rig::kin::SolveOptions& job = o.solve;
    std::string centre;
    bool verbose = false;
    app.add_option("input", o.input, "input CSV table (default: stdin)")->type_name("FILE");
    app.add_option("-o,--output", o.output, "output CSV table (default: stdout)")->type_name("FILE");
    app.add_option("-m,--model", job.model, "robot model, a name in share/rig or a path")->type_name("NAME|FILE")->capture_default_str();
    app.add_flag("--inverse", job.inverse, "from the legs to the body: odometry, or the posture from joint angles");
    app.add_flag("--posture", job.posture, "z, roll, pitch <-> leg<l>_theta1, leg<l>_theta2 instead of the twist");
    app.add_flag("--integrate", job.integrate, "with --inverse: also the pose x, y, theta over t");
    std::string units = "rim";
    app.add_option("--units", units, "wheel speed columns: rim (leg<l>_wheel, m/s) or motor (leg<l>_wheel_rad_s, leg<l>_motor_rad_s)")
        ->check(rig::cli::one_of({"rim", "motor"}))
        ->type_name("rim|motor")
        ->capture_default_str();
    app.add_option("--centre", centre, "the body point X,Y (m) the twist is given at; spinning turns about it")
        ->check(rig::cli::point_check())->type_name("X,Y");
    app.add_option("--hold-speed", job.hold_speed_mps, "a wheel slower than this (m/s) holds its hip angle")
        ->check(rig::cli::non_negative_number())->capture_default_str();
    rig::cli::add_precision_option(app, job.precision);
    app.add_flag("-u,--unbuffered", job.unbuffered, "flush every row as it is written (without it, what is held goes out whenever the input would wait)");
    app.add_flag("-v,--verbose", verbose, "print the summary of flagged rows even when stderr is not a terminal");
    app.footer(R"(Examples:
  printf 't,v,vn,omega\n0,0.5,0,0\n0.1,0,0.5,0\n' | kin-solve
  kin-solve --units motor < twist.csv > legs.csv
  kin-solve --inverse --integrate < legs.csv > odometry.csv
  printf 'z,roll,pitch\n0.35,0,0.05\n' | kin-solve --posture
  gen-trajectory line --to 4,1 | kin-solve > legs.csv    (a world-frame trajectory is rotated into the body frame)
Exit status: 0 ok, 2 usage, 65 bad input data, 66 missing input or model, 74 I/O error.)");
    rig::cli::parse(app, argc, argv);
    job.units = units == "motor" ? rig::kin::Units::motor : rig::kin::Units::rim;
    if (!centre.empty()) {
      const auto xy = rig::cli::parse_point(centre);
      job.centre = {xy[0], xy[1]};
    }
    job.summary = verbose || rig::cli::stderr_is_terminal();
    return rig::kin::kin_solve(o, {std::cin, std::cout, std::cerr, rig::io::Provenance::of("kin-solve", argc, argv)});
  });
}
