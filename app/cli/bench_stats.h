// Statistics and process measurements for `meshwire-cli bench`: medians of repeated
// timings, the process's resident memory (VmRSS, VmHWM) and the peak memory of a child command.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshwire::cli {

// Median of the values (mean of the two middle ones for an even count); 0 for none.
double median(std::vector<double> values);
// The p-th quantile, p in [0, 1], by nearest rank; 0 for none.
double quantile(std::vector<double> values, double p);

// Resident set size now and its high-water mark, from /proc/self/status (0 if unreadable).
int64_t currentRssBytes();
int64_t peakRssBytes();
// Resets the high-water mark to the current RSS (writes 5 to /proc/self/clear_refs, Linux 4.0+),
// so a later peakRssBytes() covers only what ran since. False if the kernel refused.
bool resetPeakRss();

// Reads the whole file and throws the bytes away, so the next timed read finds it in the page
// cache. This machine's kernel runs DAMON's pageout scheme, which drops a file's cached pages
// between the repeats of a load row (fincore showed the 175 MiB VTP gone): a timed run then
// read from disk and the row's ratio measured the disk.
void warmPageCache(const std::string& path);

struct ChildRun {
  int exitCode = -1;        // the child's exit status, or 128 + signal
  int64_t maxRssBytes = 0;  // wait4's ru_maxrss of the child
  double wallMs = 0.0;
};

// Runs argv[0] with its arguments (stdout and stderr to /dev/null) and waits for it. The kernel
// carries the spawning process's own high-water mark into the child's ru_maxrss, so call this
// while this process is still small. Throws std::runtime_error if the spawn fails.
ChildRun runChild(const std::vector<std::string>& argv);

}  // namespace meshwire::cli

namespace meshwire::cli {

// A helper process forked while this one is still small; it spawns the commands it is sent and
// reports their wait4 figures. Needed because a child's ru_maxrss starts at its spawner's own
// high-water mark: spawned directly from a process holding a big mesh, a small command would
// report the big one's peak. Fork it before anything large is allocated (and before threads).
class ChildSpawner {
 public:
  ChildSpawner();
  ~ChildSpawner();
  ChildSpawner(const ChildSpawner&) = delete;
  ChildSpawner& operator=(const ChildSpawner&) = delete;
  // Runs the command in the helper; throws std::runtime_error if the helper is gone.
  ChildRun run(const std::vector<std::string>& argv);
  // The helper's resident size when it was forked: a lower bound of every reported peak.
  int64_t helperRssBytes() const { return helperRss_; }

 private:
  int toHelper_ = -1, fromHelper_ = -1;
  int pid_ = -1;
  int64_t helperRss_ = 0;
};

}  // namespace meshwire::cli
