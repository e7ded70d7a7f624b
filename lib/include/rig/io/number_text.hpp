#pragma once
// The text of a number in a CSV table (doc/design.md, Data contracts): the shortest text that reads
// back to the same double, laid out exactly as fmt::format("{}") lays it out.
#include <cstddef>

namespace rig::io {

//! Room write_shortest() may need: "-2.2250738585072014e-308" is 24 characters.
inline constexpr std::size_t max_number_chars = 24;

//! Writes `value` at `out` as fmt::format("{}", value) would (with -0 as "0"), and returns the
//! end. Whole numbers below 1e15 print as integers; nan and inf as "nan", "inf", "-inf".
char* write_shortest(char* out, double value) noexcept;

} // namespace rig::io
