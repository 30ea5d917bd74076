// The wave part's panel quadrature (bem/influence_matrices.hpp): near pairs by the Gauss rule, far
// pairs by the centroid with, in deep water, the panel's second-moment correction
// (bem/far_moment_correction.hpp). With the defaults, A, B and the diffraction excitation X stay
// within 1e-4 relative of a reference that integrates every pair with the 4 × 4 Gauss rule, also
// with the switch moved out to twice the distance. Without the correction (the plain centroid
// rule) the same mesh gave 1.7e-4 (K a 0.3) and 4.6e-4 (K a 2), falling only slowly with the
// switch distance; the test prints both.
#include "bem/far_moment_correction.hpp"
#include "bem/green_function.hpp"
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace tethys {
namespace {

// The 1e-4: well below the constant-panel discretisation error itself (0.1-0.6% from
// Hulme at 1024 panels, tests/hemisphere_test.cpp), so the quadrature is not what limits the
// coefficients.
constexpr double tolerance = 1e-4;

struct Coefficients {
  bem::Mat6 added_mass, damping;
  bem::Vec6c excitation;
};

Coefficients solve(const PanelMesh& mesh, double omega, const bem::WaveQuadrature& quadrature) {
  bem::SolverOptions options;
  options.wave_quadrature = quadrature;
  options.reference_point = Vec3(0.2, -0.1, -0.3);  // off the axis: the couplings are non-zero
  options.symmetry = bem::SymmetryPlanes{false, false};
  bem::BemSolver solver(mesh, bem::Environment{}, options);
  const bem::FrequencyResult r = solver.solve(omega, {30.0});
  return {r.added_mass, r.radiation_damping, r.excitation_diffraction[0]};
}

template <typename Matrix>
double relative_difference(const Matrix& a, const Matrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff();
}

double worst_difference(const Coefficients& reference, const Coefficients& c) {
  return std::max({relative_difference(reference.added_mass, c.added_mass), relative_difference(reference.damping, c.damping),
                   relative_difference(reference.excitation, c.excitation)});
}

TEST(WaveQuadrature, SwitchDistanceHoldsCoefficientsToReference) {
  // A surface-piercing cylinder (panels at the waterline: the log singularity of the wave part
  // is nearest there) at a long and a short wave (K a = 0.3 and 2: 6 panels per wavelength).
  const PanelMesh mesh = make_vertical_cylinder(1.0, 1.5, 24, 8, 4, true);
  const bem::WaveQuadrature reference_rule{1e9, 4};
  const bem::WaveQuadrature chosen{};
  for (double Ka : {0.3, 2.0}) {
    const double omega = std::sqrt(Ka * 9.80665);
    const Coefficients reference = solve(mesh, omega, reference_rule);
    const double at_default = worst_difference(reference, solve(mesh, omega, chosen));
    const double moved_out = worst_difference(reference, solve(mesh, omega, {2 * chosen.near_distance, chosen.near_order}));
    const double moved_in = worst_difference(reference, solve(mesh, omega, {0.5 * chosen.near_distance, chosen.near_order}));
    const double centroid_only = worst_difference(reference, solve(mesh, omega, {chosen.near_distance, chosen.near_order, false}));
    std::printf("K a %.1f: A, B, X from the all-pairs 4x4 rule: %.1e at %.1f diameters (order %d), %.1e at %.1f, %.1e at %.1f; "
                "%.1e without the far second moments\n",
                Ka, at_default, chosen.near_distance, chosen.near_order, moved_out, 2 * chosen.near_distance, moved_in,
                0.5 * chosen.near_distance, centroid_only);
    EXPECT_LT(at_default, tolerance) << "K a " << Ka;
    EXPECT_LT(moved_out, tolerance) << "K a " << Ka;
  }
}

TEST(WaveQuadrature, PanelSecondMomentsMatchGaussRule) {
  // A skewed flat quadrilateral and a triangle, tilted out of every coordinate plane.
  const Vec3 u = Vec3(1.0, 0.3, -0.4).normalized(), v = u.cross(Vec3(0.2, 1.0, 0.5)).normalized();
  const Vec3 o(0.7, -1.2, -2.0);
  for (const std::vector<Vec3>& corners :
       {std::vector<Vec3>{o, o + 1.3 * u, o + 1.1 * u + 0.9 * v, o + 0.2 * u + 0.7 * v},
        std::vector<Vec3>{o, o + 0.8 * u + 0.1 * v, o + 0.3 * u + 0.6 * v}}) {
    const Panel p = make_panel(corners);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (const QuadraturePoint& q : quadrature_points(p, 4)) M += q.weight * (q.point - p.centroid) * (q.point - p.centroid).transpose();
    const bem::PanelSecondMoments m = bem::panel_second_moments(p);
    const double scale = M.cwiseAbs().maxCoeff();
    EXPECT_NEAR(m.xx, M(0, 0), 1e-13 * scale);
    EXPECT_NEAR(m.xy, M(0, 1), 1e-13 * scale);
    EXPECT_NEAR(m.yy, M(1, 1), 1e-13 * scale);
    EXPECT_NEAR(m.xz, M(0, 2), 1e-13 * scale);
    EXPECT_NEAR(m.yz, M(1, 2), 1e-13 * scale);
    EXPECT_NEAR(m.zz, M(2, 2), 1e-13 * scale);
  }
}

TEST(WaveQuadrature, DeepWaterDerivativesMatchFiniteDifferences) {
  // The third-order (R, Z) derivatives from G, ∂G/∂R and ∂G/∂Z (free-surface relation + Laplace)
  // against central differences of the exact kernel's first derivatives.
  const double K = 0.8;
  const auto green = bem::make_deep_water_green_exact(K);
  const double step = 1e-4;
  for (const auto& [R, z, zeta] : {std::array<double, 3>{1.3, -0.4, -0.9}, std::array<double, 3>{4.0, -0.1, -0.2},
                                   std::array<double, 3>{0.6, -1.5, -0.3}}) {
    const double Z = z + zeta;
    const bem::DeepWaveDerivatives d = bem::deep_wave_derivatives(K, R, Z, green->evaluate(R, z, zeta));
    auto at = [&](double dR, double dZ) {
      return bem::deep_wave_derivatives(K, R + dR, Z + dZ, green->evaluate(R + dR, z + dZ, zeta));
    };
    const auto r_plus = at(step, 0), r_minus = at(-step, 0), z_plus = at(0, step), z_minus = at(0, -step);
    const bem::WavePart w_rp = green->evaluate(R + step, z, zeta), w_rm = green->evaluate(R - step, z, zeta);
    const bem::WavePart w_zp = green->evaluate(R, z + step, zeta), w_zm = green->evaluate(R, z - step, zeta);
    const double h2 = 2 * step;
    const double scale = std::abs(d.RR) + std::abs(d.ZZ);
    EXPECT_LT(std::abs((w_rp.d_dR - w_rm.d_dR) / h2 - d.RR), 1e-6 * scale) << R;
    EXPECT_LT(std::abs((w_zp.d_dz - w_zm.d_dz) / h2 - d.ZZ), 1e-6 * scale) << R;
    EXPECT_LT(std::abs((w_zp.d_dR - w_zm.d_dR) / h2 - d.RZ), 1e-6 * scale) << R;
    const double scale3 = std::abs(d.RRR) + std::abs(d.ZZZ) + std::abs(d.RRZ);
    EXPECT_LT(std::abs((r_plus.RR - r_minus.RR) / h2 - d.RRR), 1e-5 * scale3) << R;
    EXPECT_LT(std::abs((z_plus.RR - z_minus.RR) / h2 - d.RRZ), 1e-5 * scale3) << R;
    EXPECT_LT(std::abs((r_plus.ZZ - r_minus.ZZ) / h2 - d.RZZ), 1e-5 * scale3) << R;
    EXPECT_LT(std::abs((z_plus.ZZ - z_minus.ZZ) / h2 - d.ZZZ), 1e-5 * scale3) << R;
  }
}

}  // namespace
}  // namespace tethys
