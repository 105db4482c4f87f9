/// \file The Python extension `clm._clm`: the library behind `import clm`.
/// Every function takes and returns JSON text (the same documents the
/// command line reads and prints); python/clm/__init__.py turns them into
/// dicts and fractions. Long computations release the GIL and stop on
/// Ctrl-C: the verifier asks, before each cell, whether a signal is pending.

#include "app/io/json_document.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/io/render.h"
#include "app/io/report_json.h"
#include "proofs/speed_lower_bound.h"
#include "app/io/scenario_reader.h"
#include "geometry/input_error.h"
#include "geometry/swath.h"
#include "proofs/certified_planners.h"
#include "proofs/failure_timeline.h"
#include "proofs/min_speed.h"
#include "proofs/verify_report.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <unistd.h>

namespace py = pybind11;

namespace clm::python {

namespace {

struct Inputs {
  Scenario scenario;
  TeamPlan plan;
};

Inputs read_inputs(const std::string& scenario_json, const std::map<std::string, std::string>& overrides,
                   const std::optional<std::string>& plan_json) {
  Scenario scenario = read_scenario(parse_json(scenario_json, "scenario"), overrides);
  if (!plan_json) return {scenario, plan_from_json_or_planner(scenario, nullptr)};
  const JsonValue plan = parse_json(*plan_json, "plan");
  return {scenario, plan_from_json_or_planner(scenario, &plan)};
}

/// Asked by the verifier before each cell, with the GIL released: takes it
/// back for a moment to let Python see a pending Ctrl-C (in this process
/// only; worker processes forked from it never touch the interpreter).
std::function<bool()> interrupt_check() {
  const pid_t self = ::getpid();
  return [self] {
    if (::getpid() != self) return false;
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  };
}

/// Runs `work` without the GIL; bad input becomes ValueError with the
/// command line's message, a Ctrl-C KeyboardInterrupt.
template <class Work>
std::string run(const Work& work) {
  try {
    py::gil_scoped_release released;
    return work();
  } catch (const InputError& e) {
    throw py::value_error(e.what());
  } catch (const Cancelled&) {
    throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals raised
  }
}

TemporalOptions temporal_options(const std::optional<std::string>& tol, std::size_t max_cells, std::size_t jobs) {
  TemporalOptions options;
  if (tol) options.tolerance_percent = parse_rational_text(*tol, "tol");
  if (options.tolerance_percent <= 0) throw InputError("tol", "must be > 0");
  options.max_cell_evaluations = max_cells;
  options.workers = jobs;
  options.stop_requested = interrupt_check();
  return options;
}

}  // namespace

}  // namespace clm::python

PYBIND11_MODULE(_clm, m) {
  using namespace clm;
  using namespace clm::python;
  using Overrides = std::map<std::string, std::string>;
  m.doc() = "clm: exact planner and verifier for mapping ahead of a moving vehicle (JSON text in, JSON text out)";
  m.def(
      "check_scenario",
      [](const std::string& scenario, const Overrides& overrides) {
        return run([&] {
          read_scenario(parse_json(scenario, "scenario"), overrides);
          return std::string("ok");
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{});
  m.def(
      "plan",
      [](const std::string& scenario, const Overrides& overrides, const std::optional<std::string>& plan) {
        return run([&] {
          Inputs in = read_inputs(scenario, overrides, plan);
          if (!plan) certify_uncertified_team(in.scenario, in.plan);  // every team plan clm makes leaves certified
          return team_plan_json(in.plan).dump();
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{}, py::arg("plan") = py::none());
  m.def(
      "verify",
      [](const std::string& scenario, const Overrides& overrides, const std::optional<std::string>& plan, bool spatial_only,
         const std::optional<std::string>& tol, std::size_t max_cells, std::size_t jobs) {
        return run([&] {
          const auto [sc, team] = read_inputs(scenario, overrides, plan);
          const VerifyReport report = verify(sc, team, {.spatial_only = spatial_only, .temporal = temporal_options(tol, max_cells, jobs)});
          return verify_report_json(sc, team, report).dump();
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{}, py::arg("plan") = py::none(), py::arg("spatial_only") = false,
      py::arg("tol") = py::none(), py::arg("max_cells") = 100000, py::arg("jobs") = 1);
  m.def(
      "min_speed",
      [](const std::string& scenario, const Overrides& overrides, const std::optional<std::string>& plan,
         const std::string& tol) {
        return run([&] {
          const auto [sc, team] = read_inputs(scenario, overrides, plan);
          const Rational tolerance = parse_rational_text(tol, "tol");
          if (tolerance <= 0) throw InputError("tol", "must be > 0");
          const Corridor corridor(sc.path, sc.w);
          const SpatialResult spatial = verify_spatial(corridor, team, sc.f);
          const auto stop = interrupt_check();
          const MinSpeedResult complete = min_speed(corridor, team, sc, spatial, SpeedCriterion::complete, tolerance, stop);
          const MinSpeedResult timely = min_speed(corridor, team, sc, spatial, SpeedCriterion::timely, tolerance, stop);
          return min_speed_report_json(sc, team, complete, timely, speed_lower_bound(corridor, sc)).dump();
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{}, py::arg("plan") = py::none(), py::arg("tol") = "1/100");
  m.def(
      "timeline",
      [](const std::string& scenario, const Overrides& overrides, const std::optional<std::string>& plan) {
        return run([&] {
          const auto [sc, team] = read_inputs(scenario, overrides, plan);
          try {
            return timeline_report_json(sc, failure_timeline(Corridor(sc.path, sc.w), team, sc)).dump();
          } catch (const UnrepresentableSwath& e) {
            throw InputError("plan", std::string("swath not exactly representable: ") + e.what());
          }
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{}, py::arg("plan") = py::none());
  m.def(
      "render",
      [](const std::string& scenario, const Overrides& overrides, const std::optional<std::string>& plan,
         const std::optional<std::string>& at) {
        return run([&] {
          const auto [sc, team] = read_inputs(scenario, overrides, plan);
          const Interval t_end = Interval(sc.f / sc.v_gv) + sc.path.length() / Interval(sc.v_gv);
          const Rational t = at ? parse_rational_text(*at, "at") : t_end.hi_rational();
          if (t < 0) throw InputError("at", "must be >= 0");
          return render_svg(sc, team, t);
        });
      },
      py::arg("scenario"), py::arg("overrides") = Overrides{}, py::arg("plan") = py::none(), py::arg("at") = py::none());
}
