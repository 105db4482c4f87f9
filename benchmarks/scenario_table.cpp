// Scenario benchmark (issue 7): for each data/ scenario and random paths of
// 2, 5, 10 and 20 km, the time, peak memory and coverage of
//   clm     exact spatial + temporal verification (certified enclosure),
//   raster  the paper's method at 1 m and 0.25 m cells,
//   polygon Boost.Geometry in doubles, arcs linearised to 1 cm,
// and each one's time relative to clm, as one table; then clm again with
// its enclosure only as narrow as the 0.25 m raster is accurate (the
// raster's distance from the certified enclosure), timed against that
// raster, and the same for the polygon baseline: each pair at equal
// accuracy. Every measurement runs
// in its own child process so that its peak memory is its own.
//
//   bench_scenarios [--tol PP] [--jobs N] [--only NAME,...] [--km 2,5,10,20] [--clm-only 1]
//
// --jobs N gives clm N worker processes (TemporalOptions::workers); its
// memory is then reported as its own peak plus N times the largest worker's
// (an upper bound: the workers share their parent's pages until they write).

#include "app/io/number_text.h"
#include "app/io/scenario_reader.h"
#include "baselines/polygon_baseline.h"
#include "geometry/input_error.h"
#include "baselines/raster_baseline.h"
#include "geometry/random_path.h"
#include "planner/planner.h"
#include "proofs/temporal_verifier.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Measured {
  double seconds = 0;
  double peak_mib = 0;
  std::string coverage;  ///< as the approach reports it
  bool ok = false;
};

/// Runs `work` in a child; it returns its coverage text. Time is taken in
/// the child around `work` only, memory is the child's peak resident set,
/// plus `workers` times that of the largest process it forked.
Measured in_child(const std::function<std::string()>& work, std::size_t workers = 0) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const auto start = std::chrono::steady_clock::now();
    const std::string coverage = work();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rusage self{}, forked{};
    getrusage(RUSAGE_SELF, &self);
    getrusage(RUSAGE_CHILDREN, &forked);
    const double kib = static_cast<double>(self.ru_maxrss) + static_cast<double>(workers) * static_cast<double>(forked.ru_maxrss);
    const std::string message = std::to_string(seconds) + "\n" + std::to_string(kib) + "\n" + coverage;
    (void)!write(fds[1], message.data(), message.size());
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(fds[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  Measured m;
  const auto first = message.find('\n'), second = message.find('\n', first + 1);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || second == std::string::npos) return m;
  m.seconds = std::stod(message.substr(0, first));
  m.peak_mib = std::stod(message.substr(first + 1, second - first - 1)) / 1024.0;
  m.coverage = message.substr(second + 1);
  m.ok = true;
  return m;
}

std::string fixed(double x, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, x);
  return text;
}

std::string clm_coverage(const clm::Scenario& scenario, const clm::Plan& plan, const clm::Rational& tol, std::size_t workers) {
  const clm::Corridor corridor(scenario.path, scenario.w);
  const clm::SpatialResult spatial = clm::verify_spatial(corridor, plan, scenario.f);
  clm::TemporalOptions options;
  options.tolerance_percent = tol;
  options.workers = workers;
  const clm::TemporalResult r = clm::verify_temporal(corridor, plan, scenario, spatial, options);
  std::ostringstream text;
  text << "[" << r.coverage_percent.lo_decimal(7) << ", " << r.coverage_percent.hi_decimal(7) << "]";
  if (!r.reason.empty()) text << " (budget)";
  return text.str();
}

