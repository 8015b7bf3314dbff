// Line plots as standalone SVG text (no plotting library): the rate-distortion charts of iwavelet_compare.
#ifndef DRACO_IWAVELET_TOOLS_COMPARE_SVG_PLOT_H_
#define DRACO_IWAVELET_TOOLS_COMPARE_SVG_PLOT_H_

#include <string>
#include <vector>

namespace draco_iwavelet {

struct PlotPoint {
  double x = 0, y = 0;
  std::string label;  // drawn beside the point when not empty (e.g. "qp 8", "L3")
};

enum class PlotMarker { kCircle, kDiamond };

struct PlotSeries {
  std::string name;               // in the legend
  std::string color;              // any SVG colour, e.g. "#1f77b4"
  std::vector<PlotPoint> points;  // joined in this order
  // At each point and in the legend.
  PlotMarker marker = PlotMarker::kCircle;
};

struct PlotOptions {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;  // logarithmic axes need positive values (others are left out)
  int width = 720, height = 460;      // pixels
};

// The chart as an SVG document. Axes span all points of all series, with "nice" ticks (1-2-5 steps,
// or powers of ten on a logarithmic axis). Text is XML-escaped. Series without points are only listed.
std::string RenderSvgPlot(const PlotOptions &options, const std::vector<PlotSeries> &series);

// Text with &, <, >, " and ' escaped, for SVG and HTML.
std::string XmlEscape(const std::string &text);

}  // namespace draco_iwavelet

#endif  // DRACO_IWAVELET_TOOLS_COMPARE_SVG_PLOT_H_
