// See mesh_picture.hpp.
#include "io/mesh_picture.hpp"

#include "io/report_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

namespace tethys::io {
namespace {

// Twelve distinguishable colours (Tableau-like), cycled by the member's rank.
const int palette[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}, {255, 127, 14}, {140, 86, 75},
                          {227, 119, 194}, {23, 190, 207}, {188, 189, 34}, {127, 127, 127}, {57, 59, 121}, {173, 73, 74}};

std::string px(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

std::string rgb(const int c[3], double shade) {
  char buffer[32];
  const auto scaled = [&](int v) { return std::clamp(static_cast<int>(std::lround(v * shade)), 0, 255); };
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", scaled(c[0]), scaled(c[1]), scaled(c[2]));
  return buffer;
}

struct Face {
  double depth{0};
  std::size_t panel{0};
  double shade{1};
};

}  // namespace

std::string mesh_picture_svg(const PanelMesh& mesh, const std::map<int, std::string>& member_names, const MeshView& view) {
  constexpr double deg = std::numbers::pi / 180;
  const double az = view.azimuth_deg * deg, el = view.elevation_deg * deg;
  // Eye direction (toward the eye), and the screen's right and up.
  const Vec3 eye(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 right(-std::sin(az), std::cos(az), 0.0);
  const Vec3 up = eye.cross(right);
  const int width = view.width, height = view.height, legend_width = 170;
  const int picture_width = width - legend_width;

  std::vector<Face> faces;
  std::set<int> members;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (std::size_t p = 0; p < mesh.panels.size(); ++p) {
    const Panel& panel = mesh.panels[p];
    const bool lid = p < mesh.kind.size() && mesh.kind[p] == PanelKind::lid;
    const double facing = panel.normal.dot(eye);
    if (!lid && facing <= 0) continue;  // the back of a closed hull
    faces.push_back({panel.centroid.dot(eye), p, 0.45 + 0.55 * std::abs(facing)});
    if (!lid) members.insert(p < mesh.member.size() ? mesh.member[p].value : 0);
    for (int k = 0; k < panel.vertex_count; ++k) {
      const Vec3& v = panel.vertices[static_cast<std::size_t>(k)];
      x0 = std::min(x0, v.dot(right)), x1 = std::max(x1, v.dot(right));
      y0 = std::min(y0, v.dot(up)), y1 = std::max(y1, v.dot(up));
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.depth < b.depth; });
  std::map<int, std::size_t> rank;
  for (const int m : members) rank.emplace(m, rank.size());

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 "
      << width << ' ' << height << "\">\n<title>Mesh coloured by member</title>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height << "\" fill=\"white\"/>\n";
  if (faces.empty()) {
    svg << "<text x=\"" << width / 2 << "\" y=\"" << height / 2 << "\" text-anchor=\"middle\">no panels</text>\n</svg>\n";
    return svg.str();
  }
  const double margin = 12;
  const double scale = std::min((picture_width - 2 * margin) / std::max(x1 - x0, 1e-9),
                                (height - 2 * margin) / std::max(y1 - y0, 1e-9));
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  const auto sx = [&](const Vec3& v) { return 0.5 * picture_width + scale * (v.dot(right) - cx); };
  const auto sy = [&](const Vec3& v) { return 0.5 * height - scale * (v.dot(up) - cy); };
  static const int grey[3] = {200, 200, 200};
  for (const Face& f : faces) {
    const Panel& panel = mesh.panels[f.panel];
    const bool lid = f.panel < mesh.kind.size() && mesh.kind[f.panel] == PanelKind::lid;
    const int member = f.panel < mesh.member.size() ? mesh.member[f.panel].value : 0;
    const int* colour = lid ? grey : palette[rank.at(member) % std::size(palette)];
    svg << "<path class=\"panel\" data-member=\"" << member << "\" d=\"M";
    for (int k = 0; k < panel.vertex_count; ++k) {
      const Vec3& v = panel.vertices[static_cast<std::size_t>(k)];
      svg << (k ? " L" : "") << px(sx(v)) << ',' << px(sy(v));
    }
    const std::string fill = rgb(colour, f.shade);
    svg << " Z\" fill=\"" << fill << "\" stroke=\"" << rgb(colour, 0.55 * f.shade) << "\" stroke-width=\"0.4\"/>\n";
  }
  // Legend: one swatch per member present, at most as many as fit.
  int row = 0;
  const int rows_fit = (height - 30) / 18;
  for (const auto& [member, r] : rank) {
    if (row == rows_fit - 1 && static_cast<int>(rank.size()) > rows_fit) {
      svg << "<text x=\"" << picture_width + 8 << "\" y=\"" << 28 + 18 * row << "\" font-size=\"12\">... "
          << rank.size() - static_cast<std::size_t>(row) << " more</text>\n";
      break;
    }
    const auto named = member_names.find(member);
    const std::string name = named != member_names.end() && !named->second.empty() ? named->second
                             : member == 0                                       ? std::string("hull")
                                                                                 : "member " + std::to_string(member);
    const double y = 16 + 18 * row;
    svg << "<rect x=\"" << picture_width + 8 << "\" y=\"" << y << "\" width=\"14\" height=\"14\" fill=\""
        << rgb(palette[r % std::size(palette)], 1.0) << "\"/>\n<text x=\"" << picture_width + 28 << "\" y=\"" << y + 12
        << "\" font-size=\"12\">" << escape_html(name) << "</text>\n";
    ++row;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace tethys::io
