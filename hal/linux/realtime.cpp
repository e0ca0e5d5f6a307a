#include "hal/linux/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace skid::hal {

namespace {

std::string rlimit_text(int resource, const char* unit_div_name, unsigned long long div) {
  rlimit rl{};
  if (getrlimit(resource, &rl) != 0) return "unknown";
  if (rl.rlim_cur == RLIM_INFINITY) return "unlimited";
  return std::to_string(static_cast<unsigned long long>(rl.rlim_cur) / div) + unit_div_name;
}

// Touches the stack so that its pages are resident (and, after mlockall, locked) before the loop.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) {
  constexpr std::size_t kChunk = 4096;
  unsigned char page[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 64) page[i] = 0;
  asm volatile("" : : "r"(page) : "memory");  // keep the writes
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
}

}  // namespace

config::ConfigError RealtimeConfig::check() const {
  if (fifo_priority != 0 && (fifo_priority < sched_get_priority_min(SCHED_FIFO) ||
                             fifo_priority > sched_get_priority_max(SCHED_FIFO)))
    return {"fifo_priority", "0 (leave the policy) or 1..99 (SCHED_FIFO)"};
  const long ncpu = sysconf(_SC_NPROCESSORS_CONF);
  for (int cpu : cpus)
    if (cpu < 0 || cpu >= CPU_SETSIZE || (ncpu > 0 && cpu >= ncpu))
      return {"cpus", "each 0..(configured CPUs - 1)"};
  if (prefault_stack_bytes > 64u * 1024u * 1024u) return {"prefault_stack_bytes", "0..64 MiB"};
  return {};
}

std::string apply_realtime(const RealtimeConfig& config) {
  if (const config::ConfigError e = config.check(); !e.ok())
    return std::string("real-time configuration: ") + e.field + ": allowed " + e.allowed;

  if (config.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
      const int err = errno;
      std::string msg = std::string("mlockall(MCL_CURRENT|MCL_FUTURE): ") + std::strerror(err);
      if (err == EPERM || err == ENOMEM)
        msg += "; needs CAP_IPC_LOCK or RLIMIT_MEMLOCK (ulimit -l, limits.conf memlock) large enough, now " +
               rlimit_text(RLIMIT_MEMLOCK, " KiB", 1024);
      return msg;
    }
    if (config.prefault_stack_bytes > 0) prefault_stack(config.prefault_stack_bytes);
  }

  if (!config.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu : config.cpus) CPU_SET(cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (err != 0) {
      std::string msg = std::string("pthread_setaffinity_np: ") + std::strerror(err);
      if (err == EINVAL) msg += "; the CPUs are offline or outside this process's cpuset (cgroup, taskset)";
      if (err == EPERM) msg += "; needs CAP_SYS_NICE to change another thread's affinity";
      return msg;
    }
  }

  if (config.fifo_priority != 0) {
    sched_param sp{};
    sp.sched_priority = config.fifo_priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (err != 0) {
      std::string msg = "pthread_setschedparam(SCHED_FIFO, " + std::to_string(config.fifo_priority) +
                        "): " + std::strerror(err);
      if (err == EPERM)
        msg += "; needs CAP_SYS_NICE or RLIMIT_RTPRIO (ulimit -r, limits.conf rtprio) >= " +
               std::to_string(config.fifo_priority) + ", now " + rlimit_text(RLIMIT_RTPRIO, "", 1) +
               "; under cgroup v1 the group also needs cpu.rt_runtime_us > 0";
      return msg;
    }
  }
  return {};
}

}  // namespace skid::hal
