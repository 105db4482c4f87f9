#include "app/io/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace clm {

std::string svg_number(double v, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

namespace {

std::string num(double v) { return svg_number(v, 3); }

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

/// SVG arc flags for an arc from p0 to p1 about c, counter-clockwise in world
/// coordinates (y up) when ccw: y is flipped in SVG, so the sweep flips too.
std::string arc_command(double r, double cx, double cy, double x0, double y0, double x1, double y1, bool ccw) {
  double a0 = std::atan2(y0 - cy, x0 - cx), a1 = std::atan2(y1 - cy, x1 - cx);
  double sweep = ccw ? a1 - a0 : a0 - a1;
  while (sweep < 0) sweep += 2 * M_PI;
  const int large = sweep > M_PI ? 1 : 0;
  const int flag = ccw ? 0 : 1;  // world ccw is SVG clockwise (sweep-flag 0)
  return "A " + num(r) + " " + num(r) + " 0 " + std::to_string(large) + " " + std::to_string(flag) + " " + num(x1) + " " +
         num(-y1);
}

}  // namespace

SvgCanvas::SvgCanvas(double min_x, double min_y, double max_x, double max_y)
    : min_x_(min_x), min_y_(min_y), max_x_(max_x), max_y_(max_y) {
  margin_ = 0.06 * std::max(max_x - min_x, max_y - min_y) + 1;
}

void SvgCanvas::layer(const std::string& id) {
  if (in_layer_) body_ += "</g>\n";
  body_ += "<g id=\"" + escape(id) + "\">\n";
  in_layer_ = true;
}

void SvgCanvas::region(const Region& region, const std::string& fill, const std::string& stroke, double stroke_width) {
  std::string d;
  for (const auto& loop : region.drawing_loops()) {
    if (loop.empty()) continue;
    d += "M " + num(loop.front().x0) + " " + num(-loop.front().y0) + " ";
    for (const auto& e : loop) {
      d += e.is_arc ? arc_command(e.r, e.cx, e.cy, e.x0, e.y0, e.x1, e.y1, e.ccw) + " "
                    : "L " + num(e.x1) + " " + num(-e.y1) + " ";
    }
    d += "Z ";
  }
  if (d.empty()) return;
  body_ += "<path d=\"" + d + "\" fill=\"" + fill + "\" fill-rule=\"evenodd\" stroke=\"" + stroke + "\" stroke-width=\"" +
           num(stroke_width) + "\"/>\n";
}

void SvgCanvas::segment(double x0, double y0, double x1, double y1, const std::string& stroke, double width, bool arrow) {
  body_ += "<path d=\"M " + num(x0) + " " + num(-y0) + " L " + num(x1) + " " + num(-y1) + "\" fill=\"none\" stroke=\"" +
           stroke + "\" stroke-width=\"" + num(width) + "\"" + (arrow ? " marker-end=\"url(#arrow)\"" : "") + "/>\n";
}

void SvgCanvas::arc(double cx, double cy, double r, double x0, double y0, double x1, double y1, bool ccw,
                    const std::string& stroke, double width, bool arrow) {
  body_ += "<path d=\"M " + num(x0) + " " + num(-y0) + " " + arc_command(r, cx, cy, x0, y0, x1, y1, ccw) +
           "\" fill=\"none\" stroke=\"" + stroke + "\" stroke-width=\"" + num(width) + "\"" +
           (arrow ? " marker-end=\"url(#arrow)\"" : "") + "/>\n";
}

void SvgCanvas::circle(double x, double y, double r, const std::string& fill, const std::string& stroke) {
  body_ += "<circle cx=\"" + num(x) + "\" cy=\"" + num(-y) + "\" r=\"" + num(r) + "\" fill=\"" + fill + "\" stroke=\"" +
           stroke + "\"/>\n";
}

void SvgCanvas::polygon(const std::vector<std::pair<double, double>>& points, const std::string& fill) {
  std::string p;
  for (const auto& [x, y] : points) p += num(x) + "," + num(-y) + " ";
  body_ += "<polygon points=\"" + p + "\" fill=\"" + fill + "\"/>\n";
}

void SvgCanvas::text(double x, double y, const std::string& t, double size, const std::string& fill) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(-y) + "\" font-size=\"" + num(size) +
           "\" font-family=\"sans-serif\" fill=\"" + fill + "\">" + escape(t) + "</text>\n";
}

void SvgCanvas::scale_bar() {
  // A round length near a fifth of the width.
  const double span = max_x_ - min_x_;
  double bar = std::pow(10, std::floor(std::log10(span / 5)));
  if (bar * 5 < span / 5) bar *= 5;
  else if (bar * 2 < span / 5) bar *= 2;
  const double x = min_x_, y = min_y_ - margin_ * 0.5;
  layer("scale");
  segment(x, y, x + bar, y, "#000", margin_ * 0.06);
  text(x, y - margin_ * 0.3, num(bar).substr(0, num(bar).find('.')) + " m", margin_ * 0.25);
}

void SvgCanvas::legend(const std::vector<std::pair<std::string, std::string>>& rows) {
  layer("legend");
  const double size = margin_ * 0.25, x = max_x_ - 9 * margin_, y0 = min_y_ - margin_ * 0.3;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double col = x + static_cast<double>(i % 3) * 3 * margin_;
    const double row = y0 - static_cast<double>(i / 3) * size * 1.5;
    polygon({{col, row}, {col + size, row}, {col + size, row + size}, {col, row + size}}, rows[i].first);
    text(col + size * 1.4, row, rows[i].second, size);
  }
}

std::string SvgCanvas::str() const {
  const double x = min_x_ - margin_, y = -(max_y_ + margin_);
  const double width = max_x_ - min_x_ + 2 * margin_, height = max_y_ - min_y_ + 3 * margin_;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + num(x) + " " + num(y) + " " + num(width) + " " +
         num(height) + "\" width=\"1200\" height=\"" + num(1200 * height / width) + "\">\n";
  out += "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"5\" markerHeight=\"5\" "
         "orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#222\"/></marker></defs>\n";
  out += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" fill=\"#fff\"/>\n";
  out += body_;
  if (in_layer_) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

}  // namespace clm
