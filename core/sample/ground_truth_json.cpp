#include "core/sample/ground_truth_json.h"

#include <cmath>
#include <cstdio>

#include "core/mesh/errors.h"
#include "core/sample/atomic_file.h"

namespace meshwire::core {
namespace {

void appendString(std::string& out, const std::string& s) {
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;  // UTF-8 passes through unchanged
    }
  }
  out += '"';
}

void appendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) throw InvalidArgument("ground truth has a non-finite coordinate");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  out += buf;
}

}  // namespace

std::string groundTruthJson(const SampleMesh& sample) {
  const size_t n = sample.features.size();
  if (sample.featureNames.size() != n || sample.featureClosed.size() != n)
    throw InvalidArgument("sample feature names, polylines and closed flags differ in count");
  std::string out = "{\"schema\":1,\"features\":[";
  for (size_t i = 0; i < n; ++i) {
    if (i) out += ',';
    out += "{\"name\":";
    appendString(out, sample.featureNames[i]);
    out += sample.featureClosed[i] ? ",\"closed\":true" : ",\"closed\":false";
    out += ",\"points\":[";
    for (size_t k = 0; k < sample.features[i].size(); ++k) {
      const Vec3& p = sample.features[i][k];
      out += k ? ",[" : "[";
      appendNumber(out, p.x());
      out += ',';
      appendNumber(out, p.y());
      out += ',';
      appendNumber(out, p.z());
      out += ']';
    }
    out += "]}";
  }
  out += "]}";
  return out;
}

void writeGroundTruthJson(const std::string& path, const SampleMesh& sample) {
  const std::string json = groundTruthJson(sample);  // throws before any file is touched
  writeFileAtomically(path, [&](std::FILE* f) {
    std::fwrite(json.data(), 1, json.size(), f);
    std::fputc('\n', f);
  });
}

}  // namespace meshwire::core
