#include "concurrency/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace toonc {
namespace {

std::atomic<int> g_jobs{0};
thread_local bool t_inside_parallel = false;

}  // namespace

int default_jobs() {
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

void set_default_jobs(int jobs) { g_jobs = std::max(1, jobs); }

int process_jobs() { return g_jobs.load() > 0 ? g_jobs.load() : default_jobs(); }

void parallel_for(size_t n, const std::function<void(size_t)>& body, int jobs) {
  if (jobs <= 0) jobs = process_jobs();
  size_t threads = std::min<size_t>(static_cast<size_t>(jobs), n);
  if (threads <= 1 || t_inside_parallel) {
    for (size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    t_inside_parallel = true;
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;  // stop handing out work
      }
    }
    t_inside_parallel = false;
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace toonc
