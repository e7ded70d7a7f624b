// A simulator run's summary document: schema, plant, the run's inputs, and the members in
// alphabetical order.
#include "rig/sim/summary_document.hpp"

#include <ostream>

#include "rig/io/json_writer.hpp"

namespace rig::sim {

io::Json summary_document(std::string_view schema, std::string_view plant, const RunInputs& inputs) {
  io::Json j;
  j["schema"] = schema;
  j["plant"] = plant;
  j["inputs"] = inputs.json();
  return j;
}

void write_summary_document(std::ostream& out, const io::Json& summary) {
  io::write_json(out, io::OrderedJson(summary));
}

} // namespace rig::sim
