// RAOs with linearised Morison drag (see rao.hpp, docs/motion_theory.md §10).
#include "motion/rao.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {
namespace {

using Jacobian = Eigen::Matrix<double, 3, 6>;
using Gains = std::vector<Eigen::Matrix2d>;  // one per strip

/// Per-strip data that do not change during the iteration.
struct StripData {
  Jacobian j;                           ///< point displacement per body mode
  Eigen::Matrix<double, 3, 2> q;        ///< normal basis
  Eigen::Vector2d current;              ///< current in the normal plane [m/s]
  double drag_factor{0};
};

double relative_change(const Gains& next, const Gains& old) {
  double diff = 0, size = 0;
  for (std::size_t s = 0; s < next.size(); ++s) {
    diff = std::max(diff, (next[s] - old[s]).norm());
    size = std::max(size, next[s].norm());
  }
  return size > 0 ? diff / size : 0.0;
}

}  // namespace

LinearSystem linear_system(const MotionModel& model, const StaticResult& statics, const bem::Environment& env) {
  LinearSystem s;
  s.mass = rigid_body_mass_matrix(model.mass, model.reference_point) + model.extra_mass;
  s.stiffness = statics.tangent_stiffness;
  s.damping = model.extra_damping;
  s.origin = model.reference_point + statics.pose.translation;
  s.strips = morison_strips(model.morison, statics.pose, model.reference_point, env.rho);
  return s;
}

std::vector<double> with_resonance_frequencies(std::vector<double> omega, const std::vector<double>& natural_periods,
                                               int per_resonance, double half_width, double min_period,
                                               double max_period) {
  const double two_pi = 2 * std::numbers::pi;
  for (double t : natural_periods) {
    if (!std::isfinite(t) || t < min_period || t > max_period || per_resonance < 1) continue;
    const double wn = two_pi / t;
    for (int k = 0; k < per_resonance; ++k) {
      const double x = per_resonance == 1 ? 0.0 : 2.0 * k / (per_resonance - 1) - 1.0;
      omega.push_back(wn * (1 + half_width * x));
    }
  }
  std::sort(omega.begin(), omega.end());
  std::vector<double> unique;
  for (double w : omega) {
    if (unique.empty() || w - unique.back() > 1e-9 * std::abs(w)) unique.push_back(w);
  }
  return unique;
}

