// A small CSV reader for point lists: comma-separated, no quoting (numbers and plain names
// only), which is what spreadsheets and measuring software export for coordinates.
#include "core/measure/curve_csv.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "core/mesh/errors.h"

namespace meshwire::core {
namespace {

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream stream(line);
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string trim(const std::string& text) {
  size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return text.substr(a, b - a);
}

// "x [model units]" -> "x"; lower case.
std::string columnName(const std::string& header) {
  std::string name = trim(header);
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
    name = name.substr(1, name.size() - 2);
  const size_t cut = name.find_first_of(" [(");
  if (cut != std::string::npos) name = name.substr(0, cut);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

std::optional<double> parseNumber(const std::string& text) {
  const std::string value = trim(text);
  double x = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (value.empty() || error != std::errc() || end != value.data() + value.size() ||
      !std::isfinite(x))
    return std::nullopt;
  return x;
}

}  // namespace

Curve readCurveCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open the file");
  std::string line;
  int lineNo = 0;
  int cx = -1, cy = -1, cz = -1, cf = -1;
  bool haveHeader = false;
  Curve curve;
  std::string lastFeature;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string stripped = trim(line);
    if (stripped.empty() || stripped[0] == '#') continue;
    const std::vector<std::string> cells = splitRow(line);
    const std::string where = path + ":" + std::to_string(lineNo);
    if (!haveHeader) {
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string name = columnName(cells[c]);
        const int index = static_cast<int>(c);
        if (name == "x" && cx < 0) cx = index;
        if (name == "y" && cy < 0) cy = index;
        if (name == "z" && cz < 0) cz = index;
        if ((name == "feature" || name == "feature_id") && cf < 0) cf = index;
      }
      if (cx < 0 || cy < 0 || cz < 0)
        throw InvalidMesh(where + ": the header must name the columns x, y and z");
      haveHeader = true;
      continue;
    }
    const int need = std::max({cx, cy, cz, cf}) + 1;
    if (static_cast<int>(cells.size()) < need)
      throw InvalidMesh(where + ": " + std::to_string(cells.size()) +
                        " values, expected at least " + std::to_string(need));
    Vec3 p;
    const int columns[3] = {cx, cy, cz};
    for (int k = 0; k < 3; ++k) {
      const auto value = parseNumber(cells[static_cast<size_t>(columns[k])]);
      if (!value)
        throw InvalidMesh(where + ": '" + trim(cells[static_cast<size_t>(columns[k])]) +
                          "' is not a finite number");
      p[k] = *value;
    }
    const std::string feature = cf >= 0 ? trim(cells[static_cast<size_t>(cf)]) : std::string();
    if (curve.empty() || feature != lastFeature) curve.emplace_back();
    lastFeature = feature;
    curve.back().push_back(p);
  }
  if (in.bad()) throw IoError(path + ": read error");
  if (!haveHeader) throw InvalidMesh(path + ": no header line (x,y,z)");
  if (curve.empty()) throw InvalidMesh(path + ": no points");
  return curve;
}

}  // namespace meshwire::core
