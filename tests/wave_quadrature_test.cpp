// The near/far switch of the wave part's panel quadrature (bem/influence_matrices.hpp): with the
// default switch distance and near rule, A, B and the diffraction excitation X stay within 1e-3
// relative of a reference that integrates every pair with the 4 × 4 Gauss rule, also with the
// switch moved out to twice the distance. Measured (216 panels): 1.7e-4 (K a 0.3) and 4.6e-4
// (K a 2) at 3 diameters, 2.1e-4 and 5.8e-4 at 6: the centroid rule on the far pairs is what
// remains (near order 3 or 4 gives the same to 3 digits), and it falls only slowly with the
// switch distance; the 1e-4 needs a better far rule (e.g. a second-moment correction).
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace tethys {
namespace {

// Below the constant-panel discretisation error itself (0.1-0.6% from Hulme at 1024 panels,
// tests/hemisphere_test.cpp), so the quadrature switch is not what limits the coefficients.
constexpr double tolerance = 1e-3;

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
    std::printf("K a %.1f: A, B, X from the all-pairs 4x4 rule: %.1e at %.1f diameters (order %d), %.1e at %.1f, %.1e at %.1f\n",
                Ka, at_default, chosen.near_distance, chosen.near_order, moved_out, 2 * chosen.near_distance, moved_in,
                0.5 * chosen.near_distance);
    EXPECT_LT(at_default, tolerance) << "K a " << Ka;
    EXPECT_LT(moved_out, tolerance) << "K a " << Ka;
  }
}

}  // namespace
}  // namespace tethys
