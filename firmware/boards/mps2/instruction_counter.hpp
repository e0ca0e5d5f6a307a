// Instruction counting on qemu-system-arm: the SysTick timer read as a free-running counter.
//
// QEMU emulates no DWT cycle counter. Run with -icount shift=0, its virtual clock advances exactly
// 1 ns per executed instruction, and the MPS2 SysTick (CLKSOURCE = processor clock, 25 MHz) then
// decrements once every 40 instructions. calibrate() measures that ratio on a loop of known length
// instead of assuming it. Counts are instructions, not cycles (docs/cross-builds.md).
#pragma once

#include <cstdint>

namespace skid::board {

class InstructionCounter {
 public:
  static void start() {
    reg(kSystRvr) = kMask;
    reg(kSystCvr) = 0u;
    reg(kSystCsr) = 0x5u;  // ENABLE | CLKSOURCE (processor clock), no interrupt
  }

  /// Current (down-counting, 24-bit) SysTick value.
  static std::uint32_t now() { return reg(kSystCvr); }

  /// SysTick counts elapsed from `earlier` to `later` (mod 2^24; intervals must stay below 2^24 counts).
  static std::uint32_t elapsed(std::uint32_t earlier, std::uint32_t later) { return (earlier - later) & kMask; }

  /// Runs a loop of 2 * iterations instructions (subs, bne) and returns the SysTick counts it took.
  static std::uint32_t calibrate(std::uint32_t iterations) {
    const std::uint32_t t0 = now();
    asm volatile(
        "1: subs %0, %0, #1\n\t"
        "bne 1b"
        : "+r"(iterations)
        :
        : "cc");
    return elapsed(t0, now());
  }

 private:
  static volatile std::uint32_t& reg(std::uintptr_t a) { return *reinterpret_cast<volatile std::uint32_t*>(a); }
  static constexpr std::uintptr_t kSystCsr = 0xE000E010;  // SysTick Control and Status
  static constexpr std::uintptr_t kSystRvr = 0xE000E014;  // Reload Value
  static constexpr std::uintptr_t kSystCvr = 0xE000E018;  // Current Value
  static constexpr std::uint32_t kMask = 0x00FFFFFFu;
};

}  // namespace skid::board
