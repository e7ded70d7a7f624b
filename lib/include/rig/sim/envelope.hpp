#pragma once
// The model's envelope (share/rig/airsat.json "envelope"): a state beyond it is no longer a run the
// model describes, and sim-run stops there as diverged.
#include <optional>
#include <string>

#include "rig/sim/airsat_model.hpp"
#include "rig/sim/airsat_plant.hpp"

namespace rig::sim {

//! The first quantity beyond the envelope, as "position error 2.1 m exceeds the envelope's 1 m";
//! empty inside it. `position_error_m` is given only while a reference is being tracked.
std::string envelope_breach(const AirsatModel& m, const AirsatState& s, std::optional<double> position_error_m);

} // namespace rig::sim
