#include "app/io/timeline_plot.h"

#include "app/io/svg_writer.h"
#include "geometry/tolerances.h"

#include <algorithm>
#include <cmath>

namespace clm {

namespace {

std::string num(double v) { return svg_number(v, 2); }

/// A round step for about `ticks` ticks over `span`.
double tick_step(double span, int ticks) {
  const double raw = span / ticks, power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * power) return m * power;
  }
  return 10 * power;
}

}  // namespace

std::string timeline_plot_svg(const std::vector<TimelineEvent>& events, const std::string& title) {
  double t_max = 1, a_max = 1;
  for (const auto& e : events) {
    t_max = std::max(t_max, e.time.approx());
    a_max = std::max(a_max, e.failure.total.hi_rational().convert_to<double>());
  }
  const double W = 820, H = 420, left = 80, top = 40, pw = 700, ph = 300;
  const auto X = [&](double t) { return left + t / t_max * pw; };
  const auto Y = [&](double a) { return top + ph - a / a_max * ph; };
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " +
                  num(W) + " " + num(H) + "\" width=\"" + num(W) + "\" height=\"" + num(H) + "\" font-family=\"sans-serif\">\n";
  s += "<rect x=\"0\" y=\"0\" width=\"" + num(W) + "\" height=\"" + num(H) + "\" fill=\"#fff\"/>\n<g id=\"axes\">\n";
  s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
       "\" fill=\"none\" stroke=\"#000\"/>\n";
  const double a_step = tick_step(a_max, 5), t_step = tick_step(t_max, 8);
  for (double a = 0; a <= a_max * (1 + tolerance::kPlotTickSlack); a += a_step) {
    s += "<text x=\"" + num(left - 6) + "\" y=\"" + num(Y(a) + 4) + "\" font-size=\"11\" text-anchor=\"end\">" +
         svg_number(a, 0) + "</text>\n";
  }
  for (double t = 0; t <= t_max * (1 + tolerance::kPlotTickSlack); t += t_step) {
    s += "<text x=\"" + num(X(t)) + "\" y=\"" + num(top + ph + 16) + "\" font-size=\"11\" text-anchor=\"middle\">" +
         svg_number(t, 0) + "</text>\n";
  }
  s += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(top + ph + 36) +
       "\" font-size=\"13\" text-anchor=\"middle\">time t (s)</text>\n";
  s += "<text x=\"18\" y=\"" + num(top + ph / 2) + "\" font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 18 " +
       num(top + ph / 2) + ")\">expired, unmapped area (m^2)</text>\n";
  s += "<text x=\"" + num(left) + "\" y=\"22\" font-size=\"14\">" + title + "</text>\n</g>\n";
  // The band: upper ends forward, lower ends back.
  std::string band, line, never;
  for (const auto& e : events) {
    band += (band.empty() ? "M " : " L ") + num(X(e.time.approx())) + " " + num(Y(e.failure.total.hi_rational().convert_to<double>()));
    line += (line.empty() ? "M " : " L ") + num(X(e.time.approx())) + " " + num(Y(e.failure.total.approx()));
    never += (never.empty() ? "M " : " L ") + num(X(e.time.approx())) + " " + num(Y(e.failure.never.approx()));
  }
  for (auto it = events.rbegin(); it != events.rend(); ++it) {
    band += " L " + num(X(it->time.approx())) + " " + num(Y(it->failure.total.lo_rational().convert_to<double>()));
  }
  s += "<g id=\"curve\">\n<path d=\"" + band + " Z\" fill=\"#9ecae1\" stroke=\"none\"/>\n";
  s += "<path d=\"" + line + "\" fill=\"none\" stroke=\"#08306b\" stroke-width=\"1.5\"/>\n";
  for (const auto& e : events) {
    s += "<circle cx=\"" + num(X(e.time.approx())) + "\" cy=\"" + num(Y(e.failure.total.approx())) + "\" r=\"2\" fill=\"#08306b\"/>\n";
  }
  s += "<path d=\"" + never + "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
  s += "<text x=\"" + num(left + 10) + "\" y=\"" + num(top + 16) +
       "\" font-size=\"12\" fill=\"#08306b\">A(s_dl(t)) \\ M(t) at the event times (dots; band: enclosure), joined by lines</text>\n";
  s += "<text x=\"" + num(left + 10) + "\" y=\"" + num(top + 32) +
       "\" font-size=\"12\" fill=\"#d62728\">never mapped part (dashed)</text>\n</g>\n</svg>\n";
  return s;
}

}  // namespace clm
