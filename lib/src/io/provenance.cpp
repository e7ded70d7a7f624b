// Provenance (streams.hpp): the program, its version and its arguments, as a shell would retype them.
#include <fmt/format.h>

#include "rig/io/streams.hpp"
#include "rig/version.hpp"

namespace rig::io {

namespace {
// quote an argument for the provenance line when a shell would need it
std::string shell_quote(std::string_view arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.,:/=+@%") == std::string_view::npos;
  if (plain) return std::string(arg);
  std::string out = "'";
  for (char c : arg) {
    if (c == '\'') out += "'\\''";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out + "'";
}
} // namespace

std::string Provenance::text() const {
  std::string out = fmt::format("{} {}", program, rig::version);
  for (const auto& a : args) out += ' ' + shell_quote(a);
  return out;
}

std::string Provenance::comment() const { return "# " + text(); }

Provenance Provenance::of(std::string_view program, int argc, char** argv) {
  Provenance p{std::string(program), {}};
  for (int i = 1; i < argc; ++i) p.args.emplace_back(argv[i]);
  return p;
}

} // namespace rig::io