RaoResult solve_raos(const LinearSystem& system, const HydroCoefficients& hydro, const bem::Environment& env,
                     const RaoOptions& options) {
  if (options.omega.empty() || options.heading_deg.empty()) {
    throw std::invalid_argument("solve_raos: empty frequency or heading list");
  }
  if (!(options.relaxation > 0 && options.relaxation <= 1)) {
    throw std::invalid_argument("solve_raos: relaxation must be in (0, 1]");
  }
  if (options.drag == DragLinearisationKind::stochastic && !options.spectrum) {
    throw std::invalid_argument("solve_raos: stochastic linearisation needs a spectrum");
  }
  RaoResult result;
  result.omega = with_resonance_frequencies(options.omega, {}, 0);
  if (!(result.omega.front() > 0)) throw std::invalid_argument("solve_raos: frequencies must be positive");
  const std::vector<double>& omega = result.omega;
  const std::size_t nw = omega.size(), ns = system.strips.size();

  // Strip data, and the Morison inertia terms (docs eq. 10.3): A_m = Σ ρ Ca A ℓ Jᵀ P J.
  std::vector<StripData> strips(ns);
  Mat6 morison_added_mass = Mat6::Zero();
  for (std::size_t s = 0; s < ns; ++s) {
    const MorisonStrip& m = system.strips[s];
    strips[s].j = point_jacobian(m.point - system.origin);
    strips[s].q = m.normal_basis;
    strips[s].current = m.normal_basis.transpose() * options.current.velocity(m.point.z());
    strips[s].drag_factor = m.drag_factor;
    const Mat3 p = m.normal_basis * m.normal_basis.transpose();
    morison_added_mass += m.added_mass * strips[s].j.transpose() * p * strips[s].j;
  }
  const bool drag = options.drag != DragLinearisationKind::none && ns > 0;
  const std::vector<double> weights = trapezoid_weights(omega);
  const std::complex<double> i(0, 1);

  for (double heading : options.heading_deg) {
    HeadingRao out;
    out.heading_deg = heading;
    // Undisturbed wave velocity at every strip and frequency, and the frequency-fixed parts of Z, X.
    std::vector<std::vector<Vec3c>> wave(nw, std::vector<Vec3c>(ns));
    std::vector<Mat6c> z0(nw);
    std::vector<Vec6c> x0(nw);
    for (std::size_t k = 0; k < nw; ++k) {
      const double w = omega[k];
      Vec6c xm = Vec6c::Zero();
      for (std::size_t s = 0; s < ns; ++s) {
        wave[k][s] = wave_velocity(system.strips[s].point, w, heading, env);
        const MorisonStrip& m = system.strips[s];
        if (m.inertia_mass > 0) {
          // Morison inertia force ρ(1 + Ca) A ℓ P u̇, u̇ = iω u (undisturbed wave).
          const Mat3 p = m.normal_basis * m.normal_basis.transpose();
          xm += m.inertia_mass * strips[s].j.transpose().cast<std::complex<double>>() *
                (p.cast<std::complex<double>>() * (i * w * wave[k][s]));
        }
      }
      z0[k] = (-w * w * (system.mass + hydro.added_mass(w) + morison_added_mass) + system.stiffness)
                  .cast<std::complex<double>>() +
              i * w * (hydro.radiation_damping(w) + system.damping).cast<std::complex<double>>();
      x0[k] = hydro.excitation(w, heading) + xm;
    }

    // ξ at frequency k for drag gains g (docs eq. 10.4): B_v = Σ c Jᵀ Q K Qᵀ J, X_v = Σ c Jᵀ Q K Qᵀ u_w.
    auto viscous = [&](std::size_t k, const Gains& g, Mat6& b, Vec6c& x) {
      b.setZero();
      x.setZero();
      for (std::size_t s = 0; s < ns; ++s) {
        const Eigen::Matrix<double, 2, 6> qj = strips[s].q.transpose() * strips[s].j;
        b += strips[s].drag_factor * qj.transpose() * g[s] * qj;
        const Eigen::Vector2cd un = strips[s].q.transpose().cast<std::complex<double>>() * wave[k][s];
        x += strips[s].drag_factor * qj.transpose().cast<std::complex<double>>() *
             (g[s].cast<std::complex<double>>() * un);
      }
    };
    auto solve_at = [&](std::size_t k, const Gains& g, Mat6& b) {
      Vec6c xv;
      viscous(k, g, b, xv);
      const Mat6c z = z0[k] + i * omega[k] * b.cast<std::complex<double>>();
      const Vec6c rhs = options.load_factor * (x0[k] + xv);
      return Vec6c(Eigen::FullPivLU<Mat6c>(z).solve(rhs));
    };
    // Relative normal velocity amplitude at strip s: Qᵀ(u_w − iω J ξ).
    auto relative = [&](std::size_t k, std::size_t s, const Vec6c& xi) {
      const Vec3c body = i * omega[k] * (strips[s].j.cast<std::complex<double>>() * xi);
      return Eigen::Vector2cd(strips[s].q.transpose().cast<std::complex<double>>() * (wave[k][s] - body));
    };

    out.rao.assign(nw, Vec6c::Zero());
    out.viscous_damping.assign(nw, Mat6::Zero());
    const Gains none(ns, Eigen::Matrix2d::Zero());

    if (!drag) {
      for (std::size_t k = 0; k < nw; ++k) out.rao[k] = solve_at(k, none, out.viscous_damping[k]);
    } else if (options.drag == DragLinearisationKind::stochastic) {
      // Gains from the covariance of the relative velocity over the sea state (docs eq. 10.5).
      auto gains_for = [&](const std::vector<Vec6c>& xi, std::vector<double>* sigma) {
        Gains g(ns);
        if (sigma) sigma->assign(ns, 0.0);
        for (std::size_t s = 0; s < ns; ++s) {
          Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
          for (std::size_t k = 0; k < nw; ++k) {
            const Eigen::Vector2cd r = relative(k, s, xi[k]);
            cov += weights[k] * options.spectrum(omega[k]) * (r * r.adjoint()).real();
          }
          g[s] = linearise_drag_stochastic(strips[s].current, cov).gain;
          if (sigma) (*sigma)[s] = std::sqrt(cov.trace());
        }
        return g;
      };
      Gains g = gains_for(std::vector<Vec6c>(nw, Vec6c::Zero()), nullptr);  // body fixed to start
      Mat6 b;
      out.converged = false;
      // Under-relaxed fixed point; the factor is halved whenever the change does not shrink (the
      // iteration overshoots or cycles, as for a freely floating body whose drag is its only
      // horizontal damping), down to a twentieth of the given one.
      double relaxation = options.relaxation, previous = std::numeric_limits<double>::infinity();
      for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
        for (std::size_t k = 0; k < nw; ++k) out.rao[k] = solve_at(k, g, b);
        const Gains next = gains_for(out.rao, &out.relative_velocity_sigma);
        out.change = relative_change(next, g);
        if (out.change <= options.tolerance) {
          out.converged = true;
          break;
        }
        if (out.change >= previous) relaxation = std::max(0.5 * relaxation, 0.05 * options.relaxation);
        previous = out.change;
        for (std::size_t s = 0; s < ns; ++s) g[s] += relaxation * (next[s] - g[s]);
      }
      out.iterations = std::min(out.iterations, options.max_iterations);
      for (std::size_t k = 0; k < nw; ++k) out.viscous_damping[k] = b;
    } else {
      // Regular waves: each frequency on its own, for the wave amplitude ζa (docs eq. 10.6).
      const double a = options.regular_wave_amplitude;
      for (std::size_t k = 0; k < nw; ++k) {
        auto gains_for = [&](const Vec6c& xi) {
          Gains g(ns);
          for (std::size_t s = 0; s < ns; ++s) {
            g[s] = linearise_drag_regular(strips[s].current, a * relative(k, s, xi)).gain;
          }
          return g;
        };
        Gains g = gains_for(Vec6c::Zero());
        bool converged = false;
        int it = 1;
        // Under-relaxed as the stochastic iteration above, the factor halved when the change grows.
        double change = 0, relaxation = options.relaxation, previous = std::numeric_limits<double>::infinity();
        for (; it <= options.max_iterations; ++it) {
          out.rao[k] = solve_at(k, g, out.viscous_damping[k]);
          const Gains next = gains_for(out.rao[k]);
          change = relative_change(next, g);
          if (change <= options.tolerance) {
            converged = true;
            break;
          }
          if (change >= previous) relaxation = std::max(0.5 * relaxation, 0.05 * options.relaxation);
          previous = change;
          for (std::size_t s = 0; s < ns; ++s) g[s] += relaxation * (next[s] - g[s]);
        }
        out.iterations = std::max(out.iterations, std::min(it, options.max_iterations));
        out.converged = out.converged && converged;
        out.change = std::max(out.change, change);
      }
    }
    result.headings.push_back(std::move(out));
  }
  return result;
}

}  // namespace tethys::motion
