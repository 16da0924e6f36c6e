// Process start-up of both programs: glibc's malloc asked for transparent huge pages, so the
// few large buffers a scan needs (VTK's arrays, Mesa's vertex buffers) fault in 2 MiB at once.
#pragma once

namespace meshwire::app {

// Re-executes this program once with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added (glibc 2.35+:
// malloc then madvises its large mappings MADV_HUGEPAGE). On this machine's VM a 4 KiB page
// fault costs several microseconds: opening the 2.4M-vertex PLY in the GUI went from 7.0 to
// 4.4 s and `info` on its VTP from 1.7 to 0.9 s, peak RSS unchanged. Returns (without
// exec) when the tunable is already set, when MESHWIRE_HUGE_PAGES=0, or if exec fails.
void useHugePageMalloc(char** argv);

}  // namespace meshwire::app
