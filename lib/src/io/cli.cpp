#include <cstdlib>
#include <ios>
#include <iostream>
#include <unistd.h>

#include <fmt/format.h>

#include "rig/io/cli.hpp"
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

int run_program(std::string_view program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const CLI::CallForHelp&) {
    return 0; // help was printed by parse()
  } catch (const CLI::CallForAllHelp&) {
    return 0;
  } catch (const CLI::CallForVersion&) {
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << fmt::format("{}: {}\n{}: try '{} --help'\n", program, e.what(), program, program);
    return static_cast<int>(Exit::usage);
  } catch (const Error& e) {
    std::cerr << e.diagnostic(program) << '\n';
    return static_cast<int>(e.code());
  } catch (const std::ios_base::failure& e) {
    // a read that failed below the stream (EIO, a file that vanished): an I/O error, said plainly
    std::cerr << fmt::format("{}: cannot read the input: {}\n", program, e.code().message());
    return static_cast<int>(Exit::io);
  } catch (const std::bad_alloc&) {
    std::cerr << fmt::format("{}: out of memory\n", program);
    return static_cast<int>(Exit::failed);
  } catch (const std::exception& e) {
    std::cerr << fmt::format("{}: {}\n", program, e.what());
    return static_cast<int>(Exit::failed);
  }
}

void parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    throw;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    throw;
  } catch (const CLI::CallForVersion&) {
    std::cout << app.get_name() << ' ' << rig::version << '\n';
    throw;
  }
}

std::string provenance(std::string_view program, int argc, char** argv) {
  return Provenance::of(program, argc, argv).comment();
}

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

CLI::Option* add_precision_option(CLI::App& app, int& precision) {
  return app.add_option("--precision", precision, "significant digits of numbers (default: shortest text that reads back exactly)")
      ->check(integer_between(1, 17))
      ->type_name("N");
}

bool stdout_is_terminal() { return ::isatty(STDOUT_FILENO) == 1; }
bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::filesystem::path find_model(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const bool bare = name_or_path.find('/') == std::string::npos;
  if (bare) {
    std::vector<fs::path> dirs;
    if (const char* env = std::getenv("RIG_SHARE"); env != nullptr && *env != '\0') dirs.emplace_back(env);
    dirs.emplace_back(RIG_INSTALL_SHARE_DIR);
    dirs.emplace_back(RIG_SOURCE_SHARE_DIR);
    for (const auto& d : dirs) {
      for (const auto& candidate : {d / name_or_path, d / (name_or_path + ".json")})
        if (fs::is_regular_file(candidate, ec)) return candidate;
    }
  }
  throw Error(Exit::no_input, fmt::format("cannot find model '{}': not a file, nor a model in share/rig ($RIG_SHARE, {})",
                                          clip_text(name_or_path, 100), RIG_INSTALL_SHARE_DIR));
}

} // namespace rig::io
