// The per-frequency outputs of `tethys solve` beyond A, B and X: mean drift both ways (NAME.8,
// NAME.9), field points (NAME.6p, NAME.5p), for the fixed body and, with --cog, the freely floating
// hydrostatic-equilibrium body; the wave-drift damping once all frequencies are done.
// Header-only: included by the `tethys` program (apps/tethys.cpp) alone.
#pragma once

#include "apps/cli_options.hpp"
#include "bem/results.hpp"
#include "bem/solver.hpp"
#include "bem/surface_velocity.hpp"
#include "io/wamit_writer.hpp"
#include "bem/field_point_response.hpp"
#include "bem/free_floating.hpp"
#include "bem/mean_drift.hpp"
#include "bem/wave_drift_damping.hpp"
#include "io/drift_damping_writer.hpp"
#include "io/field_point_reader.hpp"
#include "mesher/panel_mesh.hpp"

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace tethys::cli {

class SecondOrderOutputs final {
 public:
  /// Reads the field points (InputError for a bad file) and sets up the floating body from
  /// options.cog / options.gyration. `mesh` is the solver's mesh (lid panels are dropped here).
  SecondOrderOutputs(const SolveOptions& options, const PanelMesh& mesh, const bem::Environment& environment,
                     const bem::Hydrostatics& hydrostatics);
  /// One line saying which bodies the drift and field points are for (standard error).
  [[nodiscard]] std::string describe() const;
  /// Fills result's drift, writes NAME.8/.9 and the field-point files of this frequency.
  /// Throws InputError for field points inside the body or too close to it (the first frequency).
  void at_frequency(bem::FrequencyResult& result, const bem::BemSolver& solver, io::WamitWriter& writer);
  /// Writes NAME_drift_damping.csv from the drift of `frequencies` (all of the run); nothing with
  /// fewer than two frequencies. Returns the file written, if any.
  std::optional<std::filesystem::path> finish(const std::vector<bem::FrequencyResult>& frequencies,
                                              const std::filesystem::path& directory, const std::string& name) const;

 private:
  bem::Environment environment_;
  std::vector<double> heading_deg_;
  Vec3 reference_point_;
  PanelMesh hull_;
  bem::SurfaceGradient gradient_;
  std::vector<Vec3> field_points_;
  bool floating_{false};
  Vec3 cog_{Vec3::Zero()}, gyration_{Vec3::Zero()};
  bem::Mat6 mass_{bem::Mat6::Zero()}, stiffness_{bem::Mat6::Zero()};
  double body_mass_{0};
};

inline SecondOrderOutputs::SecondOrderOutputs(const SolveOptions& options, const PanelMesh& mesh,
                                       const bem::Environment& environment, const bem::Hydrostatics& hydrostatics)
    : environment_(environment),
      heading_deg_(options.heading_deg),
      reference_point_(options.reference_point[0], options.reference_point[1], options.reference_point[2]),
      hull_(bem::hull_panels(mesh)),
      gradient_(hull_) {
  if (!options.field_points.empty()) field_points_ = io::read_field_points(options.field_points);
  for (const auto& p : options.field_point_list) field_points_.emplace_back(p[0], p[1], p[2]);
  if (options.cog) {
    floating_ = true;
    cog_ = Vec3((*options.cog)[0], (*options.cog)[1], (*options.cog)[2]);
    if (options.gyration) gyration_ = Vec3((*options.gyration)[0], (*options.gyration)[1], (*options.gyration)[2]);
    const bem::EquilibriumBody body = bem::equilibrium_body(hydrostatics.volume, cog_, gyration_, reference_point_, environment);
    mass_ = body.mass_matrix;
    stiffness_ = hydrostatics.stiffness + body.gravity_stiffness;
    body_mass_ = body.mass;
  }
}

inline std::string SecondOrderOutputs::describe() const {
  std::ostringstream out;
  out << "mean drift (NAME.8 momentum, NAME.9 pressure)";
  if (!field_points_.empty()) out << " and " << field_points_.size() << " field points";
  if (floating_) {
    out << ": freely floating hydrostatic-equilibrium body (mass rho V = " << body_mass_ << " kg, CoG " << cog_.x() << ","
        << cog_.y() << "," << cog_.z() << " m from --cog, radii of gyration " << gyration_.x() << "," << gyration_.y() << ","
        << gyration_.z() << " m), the body held fixed in NAME_fixed.8/.9";
  } else {
    out << ": body held fixed (give --cog for the freely floating body)";
  }
  return out.str();
}

inline void SecondOrderOutputs::at_frequency(bem::FrequencyResult& result, const bem::BemSolver& solver, io::WamitWriter& writer) {
  std::vector<bem::Vec6c> motions;
  if (floating_) motions = bem::free_floating_motions(result, mass_, stiffness_);
  bem::add_mean_drift(result, hull_, gradient_, environment_, heading_deg_, reference_point_, motions);
  writer.write_drift(result);
  if (!field_points_.empty()) {
    const bem::FieldPointResult field = solver.field_points(result, heading_deg_, field_points_);
    writer.write_field_points(bem::field_point_response(field, result.omega, field_points_, environment_, motions));
  }
}

inline std::optional<std::filesystem::path> SecondOrderOutputs::finish(const std::vector<bem::FrequencyResult>& frequencies,
                                                                const std::filesystem::path& directory,
                                                                const std::string& name) const {
  std::vector<double> omega;
  std::vector<std::vector<bem::Vec6>> drift;
  for (const bem::FrequencyResult& r : frequencies) {
    const auto& set = floating_ ? r.drift_momentum.floating : r.drift_momentum.fixed;
    if (set.size() != heading_deg_.size() || !(r.omega > 0)) continue;  // e.g. resumed frequencies without drift
    omega.push_back(r.omega);
    drift.push_back(set);
  }
  if (omega.size() < 2) return std::nullopt;
  const std::filesystem::path file = directory / (name + "_drift_damping.csv");
  io::write_wave_drift_damping(file, omega, heading_deg_, bem::wave_drift_damping(omega, heading_deg_, drift, environment_.g),
                               floating_ ? "floating" : "fixed");
  return file;
}

}  // namespace tethys::cli
