// The rigid-body inertia part of the member loads (hybrid/inertia_loads): a uniform rod's mass
// matrix against the textbook entries, its d'Alembert load against a direct integration along the
// rod, the joint lumping against the body sum, and, end to end through `tethys analyse` on a
// freely floating column whose whole mass is in its member, the balance every structural engineer
// checks first: the nodal hydrodynamic plus inertia loads equal the hydrostatic restoring C ξ.
#include "hybrid/inertia_loads.hpp"
#include "hybrid/member_loads.hpp"
#include "io/wamit_reader.hpp"
#include "run_binary.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace tethys;
using cdouble = std::complex<double>;
using Vec6c = bem::Vec6c;
using Vec3c = Eigen::Vector3cd;

hybrid::MemberAxis rod(int id, const Vec3& a, const Vec3& b, double mass_per_length) {
  hybrid::MemberAxis axis;
  axis.id = id;
  axis.end_a = a;
  axis.end_b = b;
  // Joints beyond the load-free ends, as for a member whose ends run into other members.
  axis.joint_a_position = a - 0.2 * (b - a);
  axis.joint_b_position = b + 0.1 * (b - a);
  axis.joint_a = "J" + std::to_string(id) + "a";
  axis.joint_b = "J" + std::to_string(id) + "b";
  axis.mass_per_length = mass_per_length;
  return axis;
}

/// a × b for complex vectors by components (no conjugation).
Vec3c cross(const Vec3c& a, const Vec3c& b) {
  return Vec3c(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

Vec6c some_motion() {
  Vec6c xi;
  xi << cdouble(0.3, 0.1), cdouble(-0.1, 0.2), cdouble(0.05, -0.02), cdouble(0.004, 0.002), cdouble(-0.003, 0.001),
      cdouble(0.001, -0.002);
  return xi;
}

// The mass matrix of a uniform rod about a point off it: mass m, first moments m c, and the
// inertia tensor Σ m_k (|x|² I − x xᵀ) of point masses at the 3-point Gauss–Legendre nodes
// (exact for the quadratic integrand), in the textbook layout (Newman 1977, eq. 6.162 ff.).
TEST(MemberInertia, RodMassMatrixMatchesTheTextbookEntries) {
  const Vec3 a(1.0, -2.0, -8.0), b(4.0, 2.0, 3.0), ref(0.5, 0.3, -1.0);
  const double mu = 250.0, length = (b - a).norm(), m = mu * length;
  const hybrid::Mat6 M = hybrid::line_mass_matrix(rod(1, a, b, mu), ref);
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = 0.5 * (a + b) + 0.5 * nodes[k] * (b - a) - ref;
    inertia += 0.5 * weights[k] * m * (x.squaredNorm() * Eigen::Matrix3d::Identity() - x * x.transpose());
  }
  const Vec3 c = 0.5 * (a + b) - ref;
  const double scale = m * (b - a).squaredNorm();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(M(i, i), m, 1e-12 * m);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(M(3 + i, 3 + j), inertia(i, j), 1e-12 * scale) << i << j;
  }
  const double xg = c.x(), yg = c.y(), zg = c.z();
  const double coupling[3][3] = {{0, m * zg, -m * yg}, {-m * zg, 0, m * xg}, {m * yg, -m * xg, 0}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(M(i, 3 + j), coupling[i][j], 1e-12 * m * length) << i << j;
      EXPECT_NEAR(M(3 + j, i), coupling[i][j], 1e-12 * m * length) << i << j;
    }
  }
  EXPECT_EQ(hybrid::line_mass_matrix(rod(2, a, b, 0.0), ref), hybrid::Mat6::Zero());
}

// The d'Alembert load −∫ μ a ds with a = −ω² (ξ_t + ξ_r × (x − r₀)) integrated directly at
// Gauss points (exact: the integrand is linear, its moment quadratic): force, moment about the
// centre, and that moment normal to the rod; and ω² M ξ about the reference point.
TEST(MemberInertia, LoadMatchesTheDirectIntegralAlongTheRod) {
  const Vec3 a(-3.0, 1.0, -20.0), b(2.0, 5.0, -2.0), ref(0.0, 0.0, -4.0);
  const double mu = 900.0, omega = 0.8;
  const hybrid::MemberAxis axis = rod(3, a, b, mu);
  const Vec6c xi = some_motion();
  const hybrid::InertiaLoad load = hybrid::inertia_load(axis, omega, xi, ref);
  const Vec3 centre = 0.5 * (a + b);
  const double length = (b - a).norm();
  Vec3c force = Vec3c::Zero(), moment = Vec3c::Zero();
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  for (int k = 0; k < 3; ++k) {
    const Vec3 x = centre + 0.5 * nodes[k] * (b - a);
    const Vec3c arm = (x - ref).cast<cdouble>();
    const Vec3c acceleration = -omega * omega * (Vec3c(xi.head<3>()) + cross(xi.tail<3>(), arm));
    const Vec3c df = -0.5 * weights[k] * length * mu * acceleration;
    force += df;
    moment += cross((x - centre).cast<cdouble>(), df);
  }
  EXPECT_LT((load.force - force).norm(), 1e-12 * force.norm());
  EXPECT_LT((load.moment - moment).norm(), 1e-12 * moment.norm());
  EXPECT_GT(moment.norm(), 0.0);
  const Vec3 e = (b - a).normalized();
  EXPECT_LT(std::abs((e.cast<cdouble>().transpose() * load.moment)(0)), 1e-12 * moment.norm());
  EXPECT_TRUE(load.centre.isApprox(centre));
  // About the reference point: ω² M ξ.
  const Vec6c expected = omega * omega * hybrid::line_mass_matrix(axis, ref).cast<cdouble>() * xi;
  Vec6c about_ref;
  about_ref << load.force, load.moment + cross((centre - ref).cast<cdouble>(), load.force);
  EXPECT_LT((about_ref - expected).norm(), 1e-12 * expected.norm());
}

