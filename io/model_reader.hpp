// Reader of the YAML space-frame model (schema: docs/model_schema.md). Every problem gives one
// tethys::InputError line "FILE:LINE: what is wrong", naming the member or joint.
#pragma once

#include "mesher/spaceframe_model.hpp"

#include <string>

namespace tethys::io {

/// Reads and validates a model file (validate_model included). Unknown keys are errors with a
/// did-you-mean hint; numbers must be numbers; lengths in m, angles in degrees, SI otherwise.
[[nodiscard]] SpaceFrameModel read_model(const std::string& path);

/// The same from text; `source_name` stands for the file name in messages (and the model's
/// default name is its stem).
[[nodiscard]] SpaceFrameModel parse_model(const std::string& text, const std::string& source_name = "model.yaml");

}  // namespace tethys::io
