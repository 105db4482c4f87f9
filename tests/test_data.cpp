#include "test_data.h"

#include "app/io/scenario_reader.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace clm::test {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("clm_tests_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

std::vector<std::filesystem::path> scenario_files() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(CLM_DATA_DIR)) {
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Scenario load_scenario(const std::filesystem::path& file) { return read_scenario_file(file, {}); }

std::filesystem::path write_temp_file(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p;
}

RunResult run_clm(const std::vector<std::string>& args) {
  static int counter = 0;
  const auto out_file = temp_dir() / ("out_" + std::to_string(counter) + ".txt");
  const auto err_file = temp_dir() / ("err_" + std::to_string(counter++) + ".txt");
  std::string command = quoted(CLM_EXECUTABLE);
  for (const auto& a : args) command += " " + quoted(a);
  command += " >" + quoted(out_file.string()) + " 2>" + quoted(err_file.string()) + " </dev/null";
  const int raw = std::system(command.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

}  // namespace clm::test
