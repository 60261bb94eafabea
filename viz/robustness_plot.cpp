#include "viz/robustness_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "viz/plot_ticks.h"
#include "viz/svg_text.h"

namespace swarmbt::viz {

namespace {

/// One colour per tree (Tableau 10, as the fitness plot), repeating after ten trees.
constexpr std::array<std::string_view, 10> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                       "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr double kLeftPx = 70, kTopPx = 64, kPanelWidthPx = 360, kPanelHeightPx = 250, kPanelGapPx = 100,
                 kRightPx = 30, kLegendRowPx = 20;

std::string px(double v) { return formatNumber(v, 2); }

/// One panel: its place, ranges and tick spacings.
struct Panel {
  std::string id, title, y_label;
  double left = 0;
  double x_max = 1, x_step = 0.2, y_max = 1, y_step = 0.2;

  double xPx(double v) const { return left + v / x_max * kPanelWidthPx; }
  double yPx(double v) const { return kTopPx + (y_max - v) / y_max * kPanelHeightPx; }
};

std::string line(double x1, double y1, double x2, double y2, std::string_view stroke) {
  return "<line x1=\"" + px(x1) + "\" y1=\"" + px(y1) + "\" x2=\"" + px(x2) + "\" y2=\"" + px(y2) + "\" stroke=\"" +
         std::string(stroke) + "\"/>";
}

std::string panelSvg(const Panel& p, const RobustnessPlot& plot, bool delivered) {
  const double right = p.left + kPanelWidthPx, bottom = kTopPx + kPanelHeightPx;
  std::string out = "<g id=\"" + p.id + "\">\n";
  out += "<text x=\"" + px(p.left + kPanelWidthPx / 2) + "\" y=\"" + px(kTopPx - 12) +
         "\" font-size=\"14\" text-anchor=\"middle\">" + xmlEscape(p.title) + "</text>\n";
  out += "<rect class=\"plot-area\" x=\"" + px(p.left) + "\" y=\"" + px(kTopPx) + "\" width=\"" + px(kPanelWidthPx) +
         "\" height=\"" + px(kPanelHeightPx) + "\" fill=\"#ffffff\" stroke=\"#333333\" data-xmin=\"0\" data-xmax=\"" +
         formatNumber(p.x_max, 6) + "\" data-ymin=\"0\" data-ymax=\"" + formatNumber(p.y_max, 6) + "\"/>\n";

  // Ticks, labels and faint grid lines.
  out += "<g class=\"x-ticks\" font-size=\"12\" text-anchor=\"middle\">\n";
  const int x_decimals = decimalsFor(p.x_step);
  const int x_ticks = static_cast<int>(std::llround(p.x_max / p.x_step));
  for (int i = 0; i <= x_ticks; ++i) {
    const double v = i * p.x_step, x = p.xPx(v);
    out += line(x, kTopPx, x, bottom, "#eeeeee") + line(x, bottom, x, bottom + 5, "#333333") + "<text x=\"" + px(x) +
           "\" y=\"" + px(bottom + 19) + "\">" + formatNumber(v, x_decimals) + "</text>\n";
  }
  out += "</g>\n<g class=\"y-ticks\" font-size=\"12\" text-anchor=\"end\">\n";
  const int y_decimals = decimalsFor(p.y_step);
  for (int i = 0;; ++i) {
    const double v = i * p.y_step;
    if (v > p.y_max + 1e-9) break;
    const double y = p.yPx(v);
    out += line(p.left, y, right, y, "#eeeeee") + line(p.left - 5, y, p.left, y, "#333333") + "<text x=\"" +
           px(p.left - 8) + "\" y=\"" + px(y + 4) + "\">" + formatNumber(v, y_decimals) + "</text>\n";
  }
  out += "</g>\n";
  out += "<text x=\"" + px(p.left + kPanelWidthPx / 2) + "\" y=\"" + px(bottom + 42) +
         "\" font-size=\"13\" text-anchor=\"middle\">" + xmlEscape(plot.axis_label) + "</text>\n";
  out += "<text transform=\"translate(" + px(p.left - 48) + " " + px(kTopPx + kPanelHeightPx / 2) +
         ") rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">" + xmlEscape(p.y_label) + "</text>\n";
  out += "<rect x=\"" + px(p.left) + "\" y=\"" + px(kTopPx) + "\" width=\"" + px(kPanelWidthPx) + "\" height=\"" +
         px(kPanelHeightPx) + "\" fill=\"none\" stroke=\"#333333\"/>\n";

  // Curves and their markers, clipped to the plot area.
  out += "<clipPath id=\"clip-" + p.id + "\"><rect x=\"" + px(p.left - 5) + "\" y=\"" + px(kTopPx - 5) + "\" width=\"" +
         px(kPanelWidthPx + 10) + "\" height=\"" + px(kPanelHeightPx + 10) + "\"/></clipPath>\n";
  out += "<g clip-path=\"url(#clip-" + p.id + ")\">\n";
  for (std::size_t c = 0; c < plot.curves.size(); ++c) {
    const RobustnessCurve& curve = plot.curves[c];
    const std::string colour(kPalette[c % kPalette.size()]);
    const std::vector<double>& ys = delivered ? curve.delivered : curve.normalised;
    const std::vector<double>& errors = delivered ? curve.delivered_se : curve.normalised_se;
    std::string points, markers, bars;
    for (std::size_t i = 0; i < curve.values.size() && i < ys.size(); ++i) {
      const double xv = p.xPx(curve.values[i]);
      const std::string x = px(xv), y = px(p.yPx(ys[i]));
      points += (i ? " " : "") + x + "," + y;
      markers += "<circle cx=\"" + x + "\" cy=\"" + y + "\" r=\"3.5\"/>";
      if (i < errors.size() && std::isfinite(errors[i]) && errors[i] > 0) {
        // A vertical bar from mean - se to mean + se with 4 px caps.
        const std::string low = px(p.yPx(ys[i] - errors[i])), high = px(p.yPx(ys[i] + errors[i]));
        bars += (bars.empty() ? "M" : " M") + x + "," + low + "V" + high + "M" + px(xv - 4) + "," + high + "H" +
                px(xv + 4) + "M" + px(xv - 4) + "," + low + "H" + px(xv + 4);
      }
    }
    out += "<polyline class=\"curve\" data-tree=\"" + xmlEscape(curve.name) + "\" fill=\"none\" stroke=\"" + colour +
           "\" stroke-width=\"2\" stroke-linejoin=\"round\" points=\"" + points + "\"/>\n";
    if (!bars.empty())
      out += "<path class=\"error-bars\" data-tree=\"" + xmlEscape(curve.name) + "\" fill=\"none\" stroke=\"" + colour +
             "\" stroke-width=\"1.5\" d=\"" + bars + "\"/>\n";
    out += "<g class=\"markers\" fill=\"" + colour + "\" stroke=\"#ffffff\" stroke-width=\"1\">" + markers + "</g>\n";
  }
  out += "</g>\n</g>\n";
  return out;
}

}  // namespace

std::string robustnessPlotSvg(const RobustnessPlot& plot) {
  double value_max = 0, delivered_max = 0;
  for (const RobustnessCurve& c : plot.curves) {
    for (const double v : c.values) value_max = std::max(value_max, v);
    for (const double d : c.delivered) delivered_max = std::max(delivered_max, d);
  }
  Panel deliveries{"panel-delivered", "Loads delivered per run (mean)", "loads delivered", kLeftPx};
  Panel fitness{"panel-normalised", "Normalised fitness (mean)", "normalised fitness",
                kLeftPx + kPanelWidthPx + kPanelGapPx};
  const double x_step = value_max > 0 ? niceStep(value_max, 5) : 0.2;
  const double x_max = value_max > 0 ? std::max(x_step, std::ceil(value_max / x_step - 1e-9) * x_step) : 1.0;
  for (Panel* p : {&deliveries, &fitness}) p->x_max = roundTo(x_max, 9), p->x_step = x_step;
  deliveries.y_max = std::max(plot.loads, 1.0);
  if (delivered_max > deliveries.y_max) {  // more deliveries than loads (the continuous task): a round top
    const double step = niceStep(delivered_max, 6);
    deliveries.y_max = roundTo(std::ceil(delivered_max / step - 1e-9) * step, 9);
  }
  deliveries.y_step = deliveries.y_max >= 2 && deliveries.y_max <= 6 ? 1.0 : niceStep(deliveries.y_max, 6);

  const double width = kLeftPx + 2 * kPanelWidthPx + kPanelGapPx + kRightPx;
  const double legend_top = kTopPx + kPanelHeightPx + 68;
  const double height = legend_top + kLegendRowPx * static_cast<double>(plot.curves.size()) + 6;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width) + "\" height=\"" + px(height) +
         "\" viewBox=\"0 0 " + px(width) + " " + px(height) + "\" font-family=\"sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  out += "<text x=\"" + px(width / 2) + "\" y=\"26\" font-size=\"15\" font-weight=\"bold\" text-anchor=\"middle\">" +
         xmlEscape(plot.title) + "</text>\n";
  out += panelSvg(deliveries, plot, true);
  out += panelSvg(fitness, plot, false);

  out += "<g id=\"legend\" font-size=\"12\">\n";
  for (std::size_t c = 0; c < plot.curves.size(); ++c) {
    const std::string colour(kPalette[c % kPalette.size()]);
    const double y = legend_top + kLegendRowPx * static_cast<double>(c);
    out += "<line x1=\"" + px(kLeftPx) + "\" y1=\"" + px(y) + "\" x2=\"" + px(kLeftPx + 28) + "\" y2=\"" + px(y) +
           "\" stroke=\"" + colour + "\" stroke-width=\"2\"/><circle cx=\"" + px(kLeftPx + 14) + "\" cy=\"" + px(y) +
           "\" r=\"3.5\" fill=\"" + colour + "\" stroke=\"#ffffff\"/><text class=\"tree\" x=\"" + px(kLeftPx + 36) +
           "\" y=\"" + px(y + 4) + "\">" + xmlEscape(plot.curves[c].name) + "</text>\n";
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace swarmbt::viz
