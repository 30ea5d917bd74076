// NetCDF-4 output of a BEM run laid out like Capytaine's xarray dataset (capytaine.io.xarray,
// assemble_dataset + save_dataset_as_netcdf), so `xarray.open_dataset("NAME.nc")` users, WEC-Sim's
// readCAPYTAINE and BEMRosetta can use it as they use a Capytaine file.
//
// Dimensions: omega, wave_direction (when there are headings), radiating_dof = influenced_dof = 6,
// complex = 2, space_coordinate = 3. Variables (SI, dimensional, about the reference point):
//   omega(omega) [rad/s], ascending; non-index coordinates period, wavenumber, wavelength (omega)
//   wave_direction(wave_direction) [rad], direction of propagation (Tethys's heading in radians)
//   radiating_dof, influenced_dof: strings Surge Sway Heave Roll Pitch Yaw;  complex: "re" "im"
//   rho, g, water_depth (inf = deep water), body_name: scalar coordinates; rotation_center(space_coordinate)
//   added_mass, radiation_damping (omega, radiating_dof, influenced_dof)
//   excitation_force, diffraction_force, Froude_Krylov_force (complex, omega, wave_direction, influenced_dof)
//   excitation_force_haskind (same dims; Tethys's addition, the Haskind-relation excitation)
//   hydrostatic_stiffness (influenced_dof, radiating_dof); displaced_volume, center_of_buoyancy
//   when the hydrostatics are known (volume > 0).
//   drift_force_far_field, drift_force_near_field (motion_condition, omega, wave_direction,
//   influenced_dof): mean drift per unit wave amplitude squared [N/m², N m/m²], real, as NAME.8
//   (momentum; heave, roll, pitch NaN) and NAME.9 (pressure); motion_condition = "fixed" "free"
//   (NaN for a condition not solved); written when the database has drift. Not a Capytaine variable
//   (Capytaine's dataset has no drift); the names say which of its two estimates each is.
// With NetCdfMembers (tethys solve MODEL.yaml), the hybrid step's coefficients, the numbers of
// members_A/B/X.csv, members_morison.csv and moment_corrections.csv:
//   member(member): the model's member ids (int, ascending; 0 = panels of no member), with
//   member_name and member_kind ("panels", or "morison" for Morison-only members, which are not
//   part of the BEM totals) as coordinates; segment(segment) = 0..max-1; member_axis = e1 e2 e3
//   member_added_mass, member_radiation_damping (omega, member, radiating_dof, influenced_dof)
//   member_excitation_force (complex, omega, wave_direction, member, influenced_dof)
//   segment_added_mass, segment_radiation_damping (omega, member, segment, radiating_dof, influenced_dof)
//   segment_excitation_force (complex, omega, wave_direction, member, segment, influenced_dof)
//   morison_ca, morison_added_mass_per_length, morison_damping_per_length
//   (omega, member, segment, member_axis); morison_cm, morison_force_per_length
//   (complex, omega, wave_direction, member, segment, member_axis)
//   moment_correction_added_mass, moment_correction_radiation_damping (omega, member, segment,
//   radiating_dof, space_coordinate); moment_correction_excitation (complex, omega,
//   wave_direction, member, segment, space_coordinate)
//   segment_axis_start, segment_axis_end, moment_correction_point (member, segment,
//   space_coordinate); segment_length, segment_displaced_volume (member, segment);
//   member_frame (member, space_coordinate, member_axis): e1, e2, e3 as columns.
// Index mapping and time convention as for the body's variables; a member with fewer segments, a
// segment without a Morison form, and the frequencies the member data lack are NaN.
// The same values are global attributes rho, g, water_depth, body_name.
//
// Index mapping. Tethys's A(i, j) is the force in mode i due to a unit motion in mode j (row =
// force, column = motion, as WAMIT's A_ij). Capytaine's added_mass[ω, radiating_dof = j,
// influenced_dof = i] is that same number: the force on influenced_dof due to the motion of
// radiating_dof. So added_mass[k][j][i] = A(i, j) for frequency k (the transpose in position, the
// same entry by name); likewise B. hydrostatic_stiffness[influenced_dof = i][radiating_dof = j] =
// C(i, j). Capytaine up to 2.x orders the dimensions (omega, radiating_dof, influenced_dof), as
// here; Capytaine 3.0 (2026) transposed them to (omega, influenced_dof, radiating_dof). Access by
// name (`ds.added_mass.sel(radiating_dof="Pitch", influenced_dof="Surge")`) reads the same
// entry in both.
//
// Complex values: an extra leading dimension `complex` (labels re, im), as Capytaine's
// separate_complex_values stores them. By default they are in Capytaine's time convention
// x(t) = Re{X e^{-iωt}}, i.e. the complex conjugates of Tethys's and WAMIT's e^{+iωt} amplitudes
// (Capytaine docs, "Conventions": F_e = conj(F_e,WAMIT); WEC-Sim negates the imaginary parts
// when it reads Capytaine files). The global attribute time_convention says which was written.
// Capytaine's split: excitation_force = Froude_Krylov_force + diffraction_force, with
// diffraction_force the scattered-wave part alone (Tethys's excitation_diffraction − froude_krylov).
//
// Frequencies: the database's, sorted by ω, plus ω = 0 and ω = ∞ rows when the database has the
// added-mass limits (damping 0 there; excitation NaN, as in a Capytaine dataset where no
// diffraction problem was solved). A value that was not computed (an empty excitation vector) is
// NaN (the variables' _FillValue). A variable nothing was computed for is left out.
#pragma once

#include "bem/results.hpp"
#include "hybrid/member_axes.hpp"
#include "hybrid/member_shares.hpp"
#include "hybrid/morison_form.hpp"

#include <filesystem>
#include <vector>

namespace tethys::io {

struct NetCdfOptions {
  /// true: complex values in Capytaine's e^{-iωt} convention (conjugated); false: Tethys's e^{+iωt}.
  bool capytaine_time_convention{true};
};

/// The hybrid step's results of a run, as members_*.csv and moment_corrections.csv get them
/// (apps/hybrid_recorder): SI, about the body reference point, per unit wave amplitude, e^{iωt}.
struct NetCdfMembers {
  std::vector<hybrid::MemberAxis> axes;  ///< the model's members: names, kinds, frames
  struct Frequency {
    hybrid::MemberFrequencyShares shares;               ///< lumping groups, per member and segment
    std::vector<hybrid::MorisonForm> forms;             ///< per segment with an axis
    std::vector<hybrid::MomentCorrection> corrections;  ///< per group
  };
  /// Any order; each matched to the database frequency of the same ω (to 1e-9 relative).
  std::vector<Frequency> frequencies;
};

/// Writes `database` to `file` (NetCDF-4/HDF5), first as FILE.tmp, then renamed over FILE, so a
/// reader never sees a half-written file; with `members`, the member variables too. Throws
/// tethys::InputError when the file cannot be created, std::invalid_argument for data that cannot
/// be laid out (two frequencies with the same ω, excitation or drift vectors of another length than
/// heading_deg, member data at an ω the database lacks or twice, a member segment twice at one ω),
/// std::runtime_error when the NetCDF library fails.
void write_netcdf(const std::filesystem::path& file, const bem::HydroDatabase& database,
                  const NetCdfOptions& options = {}, const NetCdfMembers* members = nullptr);

}  // namespace tethys::io
