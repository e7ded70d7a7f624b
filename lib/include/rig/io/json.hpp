#pragma once
// JSON documents (DESIGN.md, Data contracts): one object with a "schema" member.
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "rig/io/error.hpp"

namespace rig::io {

using Json = nlohmann::json;

//! A parsed document and the name it came from, for diagnostics.
struct Document {
  Json json;
  std::string name;
};

//! Parses JSON text; a syntax error is a data error at its file:line:col.
Document parse_json(std::string_view text, std::string name);
//! Reads a JSON document from a stream.
Document read_json(std::istream& in, std::string name);
//! Reads a JSON file; a missing file exits 66.
Document load_json(const std::string& path);

//! Checks that the document is an object whose "schema" is `expected` (e.g. "rig.gains/1").
void require_schema(const Document& doc, std::string_view expected);

//! A member by key, or a data error naming the document, the key and what was expected.
const Json& member(const Document& doc, const Json& object, std::string_view key, std::string_view path);
//! A finite number at `value`, else a data error naming `path`.
double number(const Document& doc, const Json& value, std::string_view path);
//! A matrix given as an array of rows; `rows`/`cols` of -1 accept any size.
Eigen::MatrixXd matrix(const Document& doc, const Json& value, std::string_view path, int rows = -1, int cols = -1);
//! A vector given as an array of numbers; `size` of -1 accepts any size.
Eigen::VectorXd vector(const Document& doc, const Json& value, std::string_view path, int size = -1);

//! A matrix as an array of rows, a vector as an array.
Json to_json(const Eigen::MatrixXd& m);
Json to_json_vector(const Eigen::VectorXd& v);

//! Writes a document: two-space indent, one trailing newline.
void write_json(std::ostream& out, const Json& doc);

} // namespace rig::io
