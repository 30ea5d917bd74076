// Hemisphere, vertical cylinder and box panel meshes (see primitive_shapes.hpp for the conventions).
#include "mesher/primitive_shapes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tethys {
namespace {

void require_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite");
  }
}
void require_count(int value, int minimum, const char* what) {
  if (value < minimum) {
    throw std::invalid_argument(std::string(what) + " must be at least " + std::to_string(minimum));
  }
}

// cos and sin of the n azimuth angles 2 pi j / n; index n wraps to 0 so that the seam closes with
// bit-identical vertices.
struct Azimuths {
  std::vector<double> c, s;
  explicit Azimuths(int n) {
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / n;
      c.push_back(std::cos(phi));
      s.push_back(std::sin(phi));
    }
  }
  [[nodiscard]] int wrap(int j) const { return j % static_cast<int>(c.size()); }
};

// Uniform subdivision of [a, b] with both ends exact (so that shared edges get identical vertices).
std::vector<double> uniform(double a, double b, int n) {
  std::vector<double> t(n + 1);
  for (int k = 0; k <= n; ++k) t[k] = a + (b - a) * k / n;
  t[0] = a;
  t[n] = b;
  return t;
}

// The generated quads are planar by construction (isosceles trapezoids, rectangles), but
// make_panel's projection on the mean plane would move vertices by rounding error (1e-17 m off
// z = 0 at the waterline). Keep the exact vertices, so that the waterline lies exactly at z = 0 and
// neighbouring panels share bit-identical vertices.
Panel exact_panel(const std::vector<Vec3>& vertices) {
  Panel p = make_panel(vertices);
  if (static_cast<std::size_t>(p.vertex_count) != vertices.size()) return p;  // not met by the generators
  for (int k = 0; k < p.vertex_count; ++k) p.vertices[k] = vertices[k];
  return p;
}

}  // namespace

PanelMesh make_floating_hemisphere(double radius, int n_polar, int n_azimuth) {
  require_positive(radius, "hemisphere radius");
  require_count(n_polar, 1, "n_polar");
  require_count(n_azimuth, 3, "n_azimuth");
  const Azimuths az(n_azimuth);
  // Ring i at polar angle theta_i = (pi/2) i / n_polar below the waterline: ring 0 is the waterline
  // (sin 0 = 0 exactly), ring n_polar the pole.
  auto vertex = [&](int i, int j) -> Vec3 {
    if (i == n_polar) return {0.0, 0.0, -radius};
    const double theta = 0.5 * std::numbers::pi * i / n_polar;
    const double r = radius * std::cos(theta);
    const double z = i == 0 ? 0.0 : -radius * std::sin(theta);  // +0.0, not -0.0, at the waterline
    return {r * az.c[az.wrap(j)], r * az.s[az.wrap(j)], z};
  };
  PanelMesh mesh;
  mesh.name = "hemisphere";
  for (int i = 0; i < n_polar; ++i) {
    for (int j = 0; j < n_azimuth; ++j) {
      // Down the meridian, then along the parallel: (-z) x (+phi) points outward.
      if (i + 1 == n_polar) {
        mesh.add(exact_panel({vertex(i, j), vertex(i + 1, j), vertex(i, j + 1)}));
      } else {
        mesh.add(exact_panel({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)}));
      }
    }
  }
  return mesh;
}

PanelMesh make_vertical_cylinder(double radius, double draft, int n_azimuth, int n_vertical,
                                 int n_radial_bottom, bool bottom) {
  require_positive(radius, "cylinder radius");
  require_positive(draft, "cylinder draft");
  require_count(n_azimuth, 3, "n_azimuth");
  require_count(n_vertical, 1, "n_vertical");
  if (bottom) require_count(n_radial_bottom, 1, "n_radial_bottom");
  const Azimuths az(n_azimuth);
  const std::vector<double> z = uniform(0.0, -draft, n_vertical);
  PanelMesh mesh;
  mesh.name = "cylinder";
  auto ring = [&](double r, int j, double zk) -> Vec3 {
    return {r * az.c[az.wrap(j)], r * az.s[az.wrap(j)], zk};
  };
  for (int k = 0; k < n_vertical; ++k) {
    for (int j = 0; j < n_azimuth; ++j) {
      // Down, then around: outward normal, as on the hemisphere.
      mesh.add(exact_panel({ring(radius, j, z[k]), ring(radius, j, z[k + 1]), ring(radius, j + 1, z[k + 1]),
                           ring(radius, j + 1, z[k])}));
    }
  }
  if (bottom) {
    const std::vector<double> r = uniform(0.0, radius, n_radial_bottom);
    const Vec3 centre{0.0, 0.0, -draft};
    for (int m = 0; m < n_radial_bottom; ++m) {
      for (int j = 0; j < n_azimuth; ++j) {
        // Around, then outward: (+phi) x (+r) = -z, out of the body through the bottom.
        if (m == 0) {
          mesh.add(exact_panel({centre, ring(r[1], j + 1, -draft), ring(r[1], j, -draft)}));
        } else {
          mesh.add(exact_panel({ring(r[m], j, -draft), ring(r[m], j + 1, -draft), ring(r[m + 1], j + 1, -draft),
                               ring(r[m + 1], j, -draft)}));
        }
      }
    }
  }
  return mesh;
}

PanelMesh make_box(double length, double beam, double draft, int nx, int ny, int nz) {
  require_positive(length, "box length");
  require_positive(beam, "box beam");
  require_positive(draft, "box draft");
  require_count(nx, 1, "nx");
  require_count(ny, 1, "ny");
  require_count(nz, 1, "nz");
  const std::vector<double> xs = uniform(-0.5 * length, 0.5 * length, nx);
  const std::vector<double> ys = uniform(-0.5 * beam, 0.5 * beam, ny);
  const std::vector<double> zs = uniform(-draft, 0.0, nz);
  PanelMesh mesh;
  mesh.name = "box";
  // Each face is a grid p(a, b) whose a-direction crossed with its b-direction points outward;
  // vertices (a,b), (a+1,b), (a+1,b+1), (a,b+1) are then counter-clockwise seen from outside.
  auto face = [&](int na, int nb, auto&& p) {
    for (int a = 0; a < na; ++a) {
      for (int b = 0; b < nb; ++b) {
        mesh.add(exact_panel({p(a, b), p(a + 1, b), p(a + 1, b + 1), p(a, b + 1)}));
      }
    }
  };
  const double x0 = xs.front(), x1 = xs.back(), y0 = ys.front(), y1 = ys.back(), zb = zs.front();
  face(ny, nx, [&](int a, int b) { return Vec3{xs[b], ys[a], zb}; });  // bottom: y x x = -z
  face(ny, nz, [&](int a, int b) { return Vec3{x1, ys[a], zs[b]}; });  // x = +L/2: y x z = +x
  face(nz, ny, [&](int a, int b) { return Vec3{x0, ys[b], zs[a]}; });  // x = -L/2: z x y = -x
  face(nz, nx, [&](int a, int b) { return Vec3{xs[b], y1, zs[a]}; });  // y = +B/2: z x x = +y
  face(nx, nz, [&](int a, int b) { return Vec3{xs[a], y0, zs[b]}; });  // y = -B/2: x x z = -y
  return mesh;
}

}  // namespace tethys
