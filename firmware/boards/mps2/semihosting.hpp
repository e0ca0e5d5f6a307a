// Arm semihosting (Semihosting for AArch32 and AArch64, v2): console output and exit status through
// the debugger or emulator (qemu-system-arm -semihosting-config enable=on,target=native). On M-profile
// the call is BKPT 0xAB with the operation in r0 and its parameter in r1.
#pragma once

#include <cstdint>

namespace skid::board::semihosting {

inline constexpr std::uint32_t kSysWrite0 = 0x04;          ///< SYS_WRITE0: r1 = NUL-terminated string
inline constexpr std::uint32_t kSysExitExtended = 0x20;    ///< SYS_EXIT_EXTENDED: r1 = {reason, subcode}
inline constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;  ///< reason: normal exit, subcode = status

inline std::uint32_t call(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write0(const char* text) { call(kSysWrite0, text); }

/// Ends the emulation; qemu exits with `status` (SYS_EXIT_EXTENDED with ADP_Stopped_ApplicationExit).
[[noreturn]] inline void exit(int status) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace skid::board::semihosting
