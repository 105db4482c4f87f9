/// \file `clm sweep` and `clm sweep-merge`: the paper's Tables I and II over
/// a grid of UAV speeds, in worker processes or in shards on many machines.

#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/json_document.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/io/sweep_plot.h"
#include "app/io/report_json.h"
#include "app/io/scenario_reader.h"
#include "app/io/status_text.h"
#include "geometry/input_error.h"
#include "parallel/worker_process.h"
#include "proofs/certified_planners.h"
#include "proofs/temporal_verifier.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>

namespace clm::app {

namespace {

struct Task {
  std::size_t index;
  std::string file;
  Rational v_uav;
};

std::vector<Rational> parse_speeds(const std::string& text) {
  const auto first = text.find(':'), second = text.rfind(':');
  if (first == std::string::npos || first == second) throw InputError("--speeds", "must be FROM:TO:STEP, e.g. 20:30:1");
  const Rational from = parse_rational_text(text.substr(0, first), "--speeds");
  const Rational to = parse_rational_text(text.substr(first + 1, second - first - 1), "--speeds");
  const Rational step = parse_rational_text(text.substr(second + 1), "--speeds");
  if (from <= 0 || step <= 0 || to < from) throw InputError("--speeds", "needs 0 < FROM <= TO and STEP > 0");
  if ((to - from) / step > 1000) throw InputError("--speeds", "at most 1001 speeds");
  std::vector<Rational> out;
  for (Rational v = from; v <= to; v += step) out.push_back(v);
  return out;
}

std::pair<std::size_t, std::size_t> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard", "must be i/n, 0 <= i < n");
  const std::size_t i = parse_whole_number(text.substr(0, slash), "--shard", 0, 100000);
  const std::size_t n = parse_whole_number(text.substr(slash + 1), "--shard", 1, 100000);
  if (n == 0 || i >= n) throw InputError("--shard", "must be i/n, 0 <= i < n");
  return {i, n};
}

/// One row of Table I: distance flown and coverage at one speed.
nlohmann::json run_task(const Task& task, const ScenarioOverrides& overrides, const TemporalOptions& options) {
  ScenarioOverrides with_speed = overrides;
  with_speed["v_uav"] = to_exact_string(task.v_uav);
  const Scenario scenario = read_scenario_file(task.file, with_speed);
  const TeamPlan plan = plan_from_file_or_planner(scenario, std::nullopt);
  const Corridor corridor(scenario.path, scenario.w);
  const SpatialResult spatial = verify_spatial(corridor, plan, scenario.f);
  const TemporalResult t = verify_temporal(corridor, plan, scenario, spatial, options);
  const char* status = status_name(t.status);
  return {{"index", task.index},
          {"scenario", scenario.name},
          {"planner", plan.planner},
          {"v_uav", exact_json(task.v_uav)},
          {"distance", interval_json(team_length(plan))},
          {"coverage_percent", interval_json(t.coverage_percent)},
          {"status", status},
          {"timely", certainty_json(t.timely)},
          {"gap_free", certainty_json(spatial.gap_free)},
          {"bound_w_over_f_v_gv", exact_json(scenario.w / scenario.f * scenario.v_gv)}};
}

void print_progress(std::size_t done, std::size_t total) {
  const std::size_t width = 30, filled = total == 0 ? width : done * width / total;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done << "/" << total
            << (done == total ? "\n" : "") << std::flush;
}

/// A task's row as one line of JSON, or {"error": why}: what a worker
/// process replies.
std::string task_reply(const Task& task, const ScenarioOverrides& overrides, const TemporalOptions& options) {
  try {
    return run_task(task, overrides, options).dump();
  } catch (const std::exception& e) {
    return nlohmann::json{{"error", e.what()}}.dump();
  }
}

/// Every task's row, in `jobs` worker processes, each handed the next task
/// as soon as it has answered the last (independent verifications: nothing
/// shared, nothing to lock).
nlohmann::json run_tasks(const std::vector<Task>& tasks, std::size_t jobs, const ScenarioOverrides& overrides,
                         const TemporalOptions& options) {
  std::vector<std::unique_ptr<WorkerProcess>> pool;
  for (std::size_t k = 0; k < std::min(jobs, tasks.size()); ++k) {
    pool.push_back(std::make_unique<WorkerProcess>(
        [&](const std::string& request) { return task_reply(tasks.at(std::stoul(request)), overrides, options); }));
  }
  std::vector<WorkerProcess*> waiting(pool.size(), nullptr);
  std::size_t next = 0;
  const auto hand_out = [&](std::size_t k) {
    if (next < tasks.size() && pool[k]->send(std::to_string(next++))) waiting[k] = pool[k].get();
  };
  for (std::size_t k = 0; k < pool.size(); ++k) hand_out(k);
  nlohmann::json rows = nlohmann::json::array();
  print_progress(0, tasks.size());
  while (const auto k = WorkerProcess::wait_for_any(waiting)) {
    waiting[*k] = nullptr;
    const auto reply = pool[*k]->receive();
    if (!reply) throw std::runtime_error("a sweep worker process died");
    nlohmann::json row = nlohmann::json::parse(*reply);
    if (row.contains("error")) throw std::runtime_error(row["error"].get<std::string>());
    rows.push_back(std::move(row));
    print_progress(rows.size(), tasks.size());
    hand_out(*k);
  }
  if (rows.size() != tasks.size()) throw std::runtime_error("a sweep worker process died");
  return rows;
}

/// InputError unless `row` has every field of a sweep row that the tables
/// read, of the right kind (a shard file is input like any other).
void check_row(const nlohmann::json& row, const std::string& field) {
  const auto is_enclosure = [](const nlohmann::json& v) {
    return v.is_object() && v.contains("lo") && v["lo"].is_string() && v.contains("hi") && v["hi"].is_string();
  };
  const bool ok = row.is_object() && row.contains("index") && row["index"].is_number_unsigned() && row.contains("scenario") &&
                  row["scenario"].is_string() && row.contains("planner") && row["planner"].is_string() && row.contains("v_uav") &&
                  row["v_uav"].is_string() && row.contains("distance") && is_enclosure(row["distance"]) &&
                  row.contains("coverage_percent") && is_enclosure(row["coverage_percent"]) &&
                  row["coverage_percent"].contains("approx") && row["coverage_percent"]["approx"].is_number() &&
                  row.contains("status") && row["status"].is_string() && row.contains("timely") && row.contains("gap_free") &&
                  row.contains("bound_w_over_f_v_gv") && row["bound_w_over_f_v_gv"].is_string();
  if (!ok) throw InputError(field, "not a row of clm sweep --json output");
  parse_rational_text(row["v_uav"].get<std::string>(), field + ".v_uav");
  parse_rational_text(row["bound_w_over_f_v_gv"].get<std::string>(), field + ".bound_w_over_f_v_gv");
}

/// Table II: per scenario, the least grid speed at which the plan is complete.
nlohmann::json least_speeds(const nlohmann::json& rows) {
  std::map<std::string, std::pair<std::optional<Rational>, std::optional<Rational>>> least;  // complete, timely
  for (const auto& row : rows) {
    auto& [complete, timely] = least[row["scenario"].get<std::string>()];
    const Rational v = parse_rational_text(row["v_uav"].get<std::string>(), "v_uav");
    if (row["status"] == "complete" && (!complete || v < *complete)) complete = v;
    if (row["timely"] == true && (!timely || v < *timely)) timely = v;
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, speeds] : least) {
    out.push_back({{"scenario", name},
                   {"least_complete_speed", speeds.first ? exact_json(*speeds.first) : nlohmann::json(nullptr)},
                   {"least_timely_speed", speeds.second ? exact_json(*speeds.second) : nlohmann::json(nullptr)}});
  }
  return out;
}

