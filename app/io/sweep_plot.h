#pragma once
/// \file The sweep's pictures (the paper's Figure 6): coverage percent
/// against UAV speed, one line per scenario, and each scenario's least
/// complete speed against the bounds (w/f) v_gv and 2 (w/f) v_gv.

#include <nlohmann/json.hpp>

#include <string>

namespace clm {

/// SVG of the rows of `clm sweep --json` (fields scenario, v_uav, coverage_percent,
/// status, bound) and their least speeds.
std::string sweep_plot_svg(const nlohmann::json& rows, const nlohmann::json& least_speeds);

}  // namespace clm
