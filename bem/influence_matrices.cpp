// Assembly of the influence matrices, per frequency, in three passes:
//  1. hull rows × base panels by tiles of the upper triangle: the wave part at the centroid pair
//     (i, o·j) is the one at (j, o·i) with z and ζ swapped (G is symmetric, G(x, ξ) = G(ξ, x), and a
//     reflection o is an isometry with o = o⁻¹, so the horizontal distance is the same), so one
//     kernel call gives both entries and ∂G/∂ζ of one is ∂G/∂z of the other;
//  2. lid rows (points, not panels: no transpose) × base panels;
//  3. near pairs (field point within WaveQuadrature::near_distance diameters of the panel's
//     free-surface image, where the wave part's log singularity makes the centroid rule poor): the
//     Gauss rule minus the centroid value of pass 1 or 2 is added.
// The Rankine parts (exact, Newman 1986) are combined into parities once, in the constructor.
#include "bem/influence_matrices.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace tethys::bem {
namespace {

constexpr double two_pi = 2 * std::numbers::pi;
using cdouble = std::complex<double>;

// Base panels per tile side: the tile's transposed writes (strided in the column-major matrices)
// stay in the core's cache; the kernel batch is tile × order points.
constexpr int tile = 64;
constexpr int max_batch = tile * 4;

}  // namespace

InfluenceMatrices::InfluenceMatrices(const PanelMesh& hull, const SymmetryGroup& group, const std::vector<Vec3>& collocation,
                                     const std::vector<PanelEdges>& edges, const std::vector<PanelEdges>& surface_image,
                                     const std::vector<PanelEdges>& seabed_image, const WaveQuadrature& quadrature)
    : group_(group) {
  if (quadrature.near_order < 1 || quadrature.near_order > 4) throw std::invalid_argument("near quadrature order must be 1..4");
  nb_ = static_cast<int>(group.base.size());
  rows_ = static_cast<int>(collocation.size());
  const std::size_t n = hull.size();
  for (const Vec3& x : collocation) x_.push_back(x.x()), y_.push_back(x.y()), z_.push_back(x.z());
  std::vector<int> base_of(n, -1), op_of(n, -1);
  for (int b = 0; b < nb_; ++b) {
    for (int o = 0; o < group.order; ++o) base_of[group.image[b][o]] = b, op_of[group.image[b][o]] = o;
  }
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = hull.panels[j];
    cx_.push_back(p.centroid.x()), cy_.push_back(p.centroid.y()), cz_.push_back(p.centroid.z());
    nx_.push_back(p.normal.x()), ny_.push_back(p.normal.y()), nz_.push_back(p.normal.z());
    area_.push_back(p.area);
    near_points_.push_back(quadrature_points(p, quadrature.near_order));
  }
  near_.resize(rows_);
  for (int r = 0; r < rows_; ++r) {
    const Vec3& x = collocation[r];
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = hull.panels[j];
      const Vec3 image(p.centroid.x(), p.centroid.y(), -p.centroid.z());
      if ((x - image).norm() < quadrature.near_distance * p.diameter) near_[r].push_back({static_cast<int>(j), base_of[j], op_of[j]});
    }
  }
  // Rankine parts: 1/r, 1/r' and, in finite depth, 1/r'' — exact panel integrals — per parity.
  rankine_source_.assign(group.order, Eigen::MatrixXd(rows_, nb_));
  rankine_lhs_.assign(group.order, Eigen::MatrixXd(rows_, nb_));
  const bool finite = !seabed_image.empty();
#pragma omp parallel
  {
    std::vector<double> s(n), d(n);
#pragma omp for schedule(dynamic, 4)
    for (int r = 0; r < rows_; ++r) {
      const Vec3& x = collocation[r];
      for (std::size_t j = 0; j < n; ++j) {
        const RankineIntegrals direct = rankine_integrals(edges[j], x);
        const RankineIntegrals image = rankine_integrals(surface_image[j], x);
        s[j] = direct.source + image.source;
        d[j] = direct.dipole + image.dipole;  // the self term's direct dipole is the principal value 0
        if (finite) {
          const RankineIntegrals bed = rankine_integrals(seabed_image[j], x);
          s[j] += bed.source;
          d[j] += bed.dipole;
        }
      }
      for (int p = 0; p < group.order; ++p) {
        for (int b = 0; b < nb_; ++b) {
          double sp = 0, dp = 0;
          for (int o = 0; o < group.order; ++o) {
            sp += group.character[p][o] * s[group.image[b][o]];
            dp += group.character[p][o] * d[group.image[b][o]];
          }
          rankine_source_[p](r, b) = sp;
          // Jump of the double layer: 2π on the body; 0 at lid points (inside the body, where the
          // representation must vanish: the extended boundary condition).
          rankine_lhs_[p](r, b) = (r == b ? two_pi : 0.0) - dp;
        }
      }
    }
  }
}