void write_tables(nlohmann::json rows, bool json, const std::optional<std::string>& plot, std::ostream& out) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a["index"] < b["index"]; });
  if (plot) write_file_atomically(*plot, sweep_plot_svg(rows, least_speeds(rows)));
  if (json) {
    out << nlohmann::json{{"rows", rows}, {"least_speeds", least_speeds(rows)}}.dump(2) << "\n";
    return;
  }
  out << "scenario,planner,v_uav,distance_lo,distance_hi,coverage_lo,coverage_hi,status,timely,gap_free\n";
  for (const auto& r : rows) {
    out << r["scenario"].get<std::string>() << "," << r["planner"].get<std::string>() << "," << r["v_uav"].get<std::string>()
        << "," << r["distance"]["lo"].get<std::string>() << "," << r["distance"]["hi"].get<std::string>() << ","
        << r["coverage_percent"]["lo"].get<std::string>() << "," << r["coverage_percent"]["hi"].get<std::string>() << ","
        << r["status"].get<std::string>() << "," << r["timely"].dump() << "," << r["gap_free"].dump() << "\n";
  }
  out << "\nscenario,least_complete_speed,least_timely_speed\n";
  for (const auto& r : least_speeds(rows)) {
    out << r["scenario"].get<std::string>() << "," << (r["least_complete_speed"].is_null() ? "none" : r["least_complete_speed"].get<std::string>())
        << "," << (r["least_timely_speed"].is_null() ? "none" : r["least_timely_speed"].get<std::string>()) << "\n";
  }
}

}  // namespace

