#pragma once
// Where the values of a parsed document stand in its text (json.cpp finds them, Node reads them).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rig/io/json.hpp"

namespace rig::io {

//! A value's line:col; for an object, its keys (in the text's order) with their places and
//! items[i] the value of keys[i]; for an array, its items.
struct Place {
  struct Key {
    std::string text;
    std::size_t line = 0, col = 0;
  };
  std::size_t line = 0, col = 0;
  std::vector<Key> keys;
  std::vector<Place> items;
};

//! "a number", "an array of 3", ...: what a value is, for diagnostics.
std::string kind_of(const Json& v);

//! Keys that are comments in every document: "note", "source" and those ending in "_note".
bool is_comment_key(std::string_view key);

} // namespace rig::io
