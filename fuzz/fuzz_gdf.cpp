// libFuzzer target: io::read_gdf (WAMIT low-order GDF) and check_mesh on arbitrary bytes.
#include "fuzz_mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tethys::fuzz::run_reader(data, size, ".gdf", [](const std::string& path) { return tethys::io::read_gdf(path); });
}
