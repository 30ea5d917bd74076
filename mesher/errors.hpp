// Typed exceptions for bad input: each message names the file, line, panel or member at fault.
#pragma once

#include <stdexcept>
#include <string>

namespace tethys {

/// Bad user input (file content, flags, model values). The message is one line, ready for stderr.
class InputError final : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tethys
