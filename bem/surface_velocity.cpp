// Least-squares tangential gradient on a panel mesh (see the header).
#include "bem/surface_velocity.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace tethys::bem {
namespace {

// Plane fit through the centroid of `p` from the offsets to `candidates`; empty when they do not
// span the tangent plane.
bool fit(const PanelMesh& mesh, std::size_t i, const std::vector<std::size_t>& candidates,
         std::vector<std::pair<std::size_t, Vec3>>& out) {
  const Panel& p = mesh.panels[i];
  const Vec3 n = p.normal;
  Vec3 t1 = (std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized();
  const Vec3 t2 = n.cross(t1);
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Vector2d> d(candidates.size());
  std::vector<double> w(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const Vec3 offset = mesh.panels[candidates[c]].centroid - p.centroid;
    d[c] = Eigen::Vector2d(offset.dot(t1), offset.dot(t2));
    w[c] = 1.0 / std::max(offset.squaredNorm(), 1e-300);
    G += w[c] * d[c] * d[c].transpose();
  }
  // Two independent directions: the smaller eigenvalue not negligible against the larger.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(G);
  if (candidates.size() < 2 || eig.eigenvalues()(0) < 1e-6 * eig.eigenvalues()(1)) return false;
  const Eigen::Matrix2d Ginv = G.inverse();
  out.clear();
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const Eigen::Vector2d a = Ginv * (w[c] * d[c]);
    out.emplace_back(candidates[c], a(0) * t1 + a(1) * t2);
  }
  return true;
}

}  // namespace

SurfaceGradient::SurfaceGradient(const PanelMesh& mesh) {
  const std::size_t n = mesh.size();
  double size = 0;
  for (const Panel& p : mesh.panels) size = std::max(size, p.centroid.cwiseAbs().maxCoeff() + p.diameter);
  const double cell = 1e-6 * std::max(size, 1e-12);
  // Vertex identity by rounded position; a vertex within one cell of a rounding boundary may get two
  // keys, so each vertex is entered under its own key and looked up in the 27 around it.
  using Key = std::tuple<long long, long long, long long>;
  auto key = [&](const Vec3& v) { return Key{std::llround(v.x() / cell), std::llround(v.y() / cell), std::llround(v.z() / cell)}; };
  std::map<Key, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = mesh.panels[i];
    for (int v = 0; v < p.vertex_count; ++v) at[key(p.vertices[v])].push_back(i);
  }
  terms_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = mesh.panels[i];
    std::set<std::size_t> around;
    for (int v = 0; v < p.vertex_count; ++v) {
      const auto [kx, ky, kz] = key(p.vertices[v]);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = at.find(Key{kx + dx, ky + dy, kz + dz});
            if (it == at.end()) continue;
            for (std::size_t j : it->second) {
              if (j != i) around.insert(j);
            }
          }
    }
    // All vertex neighbours, across sharp edges too: measured on a truncated cylinder (720 panels,
    // k a = 1), a fit restricted to neighbours within 60° of the normal put the near-field drift
    // 6.7% above the far field (one-sided at the bilge, where the velocity is singular); with all
    // neighbours 0.4%.
    const std::vector<std::size_t> all(around.begin(), around.end());
    std::vector<std::pair<std::size_t, Vec3>> weights;
    if (!fit(mesh, i, all, weights)) {
      ++unresolved_;
      continue;
    }
    for (const auto& [j, wv] : weights) terms_[i].push_back({static_cast<Eigen::Index>(j), wv});
  }
}

std::vector<Eigen::Vector3cd> SurfaceGradient::tangential(const Eigen::VectorXcd& f) const {
  std::vector<Eigen::Vector3cd> g(terms_.size(), Eigen::Vector3cd::Zero());
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const std::complex<double> fi = f(static_cast<Eigen::Index>(i));
    for (const Term& t : terms_[i]) g[i] += t.weight.cast<std::complex<double>>() * (f(t.neighbour) - fi);
  }
  return g;
}

}  // namespace tethys::bem
