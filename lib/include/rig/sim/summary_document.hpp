#pragma once
// A simulator run's summary document (--summary FILE): every plant's summary is one JSON object
// that names its schema and its plant, then the run's figures, written with its members in
// alphabetical order so that summaries diff cleanly between runs and between plants. Every
// summary records the run's inputs (run_inputs.hpp) the same way, as its "inputs" member.
#include <iosfwd>
#include <string_view>

#include "rig/io/json.hpp"
#include "rig/sim/run_inputs.hpp"

namespace rig::sim {

//! The start of a summary: {"schema": schema, "plant": plant, "inputs": inputs.json()}; the
//! caller adds the figures.
io::Json summary_document(std::string_view schema, std::string_view plant, const RunInputs& inputs);

//! Writes a summary, its members in alphabetical order, in the readable JSON layout.
void write_summary_document(std::ostream& out, const io::Json& summary);

} // namespace rig::sim
