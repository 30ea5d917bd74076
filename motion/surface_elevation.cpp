// Field-point elevations at any frequency and heading (see the header).
#include "motion/surface_elevation.hpp"

#include "bem/solver.hpp"
#include "motion/interpolation.hpp"
#include "motion/morison.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace tethys::motion {
namespace {

using cdouble = std::complex<double>;

/// The undisturbed elevation e^{−ik(x cos β + y sin β)} (the convention of transfer_functions.hpp).
cdouble incident_elevation(const Vec3& point, double omega, double heading_deg, const bem::Environment& env) {
  const double k = wavenumber(omega, env), b = heading_deg * std::numbers::pi / 180;
  return std::polar(1.0, -k * (point.x() * std::cos(b) + point.y() * std::sin(b)));
}

}  // namespace

SurfaceElevationFrequency surface_elevation_frequency(const bem::FieldPointResult& field, double omega, double g) {
  SurfaceElevationFrequency f;
  f.omega = omega;
  f.diffraction = field.diffraction_elevation;
  f.incident = cdouble(0, -omega / g) * field.incident_potential;
  f.radiation = (omega * omega / g) * field.radiation_potential;
  return f;
}

SurfaceElevations::SurfaceElevations(std::vector<Vec3> points, std::vector<bool> available, std::vector<double> heading_deg,
                                     std::vector<SurfaceElevationFrequency> frequencies, const bem::Environment& environment)
    : points_(std::move(points)),
      available_(std::move(available)),
      heading_deg_(std::move(heading_deg)),
      environment_(environment) {
  if (available_.size() != points_.size()) throw std::invalid_argument("SurfaceElevations: one availability flag per point expected");
  const auto np = static_cast<Eigen::Index>(points_.size()), nh = static_cast<Eigen::Index>(heading_deg_.size());
  for (const SurfaceElevationFrequency& f : frequencies) {
    if (f.diffraction.rows() != np || f.diffraction.cols() != nh || f.incident.rows() != np || f.incident.cols() != nh ||
        f.radiation.rows() != np || f.radiation.cols() != 6) {
      throw std::invalid_argument("SurfaceElevations: field-point matrices of the wrong shape at omega " + std::to_string(f.omega));
    }
  }
  std::sort(frequencies.begin(), frequencies.end(), [](const auto& a, const auto& b) { return a.omega < b.omega; });
  for (std::size_t k = 1; k < frequencies.size(); ++k) {
    if (!(frequencies[k].omega > frequencies[k - 1].omega)) throw std::invalid_argument("SurfaceElevations: repeated frequency");
  }
  for (const SurfaceElevationFrequency& f : frequencies) omega_.push_back(f.omega);
  frequencies_ = std::move(frequencies);
}

cdouble SurfaceElevations::elevation(std::size_t p, double omega, double heading_deg, const Vec6c& xi) const {
  const cdouble incident = incident_elevation(points_[p], omega, heading_deg, environment_);
  if (!available(p)) return incident;
  const auto q = static_cast<Eigen::Index>(p);
  const Bracket w = frequency_bracket(omega_, omega);
  const Bracket h = heading_bracket(heading_deg_, heading_deg, "field-point elevation: ");
  auto ratio = [&](const SurfaceElevationFrequency& f) {
    auto at = [&](std::size_t b) {
      const auto c = static_cast<Eigen::Index>(b);
      return f.diffraction(q, c) / f.incident(q, c);
    };
    return (1 - h.weight) * at(h.lower) + h.weight * at(h.upper);
  };
  const SurfaceElevationFrequency &lo = frequencies_[w.lower], &hi = frequencies_[w.upper];
  const cdouble scattered = (1 - w.weight) * ratio(lo) + w.weight * ratio(hi);
  const Eigen::RowVectorXcd radiated = (1 - w.weight) * lo.radiation.row(q) + w.weight * hi.radiation.row(q);
  return scattered * incident + (radiated * xi)(0, 0);
}

double SurfaceElevations::amplification(std::size_t p, std::size_t f, std::size_t b) const {
  if (!available(p)) return 1.0;
  const auto q = static_cast<Eigen::Index>(p), c = static_cast<Eigen::Index>(b);
  return std::abs(frequencies_[f].diffraction(q, c)) / std::abs(frequencies_[f].incident(q, c));
}

}  // namespace tethys::motion
