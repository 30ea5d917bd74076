// The HTML report of `tethys demo` (and of anyone who fills a Report): one self-contained file,
// no scripts, no network, tables and line plots as inline SVG.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace tethys::io {

/// One line of a plot: points (x[i], y[i]); non-finite points break the line.
struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
};

/// A line plot with linear axes fitted to the data.
struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
};

/// A table: a header row and rows of cells (text, escaped when written).
struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

/// A ready-made SVG picture (e.g. io/mesh_picture's) with a heading.
struct Figure {
  std::string title;
  std::string svg;  ///< one <svg> element, written as it is
};

struct Report {
  std::string title;
  std::vector<std::string> notes;  ///< paragraphs under the title
  std::vector<Figure> figures;     ///< written after the notes, before the tables
  std::vector<Table> tables;       ///< written before the plots
  std::vector<Plot> plots;
  std::vector<Table> trailing_tables;  ///< written after the plots (timings, ...)
};

/// The SVG element of one plot (width x height px), for tests and for embedding.
[[nodiscard]] std::string plot_svg(const Plot& plot, int width = 640, int height = 360);

/// The whole report as one HTML document.
[[nodiscard]] std::string report_html(const Report& report);

/// Writes report_html(report) to `file` (creating its directory). Throws InputError naming the
/// path when it cannot be created, std::runtime_error when the write fails.
void write_report_html(const std::filesystem::path& file, const Report& report);

/// Text with &, <, >, " escaped for HTML and SVG.
[[nodiscard]] std::string escape_html(const std::string& text);

}  // namespace tethys::io
