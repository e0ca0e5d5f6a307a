// Stack high-water mark: paint the free part of the main stack with a pattern, run the code under
// test, find the lowest word that changed. Measures what one run actually used; the static worst
// case comes from the compiler's stack-usage files (tools/mcu-report).
#pragma once

#include <cstdint>

extern "C" std::uint32_t __stack_limit__;

namespace skid::board {

inline constexpr std::uint32_t kStackPaint = 0xA5C3A5C3u;

inline std::uintptr_t stack_pointer() {
  std::uintptr_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/// Paints from the stack limit up to 256 bytes below the caller's stack pointer.
__attribute__((noinline)) inline void paint_stack() {
  volatile std::uint32_t* p = &__stack_limit__;
  auto* const end = reinterpret_cast<volatile std::uint32_t*>(stack_pointer() - 256u);
  while (p < end) *p++ = kStackPaint;
}

/// Lowest stack address written since paint_stack().
inline std::uintptr_t stack_low_water() {
  const volatile std::uint32_t* p = &__stack_limit__;
  while (*p == kStackPaint) ++p;
  return reinterpret_cast<std::uintptr_t>(p);
}

}  // namespace skid::board
