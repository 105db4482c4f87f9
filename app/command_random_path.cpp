#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/number_text.h"
#include "app/io/path_writer.h"
#include "geometry/input_error.h"
#include "geometry/random_path.h"

namespace clm::app {

namespace {

std::uint64_t read_count(const std::optional<std::string>& text, const std::string& flag, std::uint64_t max) {
  if (!text) throw InputError(flag, "required");
  const Rational q = parse_rational_text(*text, flag);
  if (boost::multiprecision::denominator(q) != 1 || q < 0 || q > Rational(max)) {
    throw InputError(flag, "must be a whole number from 0 to " + std::to_string(max));
  }
  return boost::multiprecision::numerator(q).convert_to<std::uint64_t>();
}

}  // namespace

int run_random_path(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm random-path --seed S --pieces N --w W", args);
  cl.add_option("seed", "random seed (whole number)");
  cl.add_option("pieces", "number of pieces");
  cl.add_option("w", "corridor width: arcs get radius >= w/2");
  cl.parse(0, 0);
  const std::uint64_t seed = read_count(cl.option("seed"), "--seed", UINT64_MAX);
  const std::uint64_t pieces = read_count(cl.option("pieces"), "--pieces", 100000);
  if (pieces == 0) throw InputError("--pieces", "must be at least 1");
  if (!cl.option("w")) throw InputError("--w", "required");
  const Rational w = parse_rational_text(*cl.option("w"), "--w");
  if (w <= 0) throw InputError("--w", "must be > 0");
  out << path_json(random_path_in_p(seed, pieces, w)).dump(2) << "\n";
  return 0;
}

}  // namespace clm::app
