#include "app/commands.h"
#include "app/command_line.h"
#include "app/io/number_text.h"
#include "app/io/path_reader.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "geometry/input_error.h"
#include "proofs/area_lemma.h"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace clm::app {

namespace {

nlohmann::json lemma_json(const Path& path, const AreaLemmaResult& r) {
  nlohmann::json overlaps = nlohmann::json::array();
  for (const auto& [i, j] : r.overlapping_pieces) overlaps.push_back({i, j});
  return {{"path", path_report_json(path)},
          {"corridor",
           {{"area", interval_json(r.area)},
            {"d_times_w", interval_json(r.d_times_w)},
            {"area_minus_dw", interval_json(r.area_minus_dw)},
            {"overlap", !r.overlapping_pieces.empty()},
            {"overlapping_pieces", overlaps}}},
          {"lemma", {{"holds", r.holds}}}};
}

void print_lemma_text(const Path& path, const AreaLemmaResult& r, std::ostream& out) {
  out << "path: " << path.piece_count() << " pieces, length d in " << r.length.text() << "\n";
  out << "corridor: area(C) in " << r.area.text() << "\n";
  out << "          d * w   in " << r.d_times_w.text() << "\n";
  out << "  area(C) - d * w in " << r.area_minus_dw.text() << "\n";
  out << "overlapping pieces:";
  if (r.overlapping_pieces.empty()) out << " none";
  for (const auto& [i, j] : r.overlapping_pieces) out << " (" << i << ", " << j << ")";
  out << "\nLemma 2 (area(C) = d * w): " << (r.holds ? "holds" : "does not hold") << "\n";
}

}  // namespace

int run_lemma(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm lemma PATH [--w W] [--json]", args);
  cl.add_option("w", "corridor width (exact rational); defaults to a scenario's w");
  cl.add_flag("json", "print the report as JSON");
  cl.parse(1);
  const JsonValue document = read_json_file(cl.positional(0));
  const std::optional<std::string> w_text = cl.option("w");
  std::optional<Path> path;
  Rational w;
  const bool is_scenario = document.kind == JsonValue::Kind::object &&
                           std::any_of(document.members.begin(), document.members.end(),
                                       [](const auto& m) { return m.key == "path"; });
  if (is_scenario) {
    ScenarioOverrides overrides;
    if (w_text) overrides["w"] = *w_text;
    Scenario scenario = read_scenario(document, overrides);
    w = scenario.w;
    path.emplace(std::move(scenario.path));
  } else {
    if (!w_text) throw InputError("--w", "required for a path file");
    w = parse_rational_text(*w_text, "--w");
    if (w <= 0) throw InputError("--w", "must be > 0");
    path.emplace(read_path(document, "", w));
  }
  const Corridor corridor(*path, w);
  const AreaLemmaResult result = check_area_lemma(corridor);
  if (cl.flag("json")) {
    out << lemma_json(*path, result).dump(2) << "\n";
  } else {
    print_lemma_text(*path, result, out);
  }
  return 0;
}

}  // namespace clm::app