std::size_t InfluenceMatrices::near_pair_count() const {
  std::size_t count = 0;
  for (const auto& row : near_) count += row.size();
  return count;
}

void InfluenceMatrices::assemble(const WaveGreenFunction& green, std::vector<Eigen::MatrixXcd>& lhs,
                                 std::vector<Eigen::MatrixXcd>& source) const {
  const int tiles = (nb_ + tile - 1) / tile;
  std::vector<std::array<int, 2>> pairs;
  for (int i = 0; i < tiles; ++i) {
    for (int j = i; j < tiles; ++j) pairs.push_back({i, j});
  }
  const int n_pairs = static_cast<int>(pairs.size());
#pragma omp parallel
  {
#pragma omp for schedule(dynamic, 1) nowait
    for (int t = 0; t < n_pairs; ++t) assemble_hull_tile(green, pairs[t][0], pairs[t][1], lhs, source);
#pragma omp for schedule(dynamic, 1)
    for (int r = nb_; r < rows_; ++r) assemble_lid_row(green, r, lhs, source);
    // (implicit barrier: every centroid value is in place before the near corrections)
#pragma omp for schedule(dynamic, 8)
    for (int r = 0; r < rows_; ++r) add_near_corrections(green, r, lhs, source);
  }
}

void InfluenceMatrices::assemble_hull_tile(const WaveGreenFunction& green, int tile_i, int tile_j,
                                           std::vector<Eigen::MatrixXcd>& lhs, std::vector<Eigen::MatrixXcd>& source) const {
  const int order = group_.order;
  const int i0 = tile_i * tile, i1 = std::min(nb_, i0 + tile);
  const int j0 = tile_j * tile, j1 = std::min(nb_, j0 + tile);
  double R[max_batch], zf[max_batch], zs[max_batch];
  WavePart w[max_batch];
  for (int bj = j0; bj < j1; ++bj) {
    // Diagonal tiles: the upper triangle bi <= bj only (bi == bj is its own transpose).
    const int i_end = tile_i == tile_j ? bj + 1 : i1;
    int count = 0;
    for (int bi = i0; bi < i_end; ++bi) {
      for (int o = 0; o < order; ++o) {
        const int j = group_.image[bj][o];
        const double dx = x_[bi] - cx_[j], dy = y_[bi] - cy_[j];
        R[count] = std::sqrt(dx * dx + dy * dy);
        zf[count] = z_[bi];
        zs[count] = cz_[j];
        ++count;
      }
    }
    green.evaluate_many(static_cast<std::size_t>(count), R, zf, zs, w);
    int k = 0;
    for (int bi = i0; bi < i_end; ++bi) {
      cdouble s_ij[4]{}, d_ij[4]{}, s_ji[4]{}, d_ji[4]{};
      for (int o = 0; o < order; ++o, ++k) {
        const WavePart& g = w[k];
        const double inv_R = R[k] > 0 ? 1.0 / R[k] : 0.0;
        // Entry (bi, o·bj): field point x_bi, panel j. n·∇_ξ G with ∂R/∂ξ_h = −(x − ξ)_h / R.
        const int j = group_.image[bj][o];
        const double radial = (nx_[j] * (x_[bi] - cx_[j]) + ny_[j] * (y_[bi] - cy_[j])) * inv_R;
        const cdouble s = area_[j] * g.value;
        const cdouble d = area_[j] * (nz_[j] * g.d_dzeta - radial * g.d_dR);
        // Entry (bj, o·bi): the same R, z and ζ swapped, so ∂G/∂ζ there is ∂G/∂z here.
        const int jt = group_.image[bi][o];
        const double radial_t = (nx_[jt] * (x_[bj] - cx_[jt]) + ny_[jt] * (y_[bj] - cy_[jt])) * inv_R;
        const cdouble st = area_[jt] * g.value;
        const cdouble dt = area_[jt] * (nz_[jt] * g.d_dz - radial_t * g.d_dR);
        for (int p = 0; p < order; ++p) {
          const double chi = group_.character[p][o];
          s_ij[p] += chi * s, d_ij[p] += chi * d;
          s_ji[p] += chi * st, d_ji[p] += chi * dt;
        }
      }
      for (int p = 0; p < order; ++p) {
        source[p](bi, bj) = rankine_source_[p](bi, bj) + s_ij[p];
        lhs[p](bi, bj) = rankine_lhs_[p](bi, bj) - d_ij[p];
        if (bi != bj) {
          source[p](bj, bi) = rankine_source_[p](bj, bi) + s_ji[p];
          lhs[p](bj, bi) = rankine_lhs_[p](bj, bi) - d_ji[p];
        }
      }
    }
  }
}

