// Second-moment correction of the one-point (centroid) rule for the deep-water wave part on far
// panels. For a smooth f over a flat panel with area centroid c (first moments zero),
//   ∫ f dS = A f(c) + ½ M : ∇∇f(c) + O(d⁴ ∇⁴f),   M = ∫ (ξ − c)(ξ − c)ᵀ dS,
// the third moments vanishing for a parallelogram (and being small for the mesher's panels). The
// single layer needs the Hessian of G_wave in ξ and the double layer n·∇_ξ G_wave its third
// derivatives. In deep water they cost no kernel call: G_wave(R, Z), Z = z + ζ, obeys
//   ∂G/∂Z = K G + 2K/ρ,   ρ = √(R² + Z²) the distance to the free-surface image
// (G = 2K f − 2πiK e^{−Y}J0 with ∂f/∂Y = −f − 1/r, green_function.hpp), and Laplace's equation
//   G_RR + G_R/R + G_ZZ = 0,
// so every derivative up to third order follows from G and ∂G/∂R (bem/influence_matrices.cpp
// applies it to every pair; tests/wave_quadrature_test.cpp measures what it buys).
#pragma once

#include "bem/green_function.hpp"
#include "mesher/panel_mesh.hpp"

#include <cmath>
#include <complex>

namespace tethys::bem {

/// M = ∫_panel (ξ − c)(ξ − c)ᵀ dS about the area centroid c, global axes [m⁴].
struct PanelSecondMoments {
  double xx{0}, xy{0}, yy{0}, xz{0}, yz{0}, zz{0};
};

/// Exact for a flat polygon (fan of triangles from vertex 0).
[[nodiscard]] PanelSecondMoments panel_second_moments(const Panel& panel);

/// Derivatives of the deep-water wave part in (R, Z) up to third order at one point, from G, ∂G/∂R
/// and ∂G/∂Z; the 1/R factors of the horizontal Laplacian kept as products so that R → 0 (a field
/// point above or below the centroid) has its limit.
struct DeepWaveDerivatives {
  std::complex<double> R_over_R;    ///< G_R / R
  std::complex<double> RR, RZ, ZZ;  ///< second derivatives
  std::complex<double> RZ_over_R;   ///< G_RZ / R
  std::complex<double> c3;          ///< (G_RR − G_R/R) / R
  std::complex<double> RRR, RRZ, RZZ, ZZZ;
};

/// K [1/m]; R, Z = z + ζ [m] with ρ > 0; w the kernel's value at (R, z, ζ).
[[nodiscard]] inline DeepWaveDerivatives deep_wave_derivatives(double K, double R, double Z, const WavePart& w) {
  using cd = std::complex<double>;
  const double rho2 = R * R + Z * Z, rho = std::sqrt(rho2);
  const double i3 = 1.0 / (rho * rho2), i5 = i3 / rho2;
  const double K2 = 2 * K;
  // 1/ρ and its derivatives (harmonic: s_RR + s_R/R + s_ZZ = 0).
  const double sZ = -Z * i3, sRR = -i3 + 3 * R * R * i5, sRZ = 3 * R * Z * i5, sZZ = -i3 + 3 * Z * Z * i5;
  const double sR_over_R = -i3;
  DeepWaveDerivatives d;
  const cd GZ = w.d_dzeta;
  d.ZZ = K * GZ + K2 * sZ;
  // On the axis (R ≪ ρ) G_R/R tends to G_RR, and Laplace gives both as −G_ZZ/2.
  const bool axis = R <= 1e-6 * rho;
  d.R_over_R = axis ? cd(-0.5 * d.ZZ) : w.d_dR / R;
  d.RR = -d.ZZ - d.R_over_R;
  d.RZ = K * w.d_dR - K2 * R * i3;
  d.RZ_over_R = K * d.R_over_R + K2 * sR_over_R;
  d.c3 = axis ? cd(0.0) : (d.RR - d.R_over_R) / R;
  d.RZZ = K * d.RZ + K2 * sRZ;
  d.ZZZ = K * d.ZZ + K2 * sZZ;
  d.RRZ = K * d.RR + K2 * sRR;
  d.RRR = -d.RZZ - d.c3;
  return d;
}

/// The correction ½ M : ∇∇ of the single layer (`source`) and of the double layer n·∇_ξ G
/// (`dipole`) for a panel with moments `m` and unit normal (nx, ny, nz), centroid a horizontal
/// distance R from the field point in the unit direction (ex, ey) = (c − x)_h / R (any unit
/// vector when R = 0).
inline void add_second_moment_terms(const DeepWaveDerivatives& g, double ex, double ey, const PanelSecondMoments& m,
                                    double nx, double ny, double nz, std::complex<double>& source,
                                    std::complex<double>& dipole) {
  const double Mex = m.xx * ex + m.xy * ey, Mey = m.xy * ex + m.yy * ey;
  const double m_ee = ex * Mex + ey * Mey;          // eᵀ M_h e
  const double tr = m.xx + m.yy;                    // trace of the horizontal block
  const double m_e = m.xz * ex + m.yz * ey;         // (M_hz)·e
  const double n_e = nx * ex + ny * ey;             // n_h·e
  const double q = nx * Mex + ny * Mey;             // n_hᵀ M_h e
  const double m_n = m.xz * nx + m.yz * ny;         // (M_hz)·n_h
  source += 0.5 * (g.RR * m_ee + g.R_over_R * (tr - m_ee) + 2.0 * m_e * g.RZ + m.zz * g.ZZ);
  // Σ M_ab n_c ∂a∂b∂c G, with ∂a∂b∂c G = G_RRR e_a e_b e_c + c3 (P_ac e_b + P_bc e_a + P_ab e_c)
  // horizontally (P = I − e eᵀ), ∂a∂b∂ζ G = G_RRZ e_a e_b + G_RZ/R P_ab and ∂a∂ζ∂ζ G = G_RZZ e_a.
  dipole += 0.5 * (g.RRR * (m_ee * n_e) + g.c3 * (2 * q - 3 * n_e * m_ee + n_e * tr) +
                   2.0 * (g.RRZ * (m_e * n_e) + g.RZ_over_R * (m_n - m_e * n_e)) + g.RZZ * (m.zz * n_e) +
                   nz * (g.RRZ * m_ee + g.RZ_over_R * (tr - m_ee) + 2.0 * m_e * g.RZZ + m.zz * g.ZZZ));
}

}  // namespace tethys::bem
