#pragma once
// Conventions every program shares: the error-to-exit-code boundary, provenance lines,
// inputs and outputs named by path or "-", and where share/rig lives.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "rig/io/error.hpp"
#include "rig/io/files.hpp"
#include "rig/io/flag_checks.hpp"
#include "rig/io/streams.hpp"

namespace rig::io {

//! Runs a program's body: parses nothing itself, but maps every exception to its diagnostic
//! on stderr and its exit status (CLI11 parse errors to 2, rig::Error to its code).
int run_program(std::string_view program, const std::function<int()>& body);

//! Parses the command line with CLI11, turning --help into exit 0 by a special exception.
void parse(CLI::App& app, int argc, char** argv);

//! "# program version args..." for the output's comments (arguments quoted when needed).
std::string provenance(std::string_view program, int argc, char** argv);

//! Adds the shared --precision option to an app.
CLI::Option* add_precision_option(CLI::App& app, int& precision);

//! True when the stream is a terminal (for progress and previews; never on a pipe).
bool stdout_is_terminal();
bool stderr_is_terminal();

//! A model file: a path as given if it exists, else NAME or NAME.json in share/rig
//! ($RIG_SHARE, the installed data dir, the source tree). Missing: exit 66.
std::filesystem::path find_model(const std::string& name_or_path);

} // namespace rig::io