void InfluenceMatrices::assemble_lid_row(const WaveGreenFunction& green, int row, std::vector<Eigen::MatrixXcd>& lhs,
                                         std::vector<Eigen::MatrixXcd>& source) const {
  const int order = group_.order;
  double R[max_batch], zf[max_batch], zs[max_batch];
  WavePart w[max_batch];
  const int chunk = max_batch / order;
  for (int b0 = 0; b0 < nb_; b0 += chunk) {
    const int b1 = std::min(nb_, b0 + chunk);
    int count = 0;
    for (int b = b0; b < b1; ++b) {
      for (int o = 0; o < order; ++o) {
        const int j = group_.image[b][o];
        const double dx = x_[row] - cx_[j], dy = y_[row] - cy_[j];
        R[count] = std::sqrt(dx * dx + dy * dy);
        zf[count] = z_[row];
        zs[count] = cz_[j];
        ++count;
      }
    }
    green.evaluate_many(static_cast<std::size_t>(count), R, zf, zs, w);
    int k = 0;
    for (int b = b0; b < b1; ++b) {
      cdouble s_p[4]{}, d_p[4]{};
      for (int o = 0; o < order; ++o, ++k) {
        const int j = group_.image[b][o];
        const double inv_R = R[k] > 0 ? 1.0 / R[k] : 0.0;
        const double radial = (nx_[j] * (x_[row] - cx_[j]) + ny_[j] * (y_[row] - cy_[j])) * inv_R;
        const cdouble s = area_[j] * w[k].value;
        const cdouble d = area_[j] * (nz_[j] * w[k].d_dzeta - radial * w[k].d_dR);
        for (int p = 0; p < order; ++p) s_p[p] += group_.character[p][o] * s, d_p[p] += group_.character[p][o] * d;
      }
      for (int p = 0; p < order; ++p) {
        source[p](row, b) = rankine_source_[p](row, b) + s_p[p];
        lhs[p](row, b) = rankine_lhs_[p](row, b) - d_p[p];
      }
    }
  }
}

void InfluenceMatrices::add_near_corrections(const WaveGreenFunction& green, int row, std::vector<Eigen::MatrixXcd>& lhs,
                                             std::vector<Eigen::MatrixXcd>& source) const {
  constexpr int max_points = 4 * 4 + 1;
  double R[max_points], zf[max_points], zs[max_points], weight[max_points], radial[max_points];
  WavePart w[max_points];
  const double x = x_[row], y = y_[row], z = z_[row];
  for (const NearPair& pair : near_[row]) {
    const int j = pair.panel;
    // The Gauss points with their weights, and the centroid with −area (the value already in place).
    int count = 0;
    auto add = [&](double px, double py, double pz, double wt) {
      const double dx = x - px, dy = y - py;
      R[count] = std::sqrt(dx * dx + dy * dy);
      zf[count] = z;
      zs[count] = pz;
      weight[count] = wt;
      radial[count] = R[count] > 0 ? (nx_[j] * dx + ny_[j] * dy) / R[count] : 0.0;
      ++count;
    };
    for (const QuadraturePoint& q : near_points_[j]) add(q.point.x(), q.point.y(), q.point.z(), q.weight);
    add(cx_[j], cy_[j], cz_[j], -area_[j]);
    green.evaluate_many(static_cast<std::size_t>(count), R, zf, zs, w);
    cdouble s = 0, d = 0;
    for (int k = 0; k < count; ++k) {
      s += weight[k] * w[k].value;
      d += weight[k] * (nz_[j] * w[k].d_dzeta - radial[k] * w[k].d_dR);
    }
    for (int p = 0; p < group_.order; ++p) {
      const double chi = group_.character[p][pair.op];
      source[p](row, pair.base) += chi * s;
      lhs[p](row, pair.base) -= chi * d;
    }
  }
}

}  // namespace tethys::bem
