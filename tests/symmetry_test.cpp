// Planes of symmetry: the 2- and 4-way split solves must give the full-mesh results (they are the
// same linear algebra reordered, so agreement is to rounding, 1e-9 relative), for any heading and
// any reference point; asymmetric meshes are refused with the panel named.
#include "bem/solver.hpp"
#include "mesher/errors.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

namespace {

using namespace tethys;

double relative_difference(const bem::FrequencyResult& a, const bem::FrequencyResult& b) {
  double err = (a.added_mass - b.added_mass).cwiseAbs().maxCoeff() / a.added_mass.cwiseAbs().maxCoeff();
  err = std::max(err, (a.radiation_damping - b.radiation_damping).cwiseAbs().maxCoeff() / a.radiation_damping.cwiseAbs().maxCoeff());
  for (std::size_t h = 0; h < a.excitation_diffraction.size(); ++h) {
    err = std::max(err, (a.excitation_diffraction[h] - b.excitation_diffraction[h]).cwiseAbs().maxCoeff() /
                            a.excitation_diffraction[h].cwiseAbs().maxCoeff());
  }
  return err;
}

TEST(Symmetry, SplitSolvesEqualFullSolve) {
  const PanelMesh mesh = make_vertical_cylinder(1.0, 1.2, 32, 8, 4, true);
  bem::Environment env;
  for (const double depth : {std::numeric_limits<double>::infinity(), 3.0}) {
    env.depth = depth;
    bem::SolverOptions full;
    full.symmetry = bem::SymmetryPlanes{false, false};
    full.reference_point = Vec3(0.2, -0.1, -0.3);
    bem::BemSolver reference(mesh, env, full);
    const bem::FrequencyResult r = reference.solve(1.4, {0.0, 30.0, 90.0});
    for (const bem::SymmetryPlanes planes : {bem::SymmetryPlanes{true, false}, bem::SymmetryPlanes{false, true}, bem::SymmetryPlanes{true, true}}) {
      bem::SolverOptions options = full;
      options.symmetry = planes;
      bem::BemSolver solver(mesh, env, options);
      EXPECT_EQ(solver.symmetry_order(), (planes.x ? 2 : 1) * (planes.y ? 2 : 1));
      const bem::FrequencyResult s = solver.solve(1.4, {0.0, 30.0, 90.0});
      EXPECT_LT(relative_difference(r, s), 1e-9) << "planes x " << planes.x << " y " << planes.y << " depth " << depth;
    }
  }
}

TEST(Symmetry, AsymmetricMeshIsRefusedNamingThePanel) {
  PanelMesh mesh = make_vertical_cylinder(1.0, 1.2, 32, 8, 4, true);
  for (auto& v : mesh.panels[5].vertices) v.x() += 0.01;  // break the mirror image of one panel
  mesh.panels[5] = make_panel({mesh.panels[5].vertices.begin(), mesh.panels[5].vertices.begin() + mesh.panels[5].vertex_count});
  bem::SolverOptions options;
  options.symmetry = bem::SymmetryPlanes{true, true};
  try {
    bem::BemSolver solver(mesh, bem::Environment{}, options);
    FAIL() << "an asymmetric mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no mirror image"), std::string::npos) << e.what();
  }
}

}  // namespace
