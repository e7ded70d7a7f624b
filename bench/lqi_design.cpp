// bench-lqi-design: the in-process time of the Airsat thesis's 9-state LQI design (CARE by the
// sign function with Newton refinement, gains, poles), the job bench/lqi-gains.sh compares with
// scipy's solve_continuous_are and Octave's lqr. Prints the median and quartiles in microseconds.
//   bench-lqi-design [repetitions]   (also prints the fastest run: the figure least disturbed by other load)
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

#include <fmt/format.h>

#include "rig/control/design.hpp"
#include "rig/cli/program.hpp"
#include "rig/io/data.hpp"

int main(int argc, char** argv) {
  return rig::cli::run_program("bench-lqi-design", [&] {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2000;
    const rig::control::Design d = rig::control::read_design(rig::io::load_json(rig::io::find_data("airsat-lqi", rig::io::DataKind::design).string()));
    std::vector<double> us;
    us.reserve(static_cast<std::size_t>(reps));
    double sink = 0;
    for (int i = 0; i < reps; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const rig::control::Gains g = rig::control::design_gains(d);
      const auto t1 = std::chrono::steady_clock::now();
      sink += g.solution.K(0, 0);
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    std::sort(us.begin(), us.end());
    const auto at = [&](double q) { return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))]; };
    std::cout << fmt::format("median_us {:.2f} q1_us {:.2f} q3_us {:.2f} min_us {:.2f} reps {} check {:.6f}\n", at(0.5), at(0.25), at(0.75), us.front(), reps,
                             sink / reps);
    return 0;
  });
}
