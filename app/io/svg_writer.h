#pragma once
/// \file SVG drawing of exact regions and plans, converted to doubles only
/// for drawing. Exact arcs become SVG arc commands, never polylines.

#include "geometry/region.h"

#include <string>
#include <vector>

namespace clm {

/// A number as SVG attribute text with `decimals` decimals.
std::string svg_number(double v, int decimals = 3);

/// A drawing in world coordinates (metres, y up); written as SVG with y down.
class SvgCanvas {
 public:
  /// Everything drawn must lie within [min_x, max_x] x [min_y, max_y]
  /// (a margin is added for the legend and scale bar).
  SvgCanvas(double min_x, double min_y, double max_x, double max_y);

  /// Starts a layer `<g id="...">`; layers are closed by the next one.
  void layer(const std::string& id);
  /// A region filled (even-odd rule over its loops) and/or outlined.
  void region(const Region& region, const std::string& fill, const std::string& stroke, double stroke_width);
  /// A straight segment or a circular arc, optionally with an arrowhead.
  void segment(double x0, double y0, double x1, double y1, const std::string& stroke, double width, bool arrow = false);
  void arc(double cx, double cy, double r, double x0, double y0, double x1, double y1, bool ccw, const std::string& stroke,
           double width, bool arrow = false);
  void circle(double x, double y, double r, const std::string& fill, const std::string& stroke);
  void polygon(const std::vector<std::pair<double, double>>& points, const std::string& fill);
  /// Text of `size` metres at (x, y).
  void text(double x, double y, const std::string& text, double size, const std::string& fill = "#000");
  /// A scale bar and a legend of (colour, label) rows in the margin.
  void scale_bar();
  void legend(const std::vector<std::pair<std::string, std::string>>& rows);

  std::string str() const;

 private:
  double sx(double x) const { return x; }
  double sy(double y) const { return -y; }

  double min_x_, min_y_, max_x_, max_y_, margin_;
  std::string body_;
  bool in_layer_ = false;
};

}  // namespace clm
