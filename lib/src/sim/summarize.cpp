// sim-run summarize (summarize.hpp): summaries checked against the first, flattened into rows.
#include "rig/sim/summarize.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "rig/io/csv.hpp"
#include "rig/io/error.hpp"

namespace rig::sim {

namespace {

// one summary's figures in the order of its members (alphabetical, as written): the name and
// the value, none for a null
struct Figure {
  std::string name;
  std::optional<double> value;
};

void flatten(const io::Json& j, const std::string& prefix, std::vector<Figure>& out) {
  for (const auto& [key, v] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (v.is_object()) flatten(v, name, out);
    else if (v.is_number()) out.push_back({name, v.get<double>()});
    else if (v.is_boolean()) out.push_back({name, v.get<bool>() ? 1.0 : 0.0});
    else if (v.is_null()) out.push_back({name, std::nullopt});
    // strings (names) and arrays (faults, the log's columns) are not a row's numbers
  }
}

// the results: every member but the document's own and the inputs
std::vector<Figure> results_of(const io::Json& summary) {
  io::Json results = summary;
  for (const char* own : {"schema", "plant", "inputs"}) results.erase(own);
  std::vector<Figure> out;
  flatten(results, "", out);
  return out;
}

std::string names_of(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("none") : out;
}

// the varied inputs: the seed, when the plant has one, then each --set path with its value
std::vector<Figure> varied_inputs(const io::Node& inputs) {
  std::vector<Figure> out;
  if (const auto seed = inputs.find("seed")) {
    const double s = seed->number();
    if (s != std::floor(s) || s < 0 || s > 9007199254740992.0) seed->refuse("expected a seed a CSV cell holds exactly (0 to 2^53)");
    out.push_back({"seed", s});
  }
  const io::Node set = inputs.at("set");
  if (!set.is_object()) set.fail(fmt::format("expected an object of --set paths and values, got {}", set.json().dump()));
  for (const auto& [path, value] : set.members()) {
    if (value.json().is_boolean()) out.push_back({path, value.boolean() ? 1.0 : 0.0});
    else if (value.is_number()) out.push_back({path, value.number()});
    else value.fail(fmt::format("--set {} is {}: summarize writes numbers, so a swept value must be a number or a boolean", path, value.json().dump()));
  }
  return out;
}

std::vector<std::string> names(const std::vector<Figure>& figures) {
  std::vector<std::string> out;
  for (const auto& f : figures) out.push_back(f.name);
  return out;
}

} // namespace

SweepTable sweep_table(const std::vector<io::Document>& summaries) {
  SweepTable table;
  if (summaries.empty()) return table;
  std::string schema, plant, first_name;
  std::vector<std::string> input_names, result_names;
  std::vector<std::vector<Figure>> runs; // each summary's inputs then results
  std::vector<bool> has_null;
  for (const io::Document& doc : summaries) {
    const io::Node root = doc.root();
    if (!root.is_object()) root.fail(fmt::format("expected a summary (a JSON object), got {}", doc.json.dump().substr(0, 40)));
    const std::string s = root.at("schema").string(), p = root.at("plant").string();
    const auto inputs = root.find("inputs");
    if (!inputs) root.fail("no \"inputs\": expected a summary written by this sim-run, which records the run's inputs");
    const std::vector<Figure> in = varied_inputs(*inputs), out = results_of(doc.json);
    if (runs.empty()) {
      schema = s, plant = p, first_name = doc.name;
      input_names = names(in), result_names = names(out);
      has_null.assign(out.size(), false);
    } else {
      if (s != schema || p != plant)
        fail_data(fmt::format("a summary of schema {} and plant {}: expected one sweep's summaries, all {} of plant {} as {} is",
                              s, p, schema, plant, first_name), Where{doc.name});
      if (names(in) != input_names)
        fail_data(fmt::format("its varied inputs are {}: expected those of {}: {}", names_of(names(in)), first_name, names_of(input_names)),
                  Where{doc.name});
      if (names(out) != result_names)
        fail_data(fmt::format("its results are not those of {} (other members, or a value of another kind): expected the figures of one plant",
                              first_name), Where{doc.name});
    }
    for (std::size_t k = 0; k < out.size(); ++k)
      if (!out[k].value) has_null[k] = true;
    std::vector<Figure> run = in;
    run.insert(run.end(), out.begin(), out.end());
    runs.push_back(std::move(run));
  }
  // the columns: the inputs, then each result that every summary has a value of
  table.columns = input_names;
  std::vector<std::size_t> kept; // indices into a run's figures
  for (std::size_t k = 0; k < input_names.size(); ++k) kept.push_back(k);
  for (std::size_t k = 0; k < result_names.size(); ++k) {
    if (has_null[k]) {
      table.notes.push_back(fmt::format("{}: null in some summary (no value), left out", result_names[k]));
      continue;
    }
    table.columns.push_back(result_names[k]);
    kept.push_back(input_names.size() + k);
  }
  for (const auto& run : runs) {
    std::vector<double> row;
    for (const std::size_t k : kept) row.push_back(*run[k].value);
    table.rows.push_back(std::move(row));
  }
  return table;
}

int sim_run_summarize(const SummarizeOptions& o, const io::Streams& streams) {
  if (o.summaries.empty()) fail_usage("summarize: expected SUMMARY.json files, one per run");
  std::vector<io::Document> docs;
  for (const std::string& path : o.summaries) {
    if (path == "-") fail_usage("summarize: a summary is a file: expected paths, not -");
    docs.push_back(io::load_json(path));
  }
  const SweepTable table = sweep_table(docs);
  io::CsvWriter csv(streams.out, io::CsvWriter::Options{.precision = o.precision});
  csv.comment(streams.provenance.comment());
  for (const std::string& note : table.notes) csv.comment(note);
  csv.header(table.columns);
  for (const auto& row : table.rows) csv.row(row);
  csv.finish();
  return 0;
}

} // namespace rig::sim
