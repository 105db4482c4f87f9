/// \file The `clm` program: dispatch to a subcommand, and turn bad input into
/// one stderr line and exit status 2.

#include "app/command_line.h"
#include "app/commands.h"
#include "geometry/input_error.h"

#include <boost/program_options/errors.hpp>

#include <iostream>
#include <map>
#include <sstream>

namespace {

constexpr const char* kHint = "usage: clm <command> [arguments] (clm --help lists the commands)\n";

constexpr const char* kUsage =
    "usage: clm <command> [arguments] (clm <command> --help: its options)\n"
    "commands:\n"
    "  lemma PATH [--w W] [--json]\n"
    "      area lemma check of a path (or scenario) file\n"
    "  plan SCENARIO [--plan FILE] [-o plan.json] [--jobs N] [--json]\n"
    "      plan (default: Conformal Lawn Mower) and its length bounds\n"
    "  verify SCENARIO [--plan plan.json | [--mission FILE]...] [--spatial-only] [--tol PP] [--max-cells N] [--jobs N] [--json]\n"
    "      exact spatial and temporal verification of a plan or mission\n"
    "  min-speed SCENARIO [--plan FILE] [--tol 0.01] [--json]\n"
    "      least UAV speed for complete / timely coverage\n"
    "  sweep SCENARIO... --speeds FROM:TO:STEP [--jobs N] [--shard i/n] [--tol PP] [--json] [--plot out.svg]\n"
    "      the paper's Tables I and II\n"
    "  sweep-merge SHARD.json... [--json] [--plot out.svg]\n"
    "      merge sweep shards\n"
    "  render SCENARIO [--plan FILE] [--at T] -o out.svg|out.png [--png]\n"
    "      picture of a plan and its coverage\n"
    "  min-uavs SCENARIO [--v-uav V] [--max 16] [--planner P] [--jobs N] [--tol PP] [-o plan.json] [--json]\n"
    "      least team certified complete at v_uav\n"
    "  timeline SCENARIO [--plan FILE] [--json] [--plot out.svg]\n"
    "      failure area at every event time\n"
    "  random-path --seed S --pieces N --w W\n"
    "      a seeded random path in P, as a path file\n"
    "  import-route FILE --w W --f F --v-gv V [--v-uav V] [--tol 2] [--name N] [--planner P] [--horizon H] [--json] -o scenario.json\n"
    "      a GPX/GeoJSON/KML route as a scenario\n"
    "  export SCENARIO [--plan FILE] --format qgc|wpl|geojson [--alt 120] [--sagitta 0.5] [--at T] [--json] -o FILE\n"
    "      a mission (QGroundControl plan, waypoint list) or GeoJSON\n"
    "scenario fields as flags (plan, verify, min-speed, sweep but --v-uav, render, min-uavs, timeline, export):\n"
    "  --name --w --f --v-gv --v-uav --d-map --horizon --planner --start-side --uavs\n"
    "limits (every command; a request beyond one exits 2 naming it):\n";

std::string full_usage() {
  std::string out = kUsage;
  for (const auto& [flag, help] : clm::app::limit_flags()) {
    out += "  --" + flag + " N" + std::string(flag.size() < 20 ? 20 - flag.size() : 1, ' ') + help + "\n";
  }
  out += "exit status: 0 done, 2 bad input or a limit (one line on stderr), 1 internal error\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kHint;
    return 2;
  }
  if (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << full_usage();
    return 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  // The report is built in memory and printed only when the command has
  // succeeded, so bad input never leaves half a report on stdout.
  std::ostringstream out;
  try {
    using Command = int (*)(const std::vector<std::string>&, std::ostream&);
    static const std::map<std::string, Command> commands = {
        {"lemma", clm::app::run_lemma},       {"plan", clm::app::run_plan},
        {"verify", clm::app::run_verify},     {"min-speed", clm::app::run_min_speed},
        {"sweep", clm::app::run_sweep},       {"sweep-merge", clm::app::run_sweep_merge},
        {"render", clm::app::run_render},     {"random-path", clm::app::run_random_path},
        {"timeline", clm::app::run_timeline},  {"min-uavs", clm::app::run_min_uavs},
        {"import-route", clm::app::run_import_route}, {"export", clm::app::run_export}};
    const auto it = commands.find(command);
    if (it == commands.end()) throw clm::InputError("command", "unknown command " + clm::quoted_input(command) + " (try clm --help)");
    const int status = it->second(args, out);
    std::cout << out.str();
    return status;
  } catch (const clm::app::HelpRequested& help) {
    std::cout << help.text();
    return 0;
  } catch (const clm::InputError& e) {
    std::cerr << "clm: error: " << e.what() << "\n";
    return 2;
  } catch (const boost::program_options::error& e) {
    std::cerr << "clm: error: command line: " << clm::printable_text(e.what(), 300) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "clm: internal error: " << clm::printable_text(e.what(), 600) << "\n";
    return 1;
  }
}
