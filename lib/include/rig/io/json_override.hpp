#pragma once
// One value of a parsed JSON document replaced from the command line (sim-run --set PATH=VALUE):
// the value at a dotted path is found, the new text is read as a value of the same type, and the
// document is changed before its reader checks it, so every check of the reader still applies.
#include <string>
#include <string_view>

#include "rig/io/json.hpp"

namespace rig::io {

//! Replaces the value at `path` in `doc` (member names and array indices joined by '.', e.g.
//! "events.0.torque_Nm") by `text` read as the type of the value there: a number as a JSON
//! number, true or false for a boolean, an array as a JSON array, a string as `text` itself
//! (null takes any JSON value, else the text as a string). Returns the value set.
//! A path that does not exist, an object at the path, or a text that is not of the value's type
//! is a usage error (exit 2) "`label`: ..." naming the part of the path that failed (as
//! "`document`.path") and what is there (an object's members, an array's length, a value's type).
Json override_value(Json& doc, std::string_view path, std::string_view text, std::string_view label, std::string_view document);

} // namespace rig::io
