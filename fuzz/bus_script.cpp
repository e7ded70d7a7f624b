// bus-send's script parser (rig/bus/text_script.hpp) on any text.
// Invariants: a refusal is a data error (65) at a line of the script; an accepted script's steps
// stand on increasing lines, with waits and windows in [0, 3600] s and tolerances >= 0; and the
// steps' own text, one a line, reads back to the same steps.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_check.hpp"
#include "rig/bus/text_script.hpp"
#include "rig/io/error.hpp"

namespace {

bool same_step(const rig::bus::ScriptStep& a, const rig::bus::ScriptStep& b) {
  return a.kind == b.kind && a.text == b.text && a.command == b.command && a.wait_s == b.wait_s && a.field == b.field &&
         a.value == b.value && a.tolerance == b.tolerance && a.within_s == b.within_s;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t n) {
  const std::string text(reinterpret_cast<const char*>(data), n);
  std::istringstream in(text);
  rig::bus::Script script;
  try {
    script = rig::bus::read_script(in, "fuzz.script");
  } catch (const rig::Error& e) {
    FUZZ_CHECK(e.code() == rig::Exit::data && e.where().file == "fuzz.script" && e.where().line >= 1);
    return 0;
  }
  std::size_t last_line = 0;
  std::string again;
  for (const auto& s : script.steps) {
    FUZZ_CHECK(s.line > last_line);
    last_line = s.line;
    FUZZ_CHECK(!s.text.empty());
    FUZZ_CHECK(s.wait_s >= 0 && s.wait_s <= 3600);
    if (s.within_s) FUZZ_CHECK(*s.within_s >= 0 && *s.within_s <= 3600);
    if (s.tolerance) FUZZ_CHECK(*s.tolerance >= 0 && std::isfinite(*s.tolerance));
    again += s.text + '\n';
  }
  // the steps as written read back to themselves
  std::istringstream in_again(again);
  const rig::bus::Script reread = rig::bus::read_script(in_again, "fuzz.script");
  FUZZ_CHECK(reread.steps.size() == script.steps.size());
  for (std::size_t i = 0; i < reread.steps.size(); ++i) FUZZ_CHECK(same_step(reread.steps[i], script.steps[i]));
  return 0;
}
