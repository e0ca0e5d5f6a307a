// Real-time set-up of the onboard process (Linux, PREEMPT_RT or not): lock memory, optionally run the
// calling thread under SCHED_FIFO and pin it to CPUs. Called once at start-up, before the control
// loop; never from the loop.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "config/config_error.hpp"

namespace skid::hal {

struct RealtimeConfig {
  bool lock_memory = true;        ///< mlockall(MCL_CURRENT | MCL_FUTURE): no page faults to disk
  std::size_t prefault_stack_bytes = 256 * 1024;  ///< stack touched after locking (0: none)
  int fifo_priority = 0;          ///< SCHED_FIFO priority 1..99 for the calling thread; 0 leaves the policy
  std::vector<int> cpus;          ///< CPU affinity of the calling thread; empty leaves it

  /// Names the offending field and its allowed range (SCHED_FIFO priorities are 1..99 on Linux).
  config::ConfigError check() const;
};

/// Applies the configuration; returns an empty string on success, else what failed and what is
/// needed, e.g. "mlockall(MCL_CURRENT|MCL_FUTURE): Operation not permitted; needs CAP_IPC_LOCK or
/// RLIMIT_MEMLOCK (ulimit -l) unlimited, now 8192 KiB". Stops at the first failure.
std::string apply_realtime(const RealtimeConfig& config);

}  // namespace skid::hal