/// A baseline's error in percentage points: how far its coverage is from
/// the middle of clm's enclosure "[lo, hi]" (0 when either failed).
double baseline_error(const Measured& exact, const Measured& baseline) {
  double lo = 0, hi = 0, value = 0;
  if (!exact.ok || !baseline.ok || std::sscanf(exact.coverage.c_str(), "[%lf, %lf]", &lo, &hi) != 2 ||
      std::sscanf(baseline.coverage.c_str(), "%lf", &value) != 1) {
    return 0;
  }
  return std::abs(value - (lo + hi) / 2);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  clm::Rational tol(1, 1000);
  std::vector<std::string> only;
  std::vector<std::string> kms = {"2", "5", "10", "20"};
  bool clm_only = false;
  std::size_t workers = 1;
  try {
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i], value = argv[i + 1];
      if (flag == "--tol") tol = clm::parse_rational_text(value, "--tol");
      else if (flag == "--only") only = split_list(value);
      else if (flag == "--km") kms = split_list(value);
      else if (flag == "--clm-only") clm_only = value == "1";
      else if (flag == "--jobs") workers = clm::parse_whole_number(value, "--jobs", 1, 64);
      else throw clm::InputError(flag, "unknown option");
    }
  } catch (const clm::InputError& e) {
    std::cerr << "bench_scenarios: " << e.what() << "\n";
    return 2;
  }
  std::vector<clm::Scenario> scenarios;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(CLM_DATA_DIR)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  const auto wanted = [&](const std::string& name) { return only.empty() || std::find(only.begin(), only.end(), name) != only.end(); };
  for (const auto& file : files) {
    if (wanted(file.stem().string())) scenarios.push_back(clm::read_scenario_file(file, {}));
  }
  for (const auto& km : kms) {
    if (km.empty() || !wanted("random" + km + "km")) continue;
    scenarios.push_back({"random" + km + "km", clm::random_path_in_p_of_length(2019, clm::Rational(km) * 1000, 400), 400, 100, 5, 25, 0,
                         std::nullopt, "clm", clm::Side::right});
  }

  std::cout << "| scenario | traversals | clm s | clm MiB | clm coverage % (certified) | s per traversal"
               " | raster 1 m s | MiB | coverage % | x clm | raster 0.25 m s | MiB | coverage % | x clm"
               " | polygon s | MiB | coverage % | x clm | raster 0.25 m error pp | clm s at that tol | x raster 0.25 m"
               " | polygon error pp | clm s at that tol | x polygon |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|" << std::endl;  // flushed before any fork
  for (const auto& scenario : scenarios) {
    const clm::Plan plan = clm::make_planner(scenario.planner)->plan(scenario);
    const Measured exact = in_child([&] { return clm_coverage(scenario, plan, tol, workers); }, workers > 1 ? workers : 0);
    const clm::baseline::FloatScene scene(scenario, plan);
    Measured coarse, fine, polygon;
    if (!clm_only) {
      coarse = in_child([&] { return fixed(clm::baseline::raster_coverage(scene, 1.0).coverage_percent, 4); });
      fine = in_child([&] { return fixed(clm::baseline::raster_coverage(scene, 0.25).coverage_percent, 4); });
      polygon = in_child([&] { return fixed(clm::baseline::polygon_coverage(scene).coverage_percent, 4); });
    }
    const auto row = [&](const Measured& m, bool ratio) {
      std::ostringstream cells;
      if (clm_only && &m != &exact) {
        cells << "- | - | -" << (ratio ? " | -" : "");
      } else if (!m.ok) {
        cells << "failed | | " << (ratio ? " | -" : "");
      } else {
        cells << fixed(m.seconds, 2) << " | " << fixed(m.peak_mib, 0) << " | " << m.coverage;
        if (ratio) cells << " | " << (exact.ok ? fixed(m.seconds / exact.seconds, 2) : std::string("-"));
      }
      return cells.str();
    };
    // clm at a baseline's accuracy: an enclosure as wide as the baseline's
    // error (never narrower than asked), and the baseline's time over it.
    const auto at_accuracy_of = [&](const Measured& baseline) -> std::string {
      const double error = baseline_error(exact, baseline);
      if (!(error > 0)) return "- | - | -";
      const clm::Rational eq_tol = std::max(tol, clm::Rational(error));
      const Measured eq = in_child([&] { return clm_coverage(scenario, plan, eq_tol, workers); }, workers > 1 ? workers : 0);
      return fixed(error, 4) + " | " + (eq.ok ? fixed(eq.seconds, 2) : std::string("failed")) + " | " +
             (eq.ok && eq.seconds > 0 ? fixed(baseline.seconds / eq.seconds, 2) : std::string("-"));
    };
    const std::string equal_to_raster = at_accuracy_of(fine), equal_to_polygon = at_accuracy_of(polygon);
    const std::size_t traversals = plan.traversals.size();
    std::cout << "| " << scenario.name << " | " << traversals << " | " << row(exact, false) << " | "
              << (exact.ok && traversals ? fixed(exact.seconds / traversals, 3) : std::string("-")) << " | " << row(coarse, true)
              << " | " << row(fine, true) << " | " << row(polygon, true) << " | " << equal_to_raster << " | "
              << equal_to_polygon << " |" << std::endl;
  }
  return 0;
}