// Joint lumping: a member with a hydrodynamic row and a dry one without (its row is added at its
// centre of mass); a member without mass adds nothing. Σ joints = ω² Σ M_m ξ, Σ members likewise,
// and the hydrodynamic columns are left as they were.
TEST(MemberInertia, JointsSumToTheMembersRigidBodyLoad) {
  const Vec3 ref(0.0, 0.0, -1.0);
  const std::vector<hybrid::MemberAxis> axes{rod(1, Vec3(0, 0, -10), Vec3(0, 0, 2), 3000.0),
                                             rod(2, Vec3(-5, 0, 4), Vec3(5, 1, 4), 500.0),
                                             rod(3, Vec3(0, -5, -9), Vec3(0, 5, -9), 0.0)};
  hybrid::FrequencyLoads loads;
  loads.omega = 1.1;
  hybrid::MemberLoad wet;
  wet.member = 1;
  wet.point = Vec3(0, 0, -5);
  wet.force = Vec3c(cdouble(1, 2), 0, 0);
  loads.members.push_back(wet);
  const Vec6c xi = some_motion();
  hybrid::add_inertia_loads(loads, axes, xi, ref);
  ASSERT_EQ(loads.members.size(), 2u);
  EXPECT_EQ(loads.members[1].member, 2);
  EXPECT_TRUE(loads.members[1].point.isApprox(Vec3(0, 0.5, 4)));
  EXPECT_EQ(loads.members[0].force, wet.force);
  EXPECT_EQ(loads.joints.size(), 4u);  // two end joints each for members 1 and 2, none for 3
  const hybrid::Mat6 M = hybrid::line_mass_matrix(axes[0], ref) + hybrid::line_mass_matrix(axes[1], ref);
  const Vec6c expected = loads.omega * loads.omega * M.cast<cdouble>() * xi;
  const Vec6c joints = hybrid::joint_inertia_total(loads, ref);
  EXPECT_LT((joints - expected).norm(), 1e-12 * expected.norm());
  Vec6c members = Vec6c::Zero();
  for (const hybrid::MemberLoad& m : loads.members) {
    members.head<3>() += m.inertia_force;
    members.tail<3>() += m.inertia_moment + cross((m.point - ref).cast<cdouble>(), m.inertia_force);
  }
  EXPECT_LT((members - expected).norm(), 1e-12 * expected.norm());
  EXPECT_EQ(hybrid::joint_total(loads, ref), Vec6c::Zero());  // no hydrodynamic joint loads were given
  EXPECT_NEAR(hybrid::member_mass(axes), 3000.0 * 12 + 500.0 * std::sqrt(101.0), 1e-9);
}

