// The adapter from the space-frame model (mesher/spaceframe_model.hpp, as read by io/model_reader)
// to the motion stage's inputs (motion/model.hpp): mass properties, tethers, Morison drag elements.
// It sits in apps/ so that neither mesher nor motion depends on the other.
#pragma once

#include "mesher/spaceframe_mesher.hpp"
#include "motion/model.hpp"

#include <vector>

namespace tethys::cli {

/// The MotionModel of `meshed.expanded` (symmetry expanded, z_offset applied through the member
/// table): mass properties (inertia tensor if given, else radii of gyration), every tether, and one
/// Morison element per member with `morison` coefficients between its load-free ends (drag only for
/// panelled members, whose inertia comes from the BEM; drag and inertia for `kind: morison`
/// members). Drag diameter: the diameter (circular), the mean diameter (cone), the larger of
/// width and height (box). Throws InputError with one line for a model without `mass:` or with a
/// mass lacking both inertia and radii of gyration.
[[nodiscard]] motion::MotionModel to_motion_model(const SpaceFrameMesh& meshed);

}  // namespace tethys::cli
