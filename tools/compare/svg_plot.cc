#include "tools/compare/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace draco_iwavelet {
namespace {

std::string Format(const char *format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// A tick value as short text: 0.001, 25, 1.5e+06.
std::string TickText(double v) {
  if (v == 0) return "0";
  const double a = std::fabs(v);
  if (a >= 1e5 || a < 1e-3) return Format("%.0e", v);
  return Format("%g", v);
}

struct Axis {
  bool log = false;
  double lo = 0, hi = 1;      // in axis units (log10 of the value on a logarithmic axis)
  std::vector<double> ticks;  // values

  double Unit(double value) const { return log ? std::log10(value) : value; }
};

Axis MakeAxis(bool log, double lo, double hi) {
  Axis axis;
  axis.log = log;
  if (log) {
    axis.lo = std::floor(std::log10(lo));
    axis.hi = std::ceil(std::log10(hi));
    if (axis.hi <= axis.lo) axis.hi = axis.lo + 1;
    const int decades = static_cast<int>(axis.hi - axis.lo);
    const int step = std::max(1, decades / 8);
    for (int e = static_cast<int>(axis.lo); e <= static_cast<int>(axis.hi); e += step) {
      axis.ticks.push_back(std::pow(10.0, e));
    }
    return axis;
  }
  if (hi <= lo) {
    hi = lo + (lo == 0 ? 1 : std::fabs(lo) * 0.1);
  }
  const double raw = (hi - lo) / 6;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  }
  axis.lo = std::floor(lo / step) * step;
  axis.hi = std::ceil(hi / step) * step;
  for (double t = axis.lo; t <= axis.hi + step * 1e-9; t += step)
    axis.ticks.push_back(std::fabs(t) < step * 1e-9 ? 0 : t);
  return axis;
}

// The marker of a series at (x, y) in pixels, with a tooltip when `title` is not empty.
std::string Marker(PlotMarker marker, double x, double y, const std::string &color, const std::string &title) {
  const std::string inner = title.empty() ? "" : "<title>" + XmlEscape(title) + "</title>";
  const std::string end = inner.empty() ? "/>\n" : ">" + inner;
  if (marker == PlotMarker::kDiamond) {
    const double r = 5;
    return "<polygon points=\"" + Format("%.1f", x) + "," + Format("%.1f", y - r) + " " + Format("%.1f", x + r) + "," +
           Format("%.1f", y) + " " + Format("%.1f", x) + "," + Format("%.1f", y + r) + " " + Format("%.1f", x - r) +
           "," + Format("%.1f", y) + "\" fill=\"" + XmlEscape(color) + "\" stroke=\"black\" stroke-width=\"0.8\"" +
           end + (inner.empty() ? "" : "</polygon>\n");
  }
  return "<circle cx=\"" + Format("%.1f", x) + "\" cy=\"" + Format("%.1f", y) + "\" r=\"3.5\" fill=\"" +
         XmlEscape(color) + "\"" + end + (inner.empty() ? "" : "</circle>\n");
}

}  // namespace

