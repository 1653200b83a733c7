// The map of a sweep: the swept keys and the chosen quantities of sweep.csv, in point order,
// drawn by tools/plot.py (curves for one key, heat maps for two).
#include "output/output.hpp"
#include "parameter_sweep/engine.hpp"
#include "parameter_sweep/parameter_sweep.hpp"
#include "problem_definition/scene.hpp"

#include <algorithm>
#include <fstream>
#include <map>

namespace flexb::sweep {

namespace {

/// The unit of a swept key: of its first part ("a+b" ties keys of one unit), without an index
/// ("damping.modal_ratios[0]"); "–" when dimensionless.
std::string key_unit(const std::string& key) {
  std::string k = key.substr(0, key.find('+'));
  k = k.substr(0, k.find('['));
  const std::string_view unit = scene::unit_of(k);
  return unit == "—" ? "–" : std::string(unit);
}

}  // namespace

MapResult plot_map(const Grid& grid, const std::filesystem::path& csv,
                   const std::vector<std::string>& quantities, const std::filesystem::path& png,
                   const std::string& title, const std::vector<std::string>& units) {
  const std::size_t n_axes = grid.axes().size();
  std::vector<std::size_t> picked;  // the axes of more than one value, then the quantities
  for (std::size_t j = 0; j < n_axes; ++j) {
    if (grid.axes()[j].n > 1) {
      picked.push_back(j);
    }
  }
  const std::size_t n_keys = picked.size();
  if (n_keys < 1 || n_keys > 2) {
    return {false, "a map needs one or two swept keys of more than one value, the sweep has " +
                       std::to_string(n_keys)};
  }
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) {
    return {false, csv.string() + ": no header"};
  }
  const std::vector<std::string> header = detail::split_csv_line(line);
  for (const std::string& q : quantities) {
    const auto it = std::find(header.begin(), header.end(), q);
    if (it == header.end()) {
      return {false, csv.string() + ": no column " + q};
    }
    picked.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::map<std::int64_t, std::string> rows;  // in point order
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = detail::split_csv_line(line);
    if (cells.size() != header.size()) {
      continue;  // an interrupted last line
    }
    std::string row;
    for (const std::size_t j : picked) {
      row += (row.empty() ? "" : ",") + cells[j];
    }
    rows[std::stoll(cells[n_axes])] = row;
  }
  std::filesystem::path data = png;
  data.replace_extension(".map-data.csv");
  std::string text;
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const std::string& name = header[picked[i]];
    std::string label = name;
    if (i < n_keys) {
      label += " (" + key_unit(name) + ")";
    } else if (i - n_keys < units.size() && !units[i - n_keys].empty()) {
      label += " (" + units[i - n_keys] + ")";
    }
    text += (text.empty() ? "" : ",") + label;
  }
  text += "\n";
  for (const auto& [p, row] : rows) {
    text += row + "\n";
  }
  out::write_file_atomically(data, text);
  out::PlotLabels labels;
  labels.title = title;
  const out::PlotResult r = out::plot(
      n_keys == 1 ? out::PlotKind::sweep_curves : out::PlotKind::sweep_map, data, png, labels);
  std::error_code ignored;
  std::filesystem::remove(data, ignored);
  return {r.ok, r.message};
}

}  // namespace flexb::sweep
