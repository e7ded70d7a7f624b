// sim-run airsat's wiring (sim_run_airsat.hpp): every input loaded and checked, then one run.
#include "rig/sim/sim_run_airsat.hpp"

#include <optional>

#include "rig/io/csv.hpp"
#include "rig/io/data.hpp"
#include "rig/io/files.hpp"
#include "rig/io/json.hpp"
#include "rig/sim/airsat_model.hpp"
#include "rig/sim/gains.hpp"
#include "rig/sim/reference.hpp"
#include "rig/sim/run_inputs.hpp"
#include "rig/sim/run_outputs.hpp"
#include "rig/sim/run_streams.hpp"
#include "rig/sim/scenario.hpp"

namespace rig::sim {

int sim_run_airsat(const AirsatRunOptions& o, const io::Streams& streams, BoardLink* link) {
  check_run_streams(o.reference, o.gains, o.summary, o.output);

  // the model and the scenario as read, with their --set overrides, recorded for the summary
  RunInputs inputs(streams.provenance, o.set, {"model", "scenario"});
  inputs.seed(o.run.seed);
  // the board's gains are checked against the model's control period
  const AirsatModel model = inputs.read("model", o.model, io::find_data(o.model, io::DataKind::model), [](const io::Document& d) { return parse_airsat_model(d); });
  const auto gains = [&] {
    io::Input g(o.gains, streams.in); // "-": the job's input (check_run_streams made sure the reference is not)
    return read_gains(io::read_json(g.stream(), g.name()), model.control_period_s);
  }();
  Scenario scenario;
  if (o.scenario.empty()) inputs.none("scenario");
  else scenario = inputs.read("scenario", o.scenario, find_scenario(o.scenario), [](const io::Document& d) { return parse_scenario(d); });
  if (link != nullptr) scenario.actuation = false; // a host on the link starts the board

  // the whole reference, every row checked, before the log's first byte
  io::Input in(o.reference, streams.in);
  io::CsvReader reader(in.stream(), in.name());
  const Reference reference(reader);

  // the log and the summary appear only when the run succeeds (streamed outputs aside)
  return run_with_outputs(
      o.output, o.summary, streams,
      [&](std::ostream& log) { return run_airsat(model, gains, scenario, o.run, reference, log, streams.provenance, link); },
      [&](std::ostream& out, const RunSummary& s) { write_summary(out, s, inputs); });
}

} // namespace rig::sim
