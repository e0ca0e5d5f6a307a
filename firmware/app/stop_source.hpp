// Where a loop learns that the run is to stop early (an operator, a signal): polled once per loop iteration,
// so an implementation must be cheap and must not block. skid-fw's reads a flag its SIGINT / SIGTERM handler
// sets (async-signal-safe: the handler only stores to a volatile std::sig_atomic_t).
#pragma once

namespace skid::app {

class StopSource {
 public:
  virtual bool stop_requested() const = 0;

 protected:
  ~StopSource() = default;
};

}  // namespace skid::app