std::string XmlEscape(const std::string &text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string RenderSvgPlot(const PlotOptions &options, const std::vector<PlotSeries> &series) {
  const auto usable = [&](const PlotPoint &p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && (!options.log_x || p.x > 0) && (!options.log_y || p.y > 0);
  };
  double x_lo = std::numeric_limits<double>::max(), x_hi = std::numeric_limits<double>::lowest();
  double y_lo = x_lo, y_hi = x_hi;
  for (const PlotSeries &s : series) {
    for (const PlotPoint &p : s.points) {
      if (!usable(p)) continue;
      x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
      y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
    }
  }
  if (x_lo > x_hi) x_lo = y_lo = 1, x_hi = y_hi = 10;  // nothing to draw: an empty frame
  const Axis ax = MakeAxis(options.log_x, x_lo, x_hi), ay = MakeAxis(options.log_y, y_lo, y_hi);

  const double left = 80, right = 20, top = 40, bottom = 56;
  const double w = options.width - left - right, h = options.height - top - bottom;
  const auto px = [&](double x) { return left + (ax.Unit(x) - ax.lo) / (ax.hi - ax.lo) * w; };
  const auto py = [&](double y) { return top + h - (ay.Unit(y) - ay.lo) / (ay.hi - ay.lo) * h; };

  std::string svg;
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(options.width) + "\" height=\"" +
         std::to_string(options.height) + "\" viewBox=\"0 0 " + std::to_string(options.width) + " " +
         std::to_string(options.height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + Format("%.1f", left + w / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" +
         XmlEscape(options.title) + "</text>\n";
  // Grid and ticks.
  for (const double t : ax.ticks) {
    const double x = px(t);
    svg += "<line x1=\"" + Format("%.1f", x) + "\" y1=\"" + Format("%.1f", top) + "\" x2=\"" + Format("%.1f", x) +
           "\" y2=\"" + Format("%.1f", top + h) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + Format("%.1f", x) + "\" y=\"" + Format("%.1f", top + h + 16) + "\" text-anchor=\"middle\">" +
           TickText(t) + "</text>\n";
  }
  for (const double t : ay.ticks) {
    const double y = py(t);
    svg += "<line x1=\"" + Format("%.1f", left) + "\" y1=\"" + Format("%.1f", y) + "\" x2=\"" +
           Format("%.1f", left + w) + "\" y2=\"" + Format("%.1f", y) + "\" stroke=\"#ddd\"/>\n";
    svg += "<text x=\"" + Format("%.1f", left - 6) + "\" y=\"" + Format("%.1f", y + 4) + "\" text-anchor=\"end\">" +
           TickText(t) + "</text>\n";
  }
  svg += "<rect x=\"" + Format("%.1f", left) + "\" y=\"" + Format("%.1f", top) + "\" width=\"" + Format("%.1f", w) +
         "\" height=\"" + Format("%.1f", h) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg += "<text x=\"" + Format("%.1f", left + w / 2) + "\" y=\"" + std::to_string(options.height - 12) +
         "\" text-anchor=\"middle\">" + XmlEscape(options.x_label) + "</text>\n";
  svg += "<text transform=\"translate(16 " + Format("%.1f", top + h / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
         XmlEscape(options.y_label) + "</text>\n";
  // Series, then the legend in the top right corner.
  for (const PlotSeries &s : series) {
    std::string path;
    for (const PlotPoint &p : s.points) {
      if (!usable(p)) continue;
      path += (path.empty() ? "" : " ") + Format("%.1f", px(p.x)) + "," + Format("%.1f", py(p.y));
    }
    if (!path.empty()) {
      svg += "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" + XmlEscape(s.color) + "\" points=\"" + path +
             "\"/>\n";
    }
    for (const PlotPoint &p : s.points) {
      if (!usable(p)) continue;
      svg += Marker(s.marker, px(p.x), py(p.y), s.color,
                    s.name + (p.label.empty() ? "" : " " + p.label) + ": " + TickText(p.x) + ", " + TickText(p.y));
      if (!p.label.empty()) {
        svg += "<text x=\"" + Format("%.1f", px(p.x) + 5) + "\" y=\"" + Format("%.1f", py(p.y) - 5) +
               "\" font-size=\"10\" fill=\"" + XmlEscape(s.color) + "\">" + XmlEscape(p.label) + "</text>\n";
      }
    }
  }
  for (size_t i = 0; i < series.size(); ++i) {
    const double y = top + 16 + 18 * static_cast<double>(i);
    const double x = left + w - 190;
    svg += "<line x1=\"" + Format("%.1f", x) + "\" y1=\"" + Format("%.1f", y - 4) + "\" x2=\"" +
           Format("%.1f", x + 24) + "\" y2=\"" + Format("%.1f", y - 4) + "\" stroke-width=\"2\" stroke=\"" +
           XmlEscape(series[i].color) + "\"/>\n";
    svg += Marker(series[i].marker, x + 12, y - 4, series[i].color, "");
    svg += "<text x=\"" + Format("%.1f", x + 30) + "\" y=\"" + Format("%.1f", y) + "\">" + XmlEscape(series[i].name) +
           "</text>\n";
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace draco_iwavelet
