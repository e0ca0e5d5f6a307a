// Expedited SDO client (master side): one transfer at a time, upload (read) or download (write) of a
// 1..4-byte value, with a timeout. On timeout the client sends abort 0x05040000 to the server; a
// server's abort ends the transfer with its code. A response that arrives after its transfer timed out
// (the server was slow, not silent) is recognised by its multiplexer and dropped (counted), so that it
// cannot be taken for the answer to the next request. SdoScript / SdoScriptRunner run a fixed-capacity
// list of reads and writes one after the other (the start-up configuration), repeating a request that
// timed out up to a number of retries, and skipping an optional object the server does not have.
#pragma once

#include <cstddef>
#include <cstdint>

#include "canopen/301/sdo.hpp"
#include "canopen/frame_sink.hpp"

namespace skid::canopen {

enum class SdoDirection : std::uint8_t { kWrite, kRead };

struct SdoRequest {
  std::uint8_t node = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  SdoDirection direction = SdoDirection::kWrite;
  std::uint32_t value = 0;  ///< write: the value
  std::uint8_t size = 0;    ///< write: 1..4; read: expected size 1..4, 0 = any
  /// The object may be absent: an abort 0x06020000 (object) or 0x06090011 (sub-index) skips it.
  bool optional = false;
};

enum class SdoStatus : std::uint8_t {
  kPending = 0,
  kOk,
  kServerAbort,    ///< the server aborted; abort_code holds its code
  kTimeout,        ///< no response in time; the client sent abort 0x05040000
  kProtocolError,  ///< wrong response (specifier, multiplexer or size); the client sent an abort
};

const char* to_string(SdoStatus s);

struct SdoResult {
  SdoRequest request;
  SdoStatus status = SdoStatus::kPending;
  SdoAbortCode abort_code = 0;  ///< received (kServerAbort) or sent (kTimeout, kProtocolError)
  std::uint32_t value = 0;      ///< read: value received (zero-extended)
  std::uint8_t size = 0;        ///< read: size received (0 = not indicated)
  std::uint8_t attempts = 0;    ///< requests sent (1 + the retries after timeouts)
  bool skipped = false;         ///< an optional object the server does not have (status kServerAbort)

  bool ok() const { return status == SdoStatus::kOk; }
};

/// True for the abort codes of an absent object or sub-index (0x06020000, 0x06090011).
bool is_missing_object_abort(SdoAbortCode code);

class SdoClient {
 public:
  void set_timeout_us(std::uint64_t timeout_us) { timeout_us_ = timeout_us; }
  std::uint64_t timeout_us() const { return timeout_us_; }

  /// Sends the request; false (nothing sent) when a transfer is in progress or the request is
  /// invalid (node 1..127, write size 1..4, read size 0..4).
  bool start(const SdoRequest& request, std::uint64_t now_us, FrameSink& sink);

  /// Feeds a received frame; true when it was the response of the transfer in progress.
  bool on_frame(const hal::CanFrame& frame, FrameSink& sink);

  /// Times the transfer out (strictly more than timeout_us after start): sends abort 0x05040000.
  void process(std::uint64_t now_us, FrameSink& sink);

  bool busy() const { return busy_; }
  /// True once a transfer has finished, until the next start().
  bool done() const { return !busy_ && result_.status != SdoStatus::kPending; }
  const SdoResult& result() const { return result_; }
  /// Responses dropped because they answered a transfer that had timed out.
  std::uint32_t late_responses() const { return late_responses_; }

 private:
  void finish(SdoStatus status, SdoAbortCode code);
  void abort(SdoAbortCode code, SdoStatus status, FrameSink& sink);

