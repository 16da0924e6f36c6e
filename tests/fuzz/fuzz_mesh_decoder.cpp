// Byte layout of the algorithm fuzzer's meshes; see fuzz_mesh_decoder.h.
#include "tests/fuzz/fuzz_mesh_decoder.h"

#include <algorithm>

namespace meshwire::fuzz {
namespace {

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }
  size_t left() const { return size_ - pos_; }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace

FuzzCase decodeFuzzCase(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  FuzzCase c;
  const int nv = 3 + in.next() % 40;
  const uint8_t o[6] = {in.next(), in.next(), in.next(), in.next(), in.next(), in.next()};
  const int nseeds = 2 + in.next() % 4;
  c.fields.curvature.kind = static_cast<core::CurvatureKind>(o[0] % 5);
  c.fields.blur.mode = static_cast<core::BlurMode>(o[1] % 3);
  c.fields.blur.rings = 1 + (o[1] >> 4) % 3;
  c.fields.cost.mode = static_cast<core::CostMode>(o[2] % 3);
  c.fields.cost.threshold = (o[2] >> 4) / 15.0;
  c.request.method = static_cast<core::WrapMethod>(o[3] % 3);
  c.request.closed = (o[3] >> 2) & 1;
  c.request.snap = (o[3] >> 3) & 1;
  c.request.cursorMode = c.request.method == core::WrapMethod::Livelane && ((o[3] >> 4) & 1);
  c.request.smooth.mode = static_cast<core::SmoothMode>(o[4] % 3);
  if ((o[4] >> 2) & 1) c.request.smooth.sampleSpacing = 0.05 + (o[4] >> 3) / 8.0;
  c.request.snapOptions.strategy = static_cast<core::SnapStrategy>(o[5] % 3);
  c.request.snapOptions.hops = 1 + (o[5] >> 2) % 4;
  if ((o[5] >> 4) & 1) c.request.snapOptions.radiusEdges = 0.5 + (o[5] >> 5);
  c.request.windowRadius = ((o[5] >> 6) & 1) ? 0.0 : 0.5 + (o[5] >> 7);

  // Coordinates on a 1/4 lattice in [-4, 4): coincident points and collinear triples are common.
  c.geometry.points.resize(static_cast<size_t>(nv));
  for (auto& p : c.geometry.points)
    for (int k = 0; k < 3; ++k) p[k] = (static_cast<int>(in.next() % 32) - 16) / 4.0;
  for (int i = 0; i < nseeds; ++i) c.vertices.push_back(in.next() % nv);
  const int nops = in.next() % 16;
  for (int i = 0; i < nops; ++i) c.liveOps.push_back(in.next());
  while (in.left() >= 3) {
    core::Triangle t{in.next() % nv, in.next() % nv, in.next() % nv};
    // core::Mesh rejects a repeated index (the readers drop such faces before it).
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    c.geometry.triangles.push_back(t);
  }
  return c;
}

}  // namespace meshwire::fuzz
