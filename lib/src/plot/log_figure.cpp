// The figure of some logs (log_plot.hpp): which columns go where, their labels and units.
#include <algorithm>
#include <filesystem>
#include <numeric>

#include <fmt/format.h>

#include "rig/plot/log_plot.hpp"
#include "rig/plot/units.hpp"

namespace rig::plot {

namespace {

bool is_reference(const std::string& column) { return column.size() > 4 && column.ends_with("_ref"); }

const Values& column(const Log& log, const std::string& name) {
  const auto it = std::find(log.columns.begin(), log.columns.end(), name);
  const auto& v = log.values[static_cast<std::size_t>(it - log.columns.begin())];
  return v;
}

// 0, 1, 2, ... for plotting against the row number
Values row_numbers(std::size_t n) {
  auto v = std::make_shared<std::vector<double>>(n);
  std::iota(v->begin(), v->end(), 0.0);
  return v;
}

// the x column: --x, else t, else "" for the row number
std::string x_column(const PlotOptions& o, const std::vector<std::string>& header) {
  if (!o.x.empty()) return o.x;
  return std::find(header.begin(), header.end(), "t") != header.end() ? "t" : "";
}

// the panels: as given, or every column but x and the events (default_panels)
std::vector<std::vector<std::string>> panel_columns(const PlotOptions& o, const std::vector<std::string>& header) {
  if (!o.panels.empty()) return o.panels;
  const std::string x = x_column(o, header);
  std::vector<std::string> all;
  for (const auto& c : header)
    if (c != x && c != o.events) all.push_back(c);
  if (all.empty()) fail_data(fmt::format("nothing to plot: the log has no column besides '{}'", x.empty() ? header.front() : x));
  return default_panels(all);
}

// columns cut into `parts` runs of nearly equal length, in order
void cut(const std::vector<std::string>& columns, std::size_t parts, std::vector<std::vector<std::string>>& out) {
  for (std::size_t k = 0, from = 0; k < parts; ++k) {
    const std::size_t to = columns.size() * (k + 1) / parts;
    out.emplace_back(columns.begin() + static_cast<std::ptrdiff_t>(from), columns.begin() + static_cast<std::ptrdiff_t>(to));
    from = to;
  }
}

} // namespace

std::vector<std::vector<std::string>> default_panels(const std::vector<std::string>& columns) {
  if (columns.size() <= panel_columns_max) return {columns};
  // so many that at most panels_max panels take them: more columns per panel past that
  const std::size_t per = std::max(panel_columns_max, (columns.size() + panels_max - 1) / panels_max);
  // the columns grouped by unit, in the order the units first come
  std::vector<std::string> units;
  std::vector<std::vector<std::string>> groups;
  for (const auto& c : columns) {
    const std::string u = unit_of(c);
    const auto at = static_cast<std::size_t>(std::find(units.begin(), units.end(), u) - units.begin());
    if (at == units.size()) units.push_back(u), groups.emplace_back();
    groups[at].push_back(c);
  }
  // each group cut into nearly equal panels of at most `per`; neighbours that fit together merge
  std::vector<std::vector<std::string>> out;
  bool last_whole = false; // the last panel holds a whole group, open to the next
  for (const auto& g : groups) {
    const std::size_t parts = (g.size() + per - 1) / per;
    if (parts == 1 && last_whole && out.back().size() + g.size() <= per) {
      out.back().insert(out.back().end(), g.begin(), g.end());
      continue;
    }
    cut(g, parts, out);
    last_whole = parts == 1;
  }
  if (out.size() <= panels_max) return out;
  // too many units to keep apart: the columns, in unit order, cut into nearly equal panels
  std::vector<std::string> ordered;
  for (const auto& p : out) ordered.insert(ordered.end(), p.begin(), p.end());
  out.clear();
  cut(ordered, (ordered.size() + per - 1) / per, out);
  return out;
}

std::vector<std::string> needed_columns(const PlotOptions& o, const std::vector<std::string>& header) {
  std::vector<std::string> out;
  auto add = [&](const std::string& c) {
    if (!c.empty() && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  if (!o.paths.empty()) {
    for (const auto& p : o.paths) add(p.x), add(p.y);
    return out;
  }
  add(x_column(o, header));
  for (const auto& panel : panel_columns(o, header))
    for (const auto& c : panel) add(c);
  add(o.events);
  return out;
}

Figure build_figure(const PlotOptions& o, const std::vector<Log>& logs) {
  Figure f;
  f.title = o.title;
  if (logs.empty()) return f;
  const bool several = logs.size() > 1;
  // a series' legend label: the column, the log, or both
  auto label = [&](const Log& log, const std::string& what, bool alone) {
    if (!several) return what;
    return alone ? log.label : fmt::format("{}: {}", log.label, what);
  };

  if (!o.paths.empty()) {
    // paths: one panel, equal scale
    Panel panel;
    panel.equal_scale = true;
    std::vector<std::string> xs, ys;
    for (const auto& log : logs) {
      for (const auto& p : o.paths) {
        const std::size_t k = panel.series.size();
        panel.series.push_back({label(log, fmt::format("{}, {}", p.x, p.y), o.paths.size() == 1), column(log, p.x),
                                column(log, p.y), palette(k), dash_of(k, is_reference(p.x) || is_reference(p.y))});
        xs.push_back(p.x);
        ys.push_back(p.y);
      }
    }
    f.x_label = axis_label(xs);
    panel.y_label = axis_label(ys);
    f.panels.push_back(std::move(panel));
  } else {
    // series against x, panel by panel
    const std::string x = x_column(o, logs.front().columns);
    f.x_label = x.empty() ? "row" : axis_label({x});
    std::vector<Values> xv;
    for (const auto& log : logs) xv.push_back(x.empty() ? row_numbers(log.rows) : column(log, x));
    for (const auto& cols : panel_columns(o, logs.front().columns)) {
      Panel panel;
      for (std::size_t li = 0; li < logs.size(); ++li)
        for (const auto& c : cols) {
          const std::size_t k = panel.series.size();
          panel.series.push_back(
              {label(logs[li], c, cols.size() == 1), xv[li], column(logs[li], c), palette(k), dash_of(k, is_reference(c))});
        }
      panel.y_label = axis_label(cols);
      f.panels.push_back(std::move(panel));
    }
    // events: where the state column changes, the new state
    if (!o.events.empty()) {
      for (std::size_t li = 0; li < logs.size(); ++li) {
        const auto& state = *column(logs[li], o.events);
        for (std::size_t i = 1; i < state.size(); ++i) {
          if (state[i] == state[i - 1]) continue;
          const std::string what = fmt::format("{}={}", o.events, state[i]);
          f.events.push_back({(*xv[li])[i], several ? fmt::format("{}: {}", logs[li].label, what) : what});
        }
      }
    }
  }
  for (const auto& [index, h] : o.hlines) {
    auto& panel = f.panels[std::min(index, f.panels.size() - 1)];
    panel.hlines.push_back({h.y, h.label.empty() ? fmt::format("{}", h.y) : h.label});
  }
  return f;
}

} // namespace rig::plot
