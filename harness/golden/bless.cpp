// Blessing: runs the oracle tier over the catalogue and writes the goldens (harness/golden/golden.h).
// Cases are independent, so they run on N worker threads (2 by default: the CI machines' cores),
// the longest-running first is not known in advance, so each thread takes the next case in order.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "harness/golden/golden.h"
#include "harness/case/parser.h"

namespace ff {
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int bless_cases(const BlessOptions& a) {
  const std::vector<std::string>& files = a.files;
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> next{0};
  std::atomic<int> failed{0}, written{0}, skipped{0};
  std::mutex printMutex;
  size_t done = 0;
  auto work = [&] {
    for (size_t i; (i = next++) < files.size();) {
      const auto c0 = std::chrono::steady_clock::now();
      std::string status;
      try {
        Scene s = parse_case_file(files[i]);
        std::optional<Golden> old;
        if (a.staleOnly) {
          try {
            old = load_golden(a.root, s);
          } catch (const std::exception&) {
            old.reset();
          }
        }
        if (old && !golden_is_stale(*old, s)) {
          status = "fresh, kept";
          ++skipped;
        } else {
          RefOptions opt;
          opt.tier = a.tier;
          write_golden(a.root, s, run_reference(s, opt), a.tier);
          status = s.name;
          ++written;
        }
      } catch (const std::exception& e) {
        status = std::string("FAILED: ") + e.what();
        ++failed;
      }
      std::lock_guard<std::mutex> lock(printMutex);
      ++done;
      std::printf("[%4zu/%zu] %6.2f s  %s  (%s)\n", done, files.size(), seconds_since(c0), status.c_str(),
                  files[i].c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(a.jobs, int(std::max<size_t>(files.size(), 1))); ++j) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  std::printf("bless: %d written, %d kept, %d failed, %zu cases, tier %s, %d jobs, %.1f s total\n", written.load(),
              skipped.load(), failed.load(), files.size(), std::string(tier_name(a.tier)).c_str(), a.jobs,
              seconds_since(t0));
  return failed.load();
}

}  // namespace ff
