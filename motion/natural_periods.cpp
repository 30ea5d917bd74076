// Natural periods with frequency-dependent added mass (see natural_periods.hpp).
#include "motion/natural_periods.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace tethys::motion {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// The six eigenpairs of (M + A)⁻¹ C, assigned to the dofs; modes[d] belongs to dof d.
std::array<NaturalMode, 6> solve_assigned(const Mat6& total_mass, const Mat6& stiffness) {
  const Eigen::FullPivLU<Mat6> lu(total_mass);
  if (!lu.isInvertible()) throw std::invalid_argument("natural_periods: M + A is singular");
  const Mat6 n = lu.solve(stiffness);
  const Eigen::EigenSolver<Mat6> es(n);
  double scale = 0;
  for (int i = 0; i < 6; ++i) scale = std::max(scale, std::abs(n(i, i)));
  std::array<NaturalMode, 6> pairs;
  for (int j = 0; j < 6; ++j) {
    NaturalMode& m = pairs[j];
    const double lambda = es.eigenvalues()(j).real();
    m.period = lambda > 1e-12 * scale && lambda > 0 ? 2 * std::numbers::pi / std::sqrt(lambda) : inf;
    Eigen::Matrix<std::complex<double>, 6, 1> v = es.eigenvectors().col(j);
    int big = 0;
    v.cwiseAbs().maxCoeff(&big);
    v /= v(big);
    m.shape = v.real();
    const Vec6 mv = total_mass * m.shape;
    Vec6 e = m.shape.cwiseProduct(mv).cwiseAbs();
    const double sum = e.sum();
    m.energy_fraction = sum > 0 ? Vec6(e / sum) : e;
  }
  // One-to-one assignment maximising the summed energy fractions (6! = 720 permutations).
  std::array<int, 6> perm, best;
  std::iota(perm.begin(), perm.end(), 0);
  best = perm;
  double best_score = -1;
  do {
    double score = 0;
    for (int d = 0; d < 6; ++d) score += pairs[perm[d]].energy_fraction(d);
    if (score > best_score) best_score = score, best = perm;
  } while (std::next_permutation(perm.begin(), perm.end()));
  std::array<NaturalMode, 6> modes;
  for (int d = 0; d < 6; ++d) {
    modes[d] = pairs[best[d]];
    modes[d].dof = d;
  }
  return modes;
}

}  // namespace

NaturalPeriods natural_periods(const Mat6& mass, const Mat6& stiffness,
                               const std::function<Mat6(double omega)>& added_mass,
                               const NaturalPeriodOptions& options) {
  const double two_pi = 2 * std::numbers::pi;
  // Seed 000: "first done for the added mass [at] an arbitrary period of 15 sec".
  const std::array<NaturalMode, 6> first = solve_assigned(mass + added_mass(two_pi / options.start_period), stiffness);
  NaturalPeriods result;
  for (int d = 0; d < 6; ++d) {
    // "... then repeated for each of the 6 degrees of freedom, each time for the added mass
    // corresponding to the eigenvalue found": a fixed-point iteration on this mode's period.
    NaturalMode mode = first[d];
    mode.iterations = 1;
    mode.converged = !std::isfinite(mode.period);
    while (!mode.converged && mode.iterations < options.max_iterations) {
      const double period = mode.period;
      NaturalMode next = solve_assigned(mass + added_mass(two_pi / period), stiffness)[d];
      next.iterations = mode.iterations + 1;
      next.converged = !std::isfinite(next.period) || std::abs(next.period - period) <= options.tolerance * period;
      mode = next;
    }
    result.modes[d] = mode;
  }
  return result;
}

}  // namespace tethys::motion
