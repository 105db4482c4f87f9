#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/plan_io.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "planner/planner.h"
#include "proofs/area_lemma.h"
#include "proofs/plan_bounds.h"
#include "proofs/spatial_verifier.h"

namespace clm::app {

namespace {

nlohmann::json corridor_json(const AreaLemmaResult& lemma) {
  nlohmann::json overlaps = nlohmann::json::array();
  for (const auto& [i, j] : lemma.overlapping_pieces) overlaps.push_back({i, j});
  return {{"area", interval_json(lemma.area)},
          {"d_times_w", interval_json(lemma.d_times_w)},
          {"area_minus_dw", interval_json(lemma.area_minus_dw)},
          {"overlap", !lemma.overlapping_pieces.empty()},
          {"overlapping_pieces", overlaps}};
}

nlohmann::json spatial_json(const SpatialResult& r) {
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : r.gaps) {
    gaps.push_back({{"witness", point_json(g.witness)},
                    {"area", interval_json(g.area)},
                    {"s_range", {interval_json(g.s_range[0]), interval_json(g.s_range[1])}}});
  }
  nlohmann::json out = {{"gap_free", certainty_json(r.gap_free)}, {"gap_area", interval_json(r.gap_area)}, {"gaps", gaps}};
  if (!r.reason.empty()) out["reason"] = r.reason;
  return out;
}

void print_verify_text(const Scenario& scenario, const AreaLemmaResult& lemma, const PlanBounds& bounds,
                       const SpatialResult& spatial, std::ostream& out) {
  out << "scenario: " << scenario.name << "\n";
  out << "path: " << scenario.path.piece_count() << " pieces, length d in " << lemma.length.text() << "\n";
  out << "corridor: area(C) in " << lemma.area.text() << ", area(C) - d*w in " << lemma.area_minus_dw.text()
      << (lemma.overlapping_pieces.empty() ? "" : " (pieces overlap)") << "\n";
  out << "plan: " << bounds.traversals << " traversals, length in " << bounds.length.text() << ", ratio to (w/f) d in "
      << bounds.ratio.text() << "\n";
  out << "spatial: ";
  if (spatial.gap_free == Certainty::undecided) {
    out << "undecided (" << spatial.reason << ")\n";
    return;
  }
  out << (spatial.gap_free == Certainty::yes ? "gap-free (certified)" : "GAPS") << ", uncovered area in "
      << spatial.gap_area.text() << "\n";
  for (std::size_t i = 0; i < spatial.gaps.size(); ++i) {
    const Gap& g = spatial.gaps[i];
    out << "  gap " << i << ": area in " << g.area.text() << ", witness (" << to_exact_string(g.witness.x) << ", "
        << to_exact_string(g.witness.y) << "), s from " << g.s_range[0].text(9) << " to " << g.s_range[1].text(9) << "\n";
  }
}

}  // namespace

int run_verify(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm verify SCENARIO [--plan plan.json] [--spatial-only] [--json]", args);
  add_scenario_inputs(cl, "verify this plan file instead of the scenario's planner's plan");
  cl.add_flag("spatial-only", "skip the temporal part (the only part so far)");
  cl.parse(1);
  const auto [scenario, plan] = read_scenario_inputs(cl);
  const Corridor corridor(scenario.path, scenario.w);
  const AreaLemmaResult lemma = check_area_lemma(corridor);
  const PlanBounds bounds = plan_bounds(plan, scenario);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  if (cl.flag("json")) {
    const nlohmann::json report = {{"scenario", scenario.name},
                                   {"path", path_report_json(scenario.path)},
                                   {"corridor", corridor_json(lemma)},
                                   {"plan", plan_report_json(plan, bounds)},
                                   {"spatial", spatial_json(spatial)}};
    out << report.dump(2) << "\n";
  } else {
    print_verify_text(scenario, lemma, bounds, spatial, out);
  }
  return 0;
}

}  // namespace clm::app
