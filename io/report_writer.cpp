// See report_writer.hpp.
#include "io/report_writer.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tethys::io {
namespace {

const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string number(double value, int digits = 4) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
  return buffer;
}

std::string px(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

/// About 5 "nice" tick values (1, 2, 5 x 10^n steps) covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 5;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    step = f * magnitude;
    if (span / step <= 6) break;
  }
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

void write_table(std::ostringstream& html, const Table& table) {
  if (!table.title.empty()) html << "<h2>" << escape_html(table.title) << "</h2>\n";
  html << "<table>\n<tr>";
  for (const std::string& h : table.header) html << "<th>" << escape_html(h) << "</th>";
  html << "</tr>\n";
  for (const auto& row : table.rows) {
    html << "<tr>";
    for (const std::string& cell : row) html << "<td>" << escape_html(cell) << "</td>";
    html << "</tr>\n";
  }
  html << "</table>\n";
}

}  // namespace

std::string escape_html(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string plot_svg(const Plot& plot, int width, int height) {
  const double left = 70, right = 150, top = 30, bottom = 45;
  const double w = width - left - right, h = height - top - bottom;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const PlotSeries& s : plot.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
    }
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;
  if (y_lo > 0 && y_lo < 0.5 * y_hi) y_lo = 0;  // amplitudes: start the axis at 0
  if (x_hi - x_lo <= 0) x_lo -= 0.5, x_hi += 0.5;
  if (y_hi - y_lo <= 0) {
    const double pad = std::abs(y_hi) > 0 ? 0.1 * std::abs(y_hi) : 0.5;
    y_lo -= pad, y_hi += pad;
  }
  const auto sx = [&](double x) { return left + (x - x_lo) / (x_hi - x_lo) * w; };
  const auto sy = [&](double y) { return top + (1 - (y - y_lo) / (y_hi - y_lo)) * h; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<title>" << escape_html(plot.title) << "</title>\n";
  svg << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"white\"/>\n";
  svg << "<text x=\"" << px(left + w / 2) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\">"
      << escape_html(plot.title) << "</text>\n";
  for (const double t : ticks(x_lo, x_hi)) {
    svg << "<line x1=\"" << px(sx(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(sx(t)) << "\" y2=\"" << px(top + h)
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << px(sx(t)) << "\" y=\"" << px(top + h + 16)
        << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
  }
  for (const double t : ticks(y_lo, y_hi)) {
    svg << "<line x1=\"" << px(left) << "\" y1=\"" << px(sy(t)) << "\" x2=\"" << px(left + w) << "\" y2=\"" << px(sy(t))
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << px(left - 6) << "\" y=\"" << px(sy(t) + 4)
        << "\" text-anchor=\"end\">" << number(t) << "</text>\n";
  }
  svg << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(w) << "\" height=\"" << px(h)
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  svg << "<text x=\"" << px(left + w / 2) << "\" y=\"" << px(height - 8) << "\" text-anchor=\"middle\">"
      << escape_html(plot.x_label) << "</text>\n";
  svg << "<text transform=\"translate(16," << px(top + h / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
      << escape_html(plot.y_label) << "</text>\n";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* colour = colours[k % std::size(colours)];
    // Points sorted by x, so that a series given by frequency draws as a line in period.
    std::vector<std::pair<double, double>> points;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) points.emplace_back(s.x[i], s.y[i]);
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string path;
    bool pen_down = false;
    for (const auto& [x, y] : points) {
      if (!std::isfinite(x) || !std::isfinite(y)) {
        pen_down = false;
        continue;
      }
      path += (pen_down ? " L" : " M") + px(sx(x)) + "," + px(sy(y));
      pen_down = true;
    }
    if (!path.empty()) {
      svg << "<path d=\"" << path.substr(1) << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\"/>\n";
    }
    // A series without a single finite point (a response not computed) is said so in the legend,
    // in grey with "(n/a)" (the legend column holds about 17 characters), rather than listed as if
    // its curve were hidden somewhere in the plot.
    const bool drawn = !path.empty();
    const double ly = top + 14 + 18.0 * static_cast<double>(k);
    svg << "<line x1=\"" << px(left + w + 10) << "\" y1=\"" << px(ly - 4) << "\" x2=\"" << px(left + w + 30) << "\" y2=\""
        << px(ly - 4) << "\" stroke=\"" << (drawn ? colour : "#bbb") << "\" stroke-width=\"2\""
        << (drawn ? "" : " stroke-dasharray=\"3,3\"") << "/>\n<text x=\"" << px(left + w + 35) << "\" y=\"" << px(ly) << "\""
        << (drawn ? "" : " fill=\"#888\"") << ">" << escape_html(s.name) << (drawn ? "" : " (n/a)") << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string report_html(const Report& report) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
       << escape_html(report.title) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}\n"
       << "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
       << "th,td{border:1px solid #bbb;padding:3px 10px;text-align:left}\nth{background:#eee}\n"
       << "figure{margin:1em 0}\n</style>\n</head>\n<body>\n";
  html << "<h1>" << escape_html(report.title) << "</h1>\n";
  for (const std::string& note : report.notes) html << "<p>" << escape_html(note) << "</p>\n";
  for (const Figure& figure : report.figures) {
    if (!figure.title.empty()) html << "<h2>" << escape_html(figure.title) << "</h2>\n";
    html << "<figure>\n" << figure.svg << "</figure>\n";
  }
  for (const Table& table : report.tables) write_table(html, table);
  if (!report.plots.empty()) html << "<h2>Plots</h2>\n";
  for (const Plot& plot : report.plots) html << "<figure>\n" << plot_svg(plot) << "</figure>\n";
  for (const Table& table : report.trailing_tables) write_table(html, table);
  html << "</body>\n</html>\n";
  return html.str();
}

void write_report_html(const std::filesystem::path& file, const Report& report) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write " + file.string());
  out << report_html(report);
  out.close();
  if (!out) throw std::runtime_error("writing " + file.string() + " failed");
}

}  // namespace tethys::io
