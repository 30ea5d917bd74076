// WAMIT low-order GDF writer (see gdf_writer.hpp).
#include "io/gdf_writer.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace tethys::io {

void write_gdf(const PanelMesh& mesh, const std::string& path, double ulen, double gravity) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!file) throw InputError(path + ": cannot open the file for writing");
  std::FILE* f = file.get();
  std::fprintf(f, "Tethys panel mesh '%s': %zu panels, low-order, ISX = ISY = 0, units m\n", mesh.name.c_str(),
               mesh.size());
  std::fprintf(f, "%.9g %.9g  ULEN GRAV\n", ulen, gravity);
  std::fprintf(f, "0 0  ISX ISY\n");
  std::fprintf(f, "%zu  NPAN\n", mesh.size());
  for (const Panel& p : mesh.panels) {
    for (int k = 0; k < 4; ++k) {
      // A triangle is a quad with its last vertex repeated (WAMIT's convention).
      const Vec3& v = p.vertices[std::min(k, p.vertex_count - 1)];
      std::fprintf(f, "%.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    }
  }
  if (std::ferror(f) != 0 || std::fflush(f) != 0) throw InputError(path + ": writing the file failed");
}

}  // namespace tethys::io