// End to end: a freely floating column (diameter 1.5 m, 12 panels around, draft 1.5 m, freeboard 0.1 m, no
// drag, no tethers) whose mass is all in its member (mass_per_length, the model's mass
// properties those of the same rod). The motion equation [−ω²(M + A) − iωB + C] ξ = X then says
// that the nodal loads of member_loads/joints_heading_0.csv — hydrodynamic plus inertia — add up
// to C ξ about the reference point, C = NAME.hst plus the weight's −m g z_G in roll and pitch, ξ
// from raos.csv. Both files print 10 digits of terms that cancel (in surge, where C has no term,
// the hydrodynamic and inertia loads cancel entirely): the balance holds to 1e-5 of C ξ (measured
// 7e-7 at most); a missing or misplaced inertia term leaves a residual of order one.
TEST(MemberInertia, FloatingColumnNodalLoadsBalanceTheRestoring) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tethys_member_inertia_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // About the displacement (a 12-sided section of area 3 R² = 1.6875 m² for R = 0.75, draft 1.5 m), the centre
  // of gravity low enough for positive pitch stiffness; the balance holds whatever the mass.
  const double rho = 1025.0, g = 9.80665, length = 1.6, mass = rho * 2.53125, mu = mass / length, zg = -0.7;
  const double k_pitch = length / std::sqrt(12.0);
  std::ofstream(dir / "column.yaml")
      << "name: column\n"
         "environment: {rho: 1025, g: 9.80665}\n"
         "joints:\n"
         "  - {id: keel, x: 0, y: 0, z: -1.5}\n"
         "  - {id: top,  x: 0, y: 0, z: 0.1}\n"
         "members:\n"
         "  - id: 1\n"
         "    name: column\n"
         "    joints: [keel, top]\n"
         "    section: {shape: circular, diameter: 1.5}\n"
         "    ends: [closed, open]\n"
         "    mass_per_length: "
      << mu
      << "\n"
         "    panelling: {circumferential: 12, target_length: 0.5, surface_length: 0.3, growth: 1.3}\n"
         "mass:\n"
         "  mass: "
      << mass << "\n  centre_of_gravity: [0, 0, " << zg << "]\n  radii_of_gyration: [" << k_pitch << ", " << k_pitch
      << ", 0.7]\n"
         "solve:\n"
         "  omega: [0.8, 1.6, 2.4]\n"
         "  headings_deg: [0]\n";
  const fs::path out = dir / "out";
  const auto run = tethys::testing::run_binary({"analyse", (dir / "column.yaml").string(), "--out", out.string(), "--threads", "1"},
                                       {}, 120);
  ASSERT_TRUE(run.exited()) << run.how() << "\n" << run.error;
  ASSERT_EQ(run.exit_status, 0) << run.error;
  // The log says how much of the model's mass the members carry: here all of it.
  const std::string said = "member loads: the members' mass_per_length gives ";
  const std::size_t at = run.error.find(said);
  ASSERT_NE(at, std::string::npos) << run.error;
  std::istringstream line(run.error.substr(at + said.size()));
  std::string members_t, t, of, the, models, model_t;
  line >> members_t >> t >> of >> the >> models >> model_t;
  EXPECT_EQ(members_t, model_t) << run.error;

  // analyse's NAME.nc carries the member coefficients too (io/netcdf_writer).
  int nc = -1, var = -1;
  ASSERT_EQ(nc_open((out / "column.nc").c_str(), NC_NOWRITE, &nc), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(nc, "member_added_mass", &var), NC_NOERR);
  EXPECT_EQ(nc_inq_varid(nc, "morison_ca", &var), NC_NOERR);
  nc_close(nc);

  io::WamitScales scales;
  bem::Mat6 C = io::read_wamit_hydrostatics(out / "column.hst", scales);
  C(3, 3) += -mass * g * zg;
  C(4, 4) += -mass * g * zg;

  std::map<double, Vec6c> raos;
  for (const auto& row : tethys::testing::read_csv(out / "raos.csv")) {
    raos[std::stod(row[0])](std::stoi(row[2]) - 1) = cdouble(std::stod(row[3]), std::stod(row[4]));
  }
  std::map<double, Vec6c> nodal;
  const auto joints = tethys::testing::read_csv(out / "member_loads" / "joints_heading_0.csv");
  ASSERT_EQ(joints.size(), 3u * 2u);  // 3 frequencies × the two end joints
  for (const auto& row : joints) {
    ASSERT_EQ(row.size(), 29u);
    const double omega = std::stod(row[0]);
    const Vec3 p(std::stod(row[2]), std::stod(row[3]), std::stod(row[4]));
    Vec3c f, m;
    for (int k = 0; k < 3; ++k) {
      f(k) = cdouble(std::stod(row[5 + 2 * k]), std::stod(row[6 + 2 * k])) +
             cdouble(std::stod(row[17 + 2 * k]), std::stod(row[18 + 2 * k]));
      m(k) = cdouble(std::stod(row[11 + 2 * k]), std::stod(row[12 + 2 * k])) +
             cdouble(std::stod(row[23 + 2 * k]), std::stod(row[24 + 2 * k]));
    }
    Vec6c& total = nodal.try_emplace(omega, Vec6c::Zero()).first->second;
    total.head<3>() += f;
    total.tail<3>() += m + cross(p.cast<cdouble>(), f);
  }
  ASSERT_EQ(nodal.size(), 3u);
  for (const auto& [omega, total] : nodal) {
    ASSERT_TRUE(raos.count(omega)) << omega;
    const Vec6c restoring = C.cast<cdouble>() * raos[omega];
    // Force and moment scales of the load (the moment arm of the member is its length).
    const double scale = restoring.head<3>().norm() + restoring.tail<3>().norm() / length;
    std::printf("omega %.2f: |C xi| %.4g, nodal residual %.3g (force) %.3g (moment)\n", omega, scale,
                (total - restoring).head<3>().norm(), (total - restoring).tail<3>().norm());
    EXPECT_LT((total - restoring).head<3>().norm(), 1e-5 * scale) << omega;
    EXPECT_LT((total - restoring).tail<3>().norm(), 1e-5 * scale * length) << omega;
    // The inertia part is not trivially small: heave and surge accelerate the whole mass.
    EXPECT_GT(std::abs(raos[omega](0)) + std::abs(raos[omega](2)), 0.05) << omega;
  }
  fs::remove_all(dir);
}

}  // namespace
