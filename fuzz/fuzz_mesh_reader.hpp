// Shared body of the mesh-reader fuzz targets: the input bytes become a file, the reader and the
// pre-flight mesh checks run on it, and anything but a clean tethys::InputError is a finding
// (libFuzzer reports an escaping exception, a crash or a sanitizer error, and keeps the input).
#pragma once

#include "io/mesh_readers.hpp"
#include "mesher/errors.hpp"
#include "mesher/mesh_checks.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace tethys::fuzz {

/// Writes `data` to a per-process scratch file with `extension` and runs `read` and check_mesh on it.
template <typename Reader>
int run_reader(const std::uint8_t* data, std::size_t size, const char* extension, Reader read) {
  static const std::string path = "/tmp/tethys_fuzz_" + std::to_string(getpid()) + extension;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return 0;
  std::fwrite(data, 1, size, file);
  std::fclose(file);
  try {
    const io::MeshFile mesh = read(path);
    MeshCheckOptions options;
    options.depth = 50.0;  // the sea-bed check too
    (void)check_mesh(mesh.mesh, options);
  } catch (const InputError&) {
    // the expected answer to bad input
  }
  return 0;
}

}  // namespace tethys::fuzz