int run_sweep(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm sweep SCENARIO... --speeds FROM:TO:STEP [--jobs N] [--shard i/n] [--tol PP] [--json] [--plot out.svg]", args);
  cl.add_option("speeds", "UAV speeds FROM:TO:STEP in m/s (exact)");
  cl.add_option("jobs", "worker processes (default 1)");
  cl.add_option("shard", "run only task k with k mod n = i (merge shards with clm sweep-merge)");
  cl.add_option("tol", "coverage enclosure width, percentage points (default 0.01)");
  cl.add_flag("json", "print JSON (needed for sweep-merge) instead of CSV");
  cl.add_option("plot", "also draw coverage against speed and the least speeds as SVG here");
  cl.add_scenario_overrides({"v_uav"});  // the speeds are --speeds
  cl.parse(1, 1000);
  if (!cl.option("speeds")) throw InputError("--speeds", "required, e.g. --speeds 20:30:1");
  const std::vector<Rational> speeds = parse_speeds(*cl.option("speeds"));
  std::size_t jobs = 1;
  if (const auto j = cl.option("jobs")) jobs = parse_whole_number(*j, "--jobs", 1, 256);
  const auto shard = cl.option("shard") ? parse_shard(*cl.option("shard")) : std::pair<std::size_t, std::size_t>{0, 1};
  TemporalOptions options;
  options.tolerance_percent = Rational(1, 100);
  if (const auto tol = cl.option("tol")) {
    options.tolerance_percent = parse_rational_text(*tol, "--tol");
    if (options.tolerance_percent <= 0) throw InputError("--tol", "must be > 0");
  }
  const ScenarioOverrides overrides = cl.overrides();
  std::vector<Task> tasks;
  for (const auto& file : cl.positionals()) {
    check_plan_size_bound(read_scenario_file(file, overrides));  // bad input fails before any work starts
    for (const auto& v : speeds) tasks.push_back({tasks.size(), file, v});
  }
  std::vector<Task> mine;
  for (const auto& t : tasks) {
    if (t.index % shard.second == shard.first) mine.push_back(t);
  }
  const nlohmann::json rows = run_tasks(mine, jobs, overrides, options);
  write_tables(rows, cl.flag("json"), cl.option("plot"), out);
  return 0;
}

int run_sweep_merge(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm sweep-merge SHARD.json... [--json] [--plot out.svg]", args);
  cl.add_flag("json", "print JSON instead of CSV");
  cl.add_option("plot", "also draw the merged sweep as SVG here");
  cl.parse(1, 100000);
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& file : cl.positionals()) {
    read_json_file(file);  // malformed JSON: one clear error naming the file
    std::ifstream in(file);
    nlohmann::json shard;
    try {
      shard = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      throw InputError(file, "not a clm sweep --json output");
    }
    if (!shard.is_object() || !shard.contains("rows") || !shard["rows"].is_array()) {
      throw InputError(file + ": rows", "missing: not a clm sweep --json output");
    }
    for (std::size_t i = 0; i < shard["rows"].size(); ++i) {
      check_row(shard["rows"][i], file + ": rows[" + std::to_string(i) + "]");
      rows.push_back(shard["rows"][i]);
    }
  }
  write_tables(rows, cl.flag("json"), cl.option("plot"), out);
  return 0;
}

}  // namespace clm::app
