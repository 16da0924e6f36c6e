// The one re-exec that turns glibc's huge-page malloc on (see the header for the measurement).
#include "app/huge_page_malloc.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace meshwire::app {

void useHugePageMalloc(char** argv) {
  const char* off = std::getenv("MESHWIRE_HUGE_PAGES");
  if (off != nullptr && std::strcmp(off, "0") == 0) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  // Present already (set by us before the exec, or by the user): never exec twice.
  if (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) return;
  std::string value = tunables != nullptr && *tunables != '\0' ? std::string(tunables) + ":" : "";
  value += "glibc.malloc.hugetlb=1";
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed (no /proc, say). Run on with the default malloc.
}

}  // namespace meshwire::app
