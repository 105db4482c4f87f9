#include "app/command_line.h"
#include "app/commands.h"
#include "app/io/number_text.h"
#include "app/io/plan_io.h"
#include "app/io/render.h"
#include "geometry/rotation.h"
#include "geometry/input_error.h"

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace clm::app {

namespace {

/// Converts an SVG file to PNG with rsvg-convert (Debian: librsvg2-bin).
void convert_to_png(const std::string& svg_file, const std::string& png_file) {
  if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0) {
    throw InputError("--png", "needs rsvg-convert (install the Debian package librsvg2-bin)");
  }
  const std::string command = "rsvg-convert -o '" + png_file + ".tmp' '" + svg_file + "' && mv '" + png_file + ".tmp' '" + png_file + "'";
  if (std::system(command.c_str()) != 0) throw InputError(png_file, "rsvg-convert failed");
}

}  // namespace

int run_render(const std::vector<std::string>& args, std::ostream& out) {
  CommandLine cl("clm render SCENARIO [--plan FILE] [--at T] -o out.svg|out.png [--png]", args);
  cl.add_option("output,o", "the picture to write (.svg, or .png with rsvg-convert)");
  cl.add_option("at", "time T in seconds (default: the end, t_end)");
  cl.add_flag("png", "write PNG (also chosen by an .png output name)");
  add_scenario_inputs(cl, "draw this plan file instead of the scenario's planner's plan", /*json=*/false);
  cl.parse(1);
  const auto output = cl.option("output");
  if (!output) throw InputError("-o", "required: where to write the picture");
  const auto [scenario, plan] = read_scenario_inputs(cl);
  const Rational t0 = scenario.f / scenario.v_gv;
  const Interval t_end = Interval(t0) + scenario.path.length() / Interval(scenario.v_gv);
  Rational t = simplest_rational_between(t_end.hi_rational(), t_end.hi_rational() + Rational(1, 1000000));  // just after t_end
  if (const auto at = cl.option("at")) {
    t = parse_rational_text(*at, "--at");
    if (t < 0) throw InputError("--at", "must be >= 0");
  }
  const bool png = cl.flag("png") || std::filesystem::path(*output).extension() == ".png";
  const std::string svg_file = png ? *output + ".svg.tmp" : *output;
  write_file_atomically(svg_file, render_svg(scenario, plan, t));
  if (png) {
    convert_to_png(svg_file, *output);
    std::filesystem::remove(svg_file);
  }
  out << "wrote " << *output << " (t = " << to_exact_string(t) << " s)\n";
  return 0;
}

}  // namespace clm::app
