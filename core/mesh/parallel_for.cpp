// Worker count for parallelFor: hardware threads unless MESHWIRE_THREADS says otherwise
// (tests compare one and two threads for identical results).
#include "core/mesh/parallel_for.h"

#include <cstdlib>

namespace meshwire::core {

int workerCount() {
  if (const char* env = std::getenv("MESHWIRE_THREADS")) {
    const int n = std::atoi(env);
    if (n >= 1) return n;
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace meshwire::core
