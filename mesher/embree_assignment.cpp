// Embree 3 queries behind member_assignment.hpp: a scene of the member solids' triangles, ray
// parity for "inside", a closest-point query for "nearest".
#include "mesher/member_assignment.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

namespace tethys {
namespace {

/// Triangles of a solid's closed polyhedron (side quads split, end polygons fanned), outward.
std::vector<std::array<Vec3, 3>> solid_triangles(const MemberSolid& s) {
  const auto& [e1, e2, e3] = s.frame;
  const std::size_t n = s.section_start.size();
  auto at = [&](const Vec3& origin, const Vec2& q) { return Vec3(origin + q.x() * e2 + q.y() * e3); };
  std::vector<std::array<Vec3, 3>> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t l = (k + 1) % n;
    const Vec3 a = at(s.start, s.section_start[k]), b = at(s.start, s.section_start[l]);
    const Vec3 c = at(s.end, s.section_end[l]), d = at(s.end, s.section_end[k]);
    out.push_back({a, b, c});
    out.push_back({a, c, d});
    if (k > 0 && l > 0) {
      out.push_back({at(s.end, s.section_end[0]), at(s.end, s.section_end[k]), at(s.end, s.section_end[l])});
      out.push_back({at(s.start, s.section_start[0]), at(s.start, s.section_start[l]), at(s.start, s.section_start[k])});
    }
  }
  // Drop the zero-area triangles of an apex.
  out.erase(std::remove_if(out.begin(), out.end(),
                           [](const auto& t) { return (t[1] - t[0]).cross(t[2] - t[0]).squaredNorm() == 0.0; }),
            out.end());
  return out;
}

/// Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct Fit {
  double distance{std::numeric_limits<double>::infinity()};  ///< nearest face [m]
  double score{std::numeric_limits<double>::infinity()};     ///< distance + normal mismatch [m]
};

struct QueryState {
  const std::vector<std::vector<std::array<Vec3, 3>>>* triangles{nullptr};
  AssignmentQuery query;
  std::map<unsigned, Fit> fit;  ///< per geometry (solid) within the radius
};

bool closest_point_callback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<QueryState*>(args->userPtr);
  const auto& t = (*state->triangles)[args->geomID][args->primID];
  const Vec3& p = state->query.point;
  const double d = (closest_on_triangle(p, t[0], t[1], t[2]) - p).norm();
  const Vec3 face_normal = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
  const double mismatch = state->query.normal.isZero() ? 0.0 : (1 - state->query.normal.dot(face_normal)) / 2;
  Fit& fit = state->fit[args->geomID];
  fit.distance = std::min(fit.distance, d);
  fit.score = std::min(fit.score, d + state->query.size * mismatch);
  return false;  // the radius is kept: every solid within reach is wanted
}

using Device = std::unique_ptr<RTCDeviceTy, void (*)(RTCDevice)>;
using Scene = std::unique_ptr<RTCSceneTy, void (*)(RTCScene)>;

}  // namespace

std::vector<MemberId> nearest_members(const std::vector<AssignmentQuery>& queries, const std::vector<MemberSolid>& solids,
                                      const std::vector<double>& reach) {
  std::vector<MemberId> result(queries.size(), MemberId{0});
  if (solids.empty() || queries.empty()) return result;
  Device device(rtcNewDevice(nullptr), &rtcReleaseDevice);
  if (!device) throw std::runtime_error("Embree: cannot create a device");
  Scene scene(rtcNewScene(device.get()), &rtcReleaseScene);
  std::vector<std::vector<std::array<Vec3, 3>>> triangles;
  double size = 1;
  for (const MemberSolid& s : solids) {
    triangles.push_back(solid_triangles(s));
    const auto& tris = triangles.back();
    RTCGeometry geometry = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), 3 * tris.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), tris.size()));
    for (std::size_t k = 0; k < tris.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        for (int x = 0; x < 3; ++x) vertices[9 * k + 3 * c + x] = static_cast<float>(tris[k][c][x]);
        indices[3 * k + c] = static_cast<unsigned>(3 * k + c);
        size = std::max(size, tris[k][c].cwiseAbs().maxCoeff());
      }
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene.get(), geometry, static_cast<unsigned>(triangles.size() - 1));
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene.get());
  double max_reach = 0;
  for (const double r : reach) max_reach = std::max(max_reach, r);
  // An irrational direction, so that rays do not run along the solids' edges and faces.
  const Vec3 direction = Vec3(0.5773, 0.5774, 0.5776).normalized();
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const Vec3& p = queries[i].point;
    // Ray parity per solid: an odd number of crossings means inside.
    std::map<unsigned, int> crossings;
    float t_near = 0.0f;
    for (int hit = 0; hit < 10000; ++hit) {
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      RTCRayHit rh{};
      rh.ray.org_x = static_cast<float>(p.x());
      rh.ray.org_y = static_cast<float>(p.y());
      rh.ray.org_z = static_cast<float>(p.z());
      rh.ray.dir_x = static_cast<float>(direction.x());
      rh.ray.dir_y = static_cast<float>(direction.y());
      rh.ray.dir_z = static_cast<float>(direction.z());
      rh.ray.tnear = t_near;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene.get(), &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
      ++crossings[rh.hit.geomID];
      t_near = rh.ray.tfar + 1e-5f * static_cast<float>(size);
    }
    QueryState state;
    state.triangles = &triangles;
    state.query = queries[i];
    RTCPointQuery query;
    query.x = static_cast<float>(p.x());
    query.y = static_cast<float>(p.y());
    query.z = static_cast<float>(p.z());
    query.radius = static_cast<float>(max_reach + queries[i].size + 1e-5 * size);
    query.time = 0.0f;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(scene.get(), &query, &context, closest_point_callback, &state);
    // Inside members first (the best fit among them), then the best fit within reach.
    double best = std::numeric_limits<double>::infinity();
    bool best_inside = false;
    for (const auto& [geometry, fit] : state.fit) {
      const bool inside = crossings.count(geometry) && crossings[geometry] % 2 == 1;
      if (!inside && fit.distance > reach[geometry]) continue;
      if ((inside && !best_inside) || (inside == best_inside && fit.score < best)) {
        best = fit.score;
        best_inside = inside;
        result[i] = MemberId{solids[geometry].member_id};
      }
    }
    if (result[i].value == 0) {
      for (const auto& [geometry, n] : crossings) {
        if (n % 2 == 1) {
          result[i] = MemberId{solids[geometry].member_id};  // deep inside, beyond every reach
          break;
        }
      }
    }
  }
  return result;
}

}  // namespace tethys
