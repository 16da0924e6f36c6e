// Shared test fixtures: analytic meshes and on-demand extraction of CGAL's sample meshes.
#include "tests/support/test_meshes.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <utility>

namespace meshwire::test {

using core::MeshGeometry;
using core::Vec3;

MeshGeometry icosphere(double radius, int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  MeshGeometry g;
  g.points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  g.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      g.points.push_back((g.points[a] + g.points[b]) / 2.0);
      int id = static_cast<int>(g.points.size()) - 1;
      midpoint.emplace(key, id);
      return id;
    };
    std::vector<core::Triangle> next;
    for (auto [a, b, c] : g.triangles) {
      int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    g.triangles = std::move(next);
  }
  for (auto& p : g.points) p = p.normalized() * radius;
  return g;
}

MeshGeometry cube(double size, int n) {
  MeshGeometry g;
  std::map<std::tuple<long, long, long>, int> ids;
  auto vertex = [&](const Vec3& p) {
    auto key = std::make_tuple(std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
                               std::lround(p.z() * 1e6));
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    g.points.push_back(p);
    int id = static_cast<int>(g.points.size()) - 1;
    ids.emplace(key, id);
    return id;
  };
  // Each face: origin o, in-plane axes u, v with u x v pointing outward.
  struct Face { Vec3 o, u, v; };
  const Face faces[6] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
                         {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                         {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (const Face& f : faces) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        auto at = [&](int a, int b) {
          return vertex(size * (f.o + f.u * (double(a) / n) + f.v * (double(b) / n)));
        };
        int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
        g.triangles.push_back({p00, p10, p11});
        g.triangles.push_back({p00, p11, p01});
      }
    }
  }
  return g;
}

MeshGeometry grid(int nx, int ny, bool alternate) {
  MeshGeometry g;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) g.points.emplace_back(i, j, 0.0);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (alternate && (i + j) % 2) {
        g.triangles.push_back({a, b, d});
        g.triangles.push_back({b, c, d});
      } else {
        g.triangles.push_back({a, b, c});
        g.triangles.push_back({a, c, d});
      }
    }
  }
  return g;
}

MeshGeometry fan(int k, double r, double centreHeight) {
  MeshGeometry g;
  g.points.emplace_back(0.0, 0.0, centreHeight);
  for (int i = 0; i < k; ++i) {
    double a = 2.0 * M_PI * i / k;
    g.points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  for (int i = 0; i < k; ++i) g.triangles.push_back({0, 1 + i, 1 + (i + 1) % k});
  return g;
}

std::string cgalMesh(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
  const fs::path dir = MESHWIRE_CGAL_DATA_DIR;
  const fs::path file = dir / "data" / "meshes" / name;
  if (fs::exists(file)) return file.string();
  if (!fs::exists(archive)) return {};
  fs::create_directories(dir);
  std::string cmd = "tar -xzf " + archive.string() + " -C " + dir.string() + " data/meshes/" +
                    name + " 2>/dev/null";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(file)) return {};
  return file.string();
}

}  // namespace meshwire::test
