// Shared by the libFuzzer targets (docs/fuzzing.md): the input cut into CAN frames and operations, and the
// check that aborts the run (a finding) when an invariant of the code under test does not hold.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "hal/can_frame.hpp"

namespace skid::fuzz {

/// A finding: prints what broke and aborts, so that libFuzzer saves the input.
#define SKID_FUZZ_CHECK(cond)                                                            \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "fuzz invariant failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__); \
      std::abort();                                                                      \
    }                                                                                    \
  } while (0)

/// Frame records of kRecordBytes: [op][id: 4 bytes, little endian][dlc][data: 8 bytes]. op's low bits set the
/// flags (bit 0 extended, bit 1 remote, bit 2 error); its top three bits choose an operation where a target
/// has several (op >> 5). The identifier is masked to 11 or 29 bits, the DLC taken modulo 9 (SocketCAN
/// delivers 0..8), so that every record is a frame the bus could deliver.
inline constexpr std::size_t kRecordBytes = 14;

struct Record {
  std::uint8_t op = 0;  ///< op >> 5
  hal::CanFrame frame;
  std::uint32_t raw_id = 0;  ///< the four id bytes as given (a time step, a count)
};

class RecordReader {
 public:
  RecordReader(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}

  bool next(Record& r) {
    if (n_ < kRecordBytes) return false;
    const std::uint8_t op = p_[0];
    r.raw_id = static_cast<std::uint32_t>(p_[1]) | static_cast<std::uint32_t>(p_[2]) << 8 |
               static_cast<std::uint32_t>(p_[3]) << 16 | static_cast<std::uint32_t>(p_[4]) << 24;
    r.op = static_cast<std::uint8_t>(op >> 5);
    hal::CanFrame f;
    const bool extended = (op & 1u) != 0;
    f.id = r.raw_id & (extended ? hal::CanFrame::kExtendedMask : hal::CanFrame::kStandardMask);
    if (extended) f.id |= hal::CanFrame::kExtendedFlag;
    if ((op & 2u) != 0) f.id |= hal::CanFrame::kRemoteFlag;
    if ((op & 4u) != 0) f.id |= hal::CanFrame::kErrorFlag;
    f.dlc = static_cast<std::uint8_t>(p_[5] % 9);
    for (int i = 0; i < 8; ++i) f.data[i] = p_[6 + i];
    r.frame = f;
    p_ += kRecordBytes;
    n_ -= kRecordBytes;
    return true;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

}  // namespace skid::fuzz
