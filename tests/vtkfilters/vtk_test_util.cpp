// Scratch files for the vtkfilters tests.
#include "tests/vtkfilters/vtk_test_util.h"

#include <unistd.h>

#include <sstream>

namespace meshwire::test {

namespace {
struct ScratchDir {
  std::string path;
  ScratchDir() {
    path = (std::filesystem::temp_directory_path() /
            ("meshwire-vtkfilters-" + std::to_string(getpid())))
               .string();
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
}  // namespace

std::string scratchDir() {
  static ScratchDir dir;
  return dir.path;
}

std::string writeFile(const std::string& name, const std::string& content) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  return path;
}

std::string readFileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string offText(const core::MeshGeometry& g) {
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << g.points.size() << " " << g.triangles.size() << " 0\n";
  for (const auto& p : g.points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : g.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

}  // namespace meshwire::test
