// Direct (potential) boundary-integral formulation with constant panels and centroid collocation:
//   2π φ(x_i) − Σ_j φ_j ∫_{S_j} ∂G(x_i, ξ)/∂n_ξ dS = − Σ_j (∂φ/∂n)_j ∫_{S_j} G(x_i, ξ) dS
// (Green's second identity with the free-surface Green function; normals out of the body; the
// principal value of the self dipole is 0, the 2π is the jump). Radiation: ∂φ_j/∂n = n_j (unit
// body velocity in mode j); diffraction: φ = φ_I + φ_S with ∂φ_S/∂n = −∂φ_I/∂n. This is the
// formulation of WAMIT's low-order method (Lee & Newman, WAMIT Theory Manual §2); it gives the
// potential, hence the pressure, without the extra differentiation of a source formulation.
//
// Rankine terms (1/r, images) are integrated exactly and built once per mesh; the wave part is
// integrated by Gauss quadrature (9 points when the panel is close to the field point's free-surface
// image, where the wave part is log-singular, else the centroid), rebuilt per frequency. One LU
// (LAPACK zgetrf) serves the 6 radiation modes and all headings.
#include "bem/solver.hpp"

#include "bem/green_function.hpp"
#include "bem/incident_wave.hpp"
#include "bem/rankine.hpp"
#include "mesher/errors.hpp"
#include "mesher/mesh_checks.hpp"

#include <lapacke.h>
#include <omp.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

namespace tethys::bem {
namespace {

constexpr double pi = std::numbers::pi;
using cdouble = std::complex<double>;

// Wave-part quadrature: 3×3 Gauss points when the field point is within this many panel diameters
// of the panel's free-surface image (log singularity of the wave part at r' = 0), else 1 point.
constexpr double near_image_diameters = 3.0;

}  // namespace

struct BemSolver::Impl {
  PanelMesh mesh;
  Environment env;
  SolverOptions options;
  Hydrostatics hydro;
  std::size_t n{0};
  std::vector<PanelEdges> edges, surface_image, seabed_image;
  std::vector<std::vector<QuadraturePoint>> fine_points;   // 3×3 per panel
  std::vector<std::vector<QuadraturePoint>> force_points;  // 2×2 per panel (incident-wave integrals)
  Eigen::Matrix<double, Eigen::Dynamic, 6> normals;        // generalised normals n_j, N × 6
  Eigen::MatrixXd rankine_source, rankine_dipole;          // frequency independent, N × N
  Eigen::MatrixXcd lhs, source;                            // per frequency, allocated once
  std::vector<lapack_int> pivots;

  void build_rankine();
  void build_wave(const WaveGreenFunction& green);
};

void BemSolver::Impl::build_rankine() {
  rankine_source.resize(n, n);
  rankine_dipole.resize(n, n);
  const bool finite = !env.infinite_depth();
#pragma omp parallel for schedule(dynamic, 16)
  for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t>(n); ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = mesh.panels[i].centroid;
      const RankineIntegrals direct = rankine_integrals(edges[j], x);
      const RankineIntegrals image = rankine_integrals(surface_image[j], x);
      double s = direct.source + image.source;
      double d = direct.dipole + image.dipole;
      if (finite) {
        const RankineIntegrals bed = rankine_integrals(seabed_image[j], x);
        s += bed.source;
        d += bed.dipole;
      }
      rankine_source(i, j) = s;
      rankine_dipole(i, j) = d;  // the self term's direct dipole is the principal value 0
    }
  }
}

void BemSolver::Impl::build_wave(const WaveGreenFunction& green) {
#pragma omp parallel for schedule(dynamic, 8)
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) {
    const Vec3& x = mesh.panels[i].centroid;
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = mesh.panels[j];
      const Vec3 image(p.centroid.x(), p.centroid.y(), -p.centroid.z());
      const bool near = (x - image).norm() < near_image_diameters * p.diameter;
      cdouble s = 0, d = 0;
      auto add = [&](const Vec3& xi, double weight) {
        const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
        const double R = std::hypot(dx, dy);
        const WavePart w = green.evaluate(R, x.z(), xi.z());
        s += weight * w.value;
        // n·∇_ξ G: ∂R/∂ξ_h = −(x − ξ)_h / R.
        const double radial = R > 0 ? (p.normal.x() * dx + p.normal.y() * dy) / R : 0.0;
        d += weight * (-w.d_dR * radial + w.d_dzeta * p.normal.z());
      };
      if (near) {
        for (const QuadraturePoint& q : fine_points[j]) add(q.point, q.weight);
      } else {
        add(p.centroid, p.area);
      }
      source(i, j) = rankine_source(i, j) + s;
      lhs(i, j) = -(rankine_dipole(i, j) + d);
    }
    lhs(i, i) += 2 * pi;
  }
}

