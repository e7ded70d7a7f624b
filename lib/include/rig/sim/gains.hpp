#pragma once
// LQI gains from lqi-gains ("rig.gains/1") for the Airsat board.
#include <string>

#include "rig/io/json.hpp"
#include "airsat/lqi.hpp"

namespace rig::sim {

//! Reads the document through control::read_gains and checks it for the board (states, inputs,
//! integrated outputs, K_state 3x6, K_integral 3x3, a discrete design's dt the board's control
//! period); zeroes residue entries.
rigfw::LqiGains<double> read_gains(const io::Document& doc, double control_period_s);
//! Loads and checks a gains file, or standard input for "-"; a missing file exits 66.
rigfw::LqiGains<double> load_gains(const std::string& path, double control_period_s);

} // namespace rig::sim
