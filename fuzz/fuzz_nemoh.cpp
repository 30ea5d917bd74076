// libFuzzer target: io::read_nemoh (NEMOH .dat mesh) and check_mesh on arbitrary bytes.
#include "fuzz_mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tethys::fuzz::run_reader(data, size, ".dat", [](const std::string& path) { return tethys::io::read_nemoh(path); });
}
