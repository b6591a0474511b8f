// Reset and vector table of the Cortex-M4 (ARMv7-M ARM B1.5.3): the first word is the initial
// stack pointer, then the exception handlers, then the board's 32 external interrupts.
#include <cstddef>
#include <cstdint>

#include "cmsdk.h"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int main();
void reset_handler();
void uart0_rx_handler();
void uart0_tx_handler();
void timer0_handler();

[[noreturn]] void fault_handler() {
  for (;;) inkshape::board::wait_for_interrupt();
}

// The few memory routines GCC may call for copies and clears even with -nostdlib, a word at a
// time where both sides are aligned (the firmware clears and copies small structs per report).
using Word = std::uint32_t __attribute__((may_alias));

void* memcpy(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (((reinterpret_cast<std::uintptr_t>(d) | reinterpret_cast<std::uintptr_t>(s)) & 3) == 0) {
    for (; n >= 4; n -= 4, d += 4, s += 4) *reinterpret_cast<Word*>(d) = *reinterpret_cast<const Word*>(s);
  }
  while (n--) *d++ = *s++;
  return dst;
}

void* memmove(void* dst, const void* src, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (d < s) {
    while (n--) *d++ = *s++;
  } else {
    while (n--) d[n] = s[n];
  }
  return dst;
}

void* memset(void* dst, int value, std::size_t n) {
  auto* d = static_cast<unsigned char*>(dst);
  const auto byte = static_cast<unsigned char>(value);
  for (; n > 0 && (reinterpret_cast<std::uintptr_t>(d) & 3); --n) *d++ = byte;
  for (; n >= 4; n -= 4, d += 4) *reinterpret_cast<Word*>(d) = byte * 0x01010101u;
  while (n--) *d++ = byte;
  return dst;
}

using Handler = void (*)();

__attribute__((section(".vectors"), used)) const Handler vector_table[16 + 32] = {
    reinterpret_cast<Handler>(&__stack_top),
    reset_handler,
    fault_handler,  // NMI
    fault_handler,  // HardFault
    fault_handler,  // MemManage
    fault_handler,  // BusFault
    fault_handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    fault_handler,  // SVCall
    fault_handler,  // DebugMonitor
    nullptr,
    fault_handler,     // PendSV
    fault_handler,     // SysTick: free-running as the cycle clock, its interrupt stays off
    uart0_rx_handler,  // IRQ 0
    uart0_tx_handler,  // IRQ 1
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    timer0_handler,  // IRQ 8
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,  // 9-14
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,  // 15-20
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,  // 21-26
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,
    fault_handler,  // 27-31
};

void reset_handler() {
  std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  inkshape::board::reg(inkshape::board::kScbCpacr) |= 0xFu << 20;  // CP10, CP11: the FPU
  asm volatile("dsb\n isb" ::: "memory");
  for (auto** f = __init_array_start; f < __init_array_end; ++f) (**f)();
  main();
  fault_handler();
}
}