BemSolver::BemSolver(const PanelMesh& mesh, const Environment& environment, const SolverOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.env = environment;
  s.options = options;
  if (!(environment.rho > 0) || !(environment.g > 0)) throw InputError("density and gravity must be positive");
  if (!(environment.depth > 0)) throw InputError("water depth must be positive (or inf)");
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (mesh.kind[i] == PanelKind::lid) {
      throw InputError("panel " + std::to_string(i + 1) + " is a lid panel: irregular-frequency lids are not supported yet");
    }
  }
  MeshCheckOptions check;
  check.depth = environment.depth;
  (void)check_mesh(mesh, check);  // throws InputError on a mesh that cannot be solved
  s.mesh = mesh;
  s.n = mesh.size();
  s.hydro = compute_hydrostatics(mesh, environment.rho, environment.g, options.reference_point);
  s.normals.resize(s.n, 6);
  for (std::size_t i = 0; i < s.n; ++i) {
    const Panel& p = mesh.panels[i];
    s.edges.push_back(make_panel_edges(p));
    s.surface_image.push_back(make_panel_edges(reflected_panel(p, 0.0)));
    if (!environment.infinite_depth()) s.seabed_image.push_back(make_panel_edges(reflected_panel(p, -environment.depth)));
    s.fine_points.push_back(quadrature_points(p, 3));
    s.force_points.push_back(quadrature_points(p, 2));
    const Vec3 r = p.centroid - options.reference_point;
    const Vec3 m = r.cross(p.normal);
    s.normals.row(i) << p.normal.x(), p.normal.y(), p.normal.z(), m.x(), m.y(), m.z();
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  s.build_rankine();
  s.lhs.resize(s.n, s.n);
  s.source.resize(s.n, s.n);
  s.pivots.resize(s.n);
}

BemSolver::~BemSolver() = default;

const Hydrostatics& BemSolver::hydrostatics() const { return impl_->hydro; }

