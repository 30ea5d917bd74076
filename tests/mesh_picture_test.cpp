// The report's mesh picture (io/mesh_picture): a cube whose faces belong to two members, seen
// from the default eye (azimuth −35°, elevation 25°): exactly the three faces toward the eye
// (+x, −y, +z) are drawn, each tagged with its member and in its member's colour, the legend
// names both members, a lid is drawn in grey whatever its normal, and the SVG is self-contained.
#include "io/mesh_picture.hpp"
#include "io/report_writer.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>

namespace {

using namespace tethys;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

/// The unit cube [0,1]³, vertices counter-clockwise seen from outside: faces −x, +x (member 1),
/// −y, +y, −z, +z (member 2).
PanelMesh cube() {
  PanelMesh mesh;
  const std::vector<std::vector<Vec3>> faces{
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  for (std::size_t f = 0; f < faces.size(); ++f) {
    mesh.panels.push_back(make_panel(faces[f]));
    mesh.member.push_back(MemberId{f < 2 ? 1 : 2});
    mesh.kind.push_back(PanelKind::hull);
  }
  return mesh;
}

TEST(MeshPicture, DrawsTheFacesTowardTheEyeInTheirMembersColours) {
  const PanelMesh mesh = cube();
  ASSERT_GT(mesh.panels[1].normal.x(), 0.99);  // +x face points out
  const std::string svg = io::mesh_picture_svg(mesh, {{1, "column <A>"}, {2, "pontoon"}});
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(count(svg, "</svg>"), 1u);
  EXPECT_EQ(count(svg, "<path class=\"panel\""), 3u);
  EXPECT_EQ(count(svg, "data-member=\"1\""), 1u);  // +x only
  EXPECT_EQ(count(svg, "data-member=\"2\""), 2u);  // −y and +z
  EXPECT_NE(svg.find("column &lt;A&gt;"), std::string::npos);  // legend, escaped
  EXPECT_NE(svg.find("pontoon"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(count(svg, "http"), 1u);  // the SVG namespace, no link
  // The legend swatches of the two members differ.
  const std::regex swatch("<rect x=\"[0-9.]+\" y=\"[0-9.]+\" width=\"14\" height=\"14\" fill=\"(#[0-9a-f]{6})\"");
  std::set<std::string> colours;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), swatch); it != std::sregex_iterator(); ++it) {
    colours.insert((*it)[1]);
  }
  EXPECT_EQ(colours.size(), 2u);
}

TEST(MeshPicture, LidsAreGreyAndAnEmptyMeshSaysSo) {
  PanelMesh mesh = cube();
  // A lid under the cube facing down (away from the eye): drawn anyway, grey, not in the legend.
  mesh.panels.push_back(make_panel({{0.2, 0.2, 0.5}, {0.2, 0.8, 0.5}, {0.8, 0.8, 0.5}, {0.8, 0.2, 0.5}}));
  mesh.member.push_back(MemberId{3});
  mesh.kind.push_back(PanelKind::lid);
  ASSERT_LT(mesh.panels.back().normal.z(), 0.0);
  const std::string svg = io::mesh_picture_svg(mesh, {});
  EXPECT_EQ(count(svg, "<path class=\"panel\""), 4u);
  EXPECT_EQ(count(svg, "data-member=\"3\""), 1u);
  EXPECT_EQ(svg.find("member 3"), std::string::npos);
  EXPECT_NE(svg.find("member 1"), std::string::npos);  // unnamed members by id
  const std::regex grey("data-member=\"3\" d=\"[^\"]*\" fill=\"#([0-9a-f]{2})\\1\\1\"");
  EXPECT_TRUE(std::regex_search(svg, grey)) << svg;

  const std::string empty = io::mesh_picture_svg(PanelMesh{}, {});
  EXPECT_NE(empty.find("no panels"), std::string::npos);
  EXPECT_EQ(count(empty, "</svg>"), 1u);
}

TEST(MeshPicture, ReportWritesFiguresBeforeTheTables) {
  io::Report report;
  report.title = "t";
  report.figures.push_back({"Mesh", io::mesh_picture_svg(cube(), {})});
  report.tables.push_back({"Natural periods", {"mode"}, {{"heave"}}});
  const std::string html = io::report_html(report);
  EXPECT_NE(html.find("<h2>Mesh</h2>\n<figure>\n<svg "), std::string::npos);
  EXPECT_LT(html.find("<h2>Mesh</h2>"), html.find("<h2>Natural periods</h2>"));
}

}  // namespace