  std::uint64_t timeout_us_ = 100000;
  bool busy_ = false;
  std::uint64_t started_us_ = 0;
  SdoResult result_;
  // The last transfer that timed out: a response to it may still be on its way.
  bool timed_out_valid_ = false;
  std::uint8_t timed_out_node_ = 0;
  std::uint16_t timed_out_index_ = 0;
  std::uint8_t timed_out_sub_ = 0;
  std::uint32_t late_responses_ = 0;
};

/// A fixed-capacity list of requests with their results. Capacity-erased base; use SdoScript<N>.
class SdoScriptBase {
 public:
  /// A write of `value` in `size` bytes (1..4); a value that does not fit the size (the wire type of the
  /// object) is not added and marks the script out of range (out_of_range(), bad_request()).
  bool add_write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size);
  /// The same for an object the server may lack (SdoRequest::optional).
  bool add_optional_write(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                          std::uint8_t size);
  bool add_read(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint8_t size);
  bool add(const SdoRequest& r);
  void clear() {
    count_ = 0;
    overflow_ = false;
    out_of_range_ = false;
  }
  std::size_t size() const { return count_; }
  std::size_t capacity() const { return capacity_; }
  /// True when an add() failed for lack of room (the script is then incomplete).
  bool overflowed() const { return overflow_; }
  /// True when a write's value did not fit its size (the script is then incomplete); bad_request() is it.
  bool out_of_range() const { return out_of_range_; }
  const SdoRequest& bad_request() const { return bad_; }
  /// Index of the first request of (index, sub) at or after `from`, size() if none.
  std::size_t find(std::uint16_t index, std::uint8_t sub, std::size_t from = 0) const;
  const SdoRequest& request(std::size_t i) const { return requests_[i]; }
  const SdoResult& result(std::size_t i) const { return results_[i]; }
  SdoResult& result(std::size_t i) { return results_[i]; }

 protected:
  SdoScriptBase(SdoRequest* requests, SdoResult* results, std::size_t capacity)
      : requests_(requests), results_(results), capacity_(capacity) {}
  ~SdoScriptBase() = default;

 private:
  static SdoRequest write_request(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value,
                                  std::uint8_t size);
  SdoRequest* requests_;
  SdoResult* results_;
  std::size_t capacity_;
  std::size_t count_ = 0;
  bool overflow_ = false;
  bool out_of_range_ = false;
  SdoRequest bad_;
};

template <std::size_t N>
class SdoScript final : public SdoScriptBase {
 public:
  SdoScript() : SdoScriptBase(requests_, results_, N) {}
  SdoScript(const SdoScript&) = delete;
  SdoScript& operator=(const SdoScript&) = delete;

 private:
  SdoRequest requests_[N] = {};
  SdoResult results_[N] = {};
};

enum class SdoScriptStatus : std::uint8_t { kIdle, kRunning, kDone, kFailed };

/// Runs a script through a client, one request after the other; stops at the first failure. A request
/// that timed out is sent again, up to retries() times (CiA 301 leaves retries to the client; the
/// timed-out transfer was aborted with 0x05040000 first). An optional request that the server answers with
/// "object / sub-index does not exist" is marked skipped and the script goes on.
class SdoScriptRunner {
 public:
  explicit SdoScriptRunner(SdoClient& client) : client_(client) {}

  void set_retries(std::uint8_t retries) { retries_ = retries; }
  std::uint8_t retries() const { return retries_; }
  /// Requests sent again after a timeout, over every script run.
  std::uint32_t retries_used() const { return retries_used_; }

  /// Starts at request `first` (0: the whole script); an empty script (or first >= size) is kDone at
  /// once; an overflowed or out-of-range one kFailed.
  void start(SdoScriptBase& script, std::uint64_t now_us, FrameSink& sink, std::size_t first = 0);
  /// True when the frame was consumed by the client.
  bool on_frame(const hal::CanFrame& frame, std::uint64_t now_us, FrameSink& sink);
  void process(std::uint64_t now_us, FrameSink& sink);

  SdoScriptStatus status() const { return status_; }
  std::size_t current() const { return index_; }  ///< request in progress, or the failed one
  const SdoResult* failed_result() const;

 private:
  void advance(std::uint64_t now_us, FrameSink& sink);
  bool send_current(std::uint64_t now_us, FrameSink& sink);
  SdoClient& client_;
  SdoScriptBase* script_ = nullptr;
  std::size_t index_ = 0;
  SdoScriptStatus status_ = SdoScriptStatus::kIdle;
  std::uint8_t retries_ = 0;
  std::uint8_t attempts_ = 0;  ///< of the current request
  std::uint32_t retries_used_ = 0;
};

}  // namespace skid::canopen
