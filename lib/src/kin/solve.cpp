// kin-solve's entry: load the model, open the table, run the chosen job.
#include "rig/kin/solve.hpp"

#include "rig/io/csv.hpp"
#include "rig/io/files.hpp"
#include "rig/kin/model.hpp"
#include "solve_jobs.hpp"

namespace rig::kin {

int solve(const SolveOptions& options, std::istream& in, const std::string& in_name, std::ostream& out,
          std::ostream& diagnostics, const io::Provenance& provenance) {
  if (options.integrate && (options.posture || !options.inverse))
    fail_usage("--integrate goes with --inverse (the twist from the wheels), not with the forward or --posture jobs");
  if (options.units == Units::motor && options.posture) fail_usage("--units motor is for the twist jobs, not --posture");
  if (!(options.hold_speed_mps >= 0)) fail_usage("--hold-speed must be 0 or more");
  const Model model = load_model(options.model);
  io::CsvReader reader(in, in_name);
  io::CsvWriter writer(out, io::CsvWriter::Options{.precision = options.precision, .flush_each_row = options.unbuffered,
                                                   .hold_all = options.hold_whole_output});
  // a live input: what is written so far goes out whenever the next read would wait
  if (!options.hold_whole_output) reader.on_wait([&writer] { writer.flush_pending(); }, options.input_fd);
  if (options.posture)
    return options.inverse ? detail::inverse_posture(model, reader, writer, provenance)
                           : detail::forward_posture(model, reader, writer, provenance);
  return options.inverse ? detail::inverse_twist(options, model, reader, writer, provenance)
                         : detail::forward_twist(options, model, reader, writer, diagnostics, provenance);
}

int kin_solve(const KinSolveOptions& options, const io::Streams& streams) {
  io::Input in(options.input, streams.in);
  io::Output out(options.output, streams.out);
  // a regular file is whole from the start: hold the table until its last row has passed
  SolveOptions job = options.solve;
  job.hold_whole_output = in.is_regular_file() && out.streams();
  job.input_fd = in.is_stdin() ? 0 : -1;
  const int status = solve(job, in.stream(), in.name(), out.stream(), streams.err, streams.provenance);
  out.commit();
  return status;
}

} // namespace rig::kin
