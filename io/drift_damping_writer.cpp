// Wave-drift damping CSV (see the header; layout in docs/file_formats.md).
#include "io/drift_damping_writer.hpp"

#include "mesher/errors.hpp"

#include <cstdio>
#include <fstream>

namespace tethys::io {

void write_wave_drift_damping(const std::filesystem::path& file, const std::vector<double>& omega,
                              const std::vector<double>& heading_deg,
                              const std::vector<std::vector<bem::DriftDampingMatrix>>& damping, const std::string& body) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw InputError("cannot create " + file.string());
  out << "omega,heading_deg,i,j,damping,body\n";
  const int modes[3] = {1, 2, 6};
  char line[160];
  for (std::size_t f = 0; f < damping.size() && f < omega.size(); ++f) {
    for (std::size_t b = 0; b < damping[f].size() && b < heading_deg.size(); ++b) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 2; ++j) {
          std::snprintf(line, sizeof line, "%.9g,%.9g,%d,%d,%.9g,%s\n", omega[f], heading_deg[b], modes[i], j + 1,
                        damping[f][b](i, j), body.c_str());
          out << line;
        }
      }
    }
  }
  out.flush();
  if (!out) throw InputError("writing " + file.string() + " failed");
}

}  // namespace tethys::io