FrequencyResult BemSolver::solve(double omega, const std::vector<double>& heading_deg) {
  Impl& s = *impl_;
  if (!(omega > 0) || !std::isfinite(omega)) {
    std::ostringstream msg;
    msg << "wave frequency must be positive and finite, got omega = " << omega << " rad/s";
    throw InputError(msg.str());
  }
  const double K = omega * omega / s.env.g;
  const std::unique_ptr<WaveGreenFunction> green =
      s.env.infinite_depth() ? make_deep_water_green(K) : make_finite_depth_green(K, s.env.depth);
  const double k = green->wavenumber();
  s.build_wave(*green);

  const std::size_t nh = heading_deg.size();
  const Eigen::Index n = static_cast<Eigen::Index>(s.n);
  // Right-hand sides: −S σ with σ = n_j (radiation) and −∂φ_I/∂n averaged over the panel (diffraction).
  Eigen::MatrixXcd sigma(n, 6 + static_cast<Eigen::Index>(nh));
  sigma.leftCols(6) = s.normals.cast<cdouble>();
  std::vector<IncidentWave> waves;
  for (double beta : heading_deg) {
    if (!std::isfinite(beta)) throw InputError("wave heading must be finite");
    waves.emplace_back(omega, k, s.env.depth, s.env.g, beta * pi / 180.0);
  }
  Eigen::MatrixXcd incident(n, static_cast<Eigen::Index>(nh));  // ∫ φ_I n_k dS needs φ_I on panels
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = s.mesh.panels[i];
    for (std::size_t b = 0; b < nh; ++b) {
      cdouble dn = 0;
      for (const QuadraturePoint& q : s.force_points[i]) dn += q.weight * waves[b].velocity(q.point).dot(p.normal.cast<cdouble>());
      sigma(i, 6 + static_cast<Eigen::Index>(b)) = -dn / p.area;
    }
  }
  Eigen::MatrixXcd rhs = -(s.source * sigma);

  lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, reinterpret_cast<lapack_complex_double*>(s.lhs.data()), n,
                                   s.pivots.data());
  if (info != 0) throw std::runtime_error("BEM influence matrix is singular at omega = " + std::to_string(omega));
  info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(rhs.cols()),
                        reinterpret_cast<const lapack_complex_double*>(s.lhs.data()), n, s.pivots.data(),
                        reinterpret_cast<lapack_complex_double*>(rhs.data()), n);
  if (info != 0) throw std::runtime_error("LU back-substitution failed");

  FrequencyResult out;
  out.omega = omega;
  out.wavenumber = k;
  const double rho = s.env.rho;
  const cdouble iwr(0, omega * rho);
  // ∫ φ_j n_k dS with constant φ per panel: W = diag(area) · normals.
  Eigen::Matrix<double, Eigen::Dynamic, 6> weighted_normals = s.normals;
  for (Eigen::Index i = 0; i < n; ++i) weighted_normals.row(i) *= s.mesh.panels[i].area;
  const Eigen::Matrix<cdouble, 6, Eigen::Dynamic> integrals = weighted_normals.transpose().cast<cdouble>() * rhs;
  // F_k = −∫ p n_k dS, p = −iωρ φ: radiation force −(iωA + B)U gives A = −ρ Re∫φ_j n_k, B = ωρ Im∫φ_j n_k.
  for (int kk = 0; kk < 6; ++kk) {
    for (int j = 0; j < 6; ++j) {
      out.added_mass(kk, j) = -rho * integrals(kk, j).real();
      out.radiation_damping(kk, j) = omega * rho * integrals(kk, j).imag();
    }
  }
  out.radiation_potential = rhs.leftCols(6);
  out.diffraction_potential.resize(n, static_cast<Eigen::Index>(nh));
  for (std::size_t b = 0; b < nh; ++b) {
    const Eigen::Index col = 6 + static_cast<Eigen::Index>(b);
    Vec6c fk = Vec6c::Zero(), haskind = Vec6c::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Panel& p = s.mesh.panels[i];
      cdouble phi_i = 0;  // ∫ φ_I dS over the panel and its moment arm, by 2×2 Gauss points
      Eigen::Matrix<cdouble, 6, 1> nk_phi = Eigen::Matrix<cdouble, 6, 1>::Zero();
      for (const QuadraturePoint& q : s.force_points[i]) {
        const cdouble phi = waves[b].potential(q.point) * q.weight;
        phi_i += phi;
        const Vec3 m = (q.point - s.options.reference_point).cross(p.normal);
        nk_phi.head<3>() += phi * p.normal.cast<cdouble>();
        nk_phi.tail<3>() += phi * m.cast<cdouble>();
      }
      fk += nk_phi;
      // Haskind: X_k = iωρ ∫ (φ_I n_k − φ_k ∂φ_I/∂n) dS, ∂φ_I/∂n = −σ_diffraction.
      for (int kk = 0; kk < 6; ++kk) haskind(kk) += nk_phi(kk) + rhs(i, kk) * sigma(i, col) * p.area;
      out.diffraction_potential(i, static_cast<Eigen::Index>(b)) = phi_i / p.area + rhs(i, col);
    }
    Vec6c scattered;
    for (int kk = 0; kk < 6; ++kk) scattered(kk) = integrals(kk, col);
    out.froude_krylov.push_back(iwr * fk);
    out.excitation_diffraction.push_back(iwr * (fk + scattered));
    out.excitation_haskind.push_back(iwr * haskind);
  }
  return out;
}

HydroDatabase solve_frequencies(const PanelMesh& mesh, const Environment& environment, const std::vector<double>& omega,
                                const std::vector<double>& heading_deg, const SolverOptions& options,
                                const std::function<void(const FrequencyResult&)>& on_frequency) {
  BemSolver solver(mesh, environment, options);
  HydroDatabase db;
  db.name = mesh.name;
  db.environment = environment;
  db.reference_point = options.reference_point;
  db.heading_deg = heading_deg;
  db.hydrostatics = solver.hydrostatics();
  for (double w : omega) {
    db.frequencies.push_back(solver.solve(w, heading_deg));
    if (on_frequency) on_frequency(db.frequencies.back());
  }
  return db;
}

}  // namespace tethys::bem
