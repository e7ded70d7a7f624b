// log-plot: plots of any CSV log to SVG, PNG or PDF, or a preview in the terminal (issue 6).
#include <iostream>

#include "rig/io/cli.hpp"
#include "rig/plot/cli.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  return rig::io::run_program("log-plot", [&] {
    CLI::App app{"log-plot: plots of CSV logs: series against t or any column, stacked panels, x-y paths"};
    rig::plot::CommandLine cl;
    rig::plot::add_options(app, cl);
    rig::io::parse(app, argc, argv);
    rig::plot::finish(app, cl);
    return rig::plot::run_log_plot(cl.plot, cl.output, std::cin, std::cout, rig::io::stdout_is_terminal());
  });
}
