#pragma once

#include <cstdint>

// Registers of the MPS2 AN386 image: the Cortex-M4's own (ARMv7-M ARM, B3) and the CMSDK APB
// UART and timer (Arm DDI 0479, Cortex-M System Design Kit TRM, §4.3 and §4.4) at the AN386
// addresses and interrupt numbers (Arm DAI 0386, table 3-1).
namespace inkshape::board {

inline volatile std::uint32_t& reg(std::uintptr_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

inline constexpr std::uint32_t kSysclkHz = 25'000'000;  // the FPGA image's core and APB clock

// CMSDK APB UART0, wired to qemu's first serial port.
inline constexpr std::uintptr_t kUart0 = 0x40004000;
inline constexpr std::uintptr_t kUartData = 0x000, kUartState = 0x004, kUartCtrl = 0x008, kUartIntStatus = 0x00C,
                                kUartBauddiv = 0x010;
inline constexpr std::uint32_t kUartStateTxFull = 1u << 0, kUartStateRxFull = 1u << 1;
inline constexpr std::uint32_t kUartCtrlTxEn = 1u << 0, kUartCtrlRxEn = 1u << 1, kUartCtrlTxIntEn = 1u << 2,
                               kUartCtrlRxIntEn = 1u << 3;
inline constexpr std::uint32_t kUartIntTx = 1u << 0, kUartIntRx = 1u << 1;
inline constexpr unsigned kUart0RxIrq = 0, kUart0TxIrq = 1;

// CMSDK APB timer 0.
inline constexpr std::uintptr_t kTimer0 = 0x40000000;
inline constexpr std::uintptr_t kTimerCtrl = 0x000, kTimerValue = 0x004, kTimerReload = 0x008, kTimerIntClear = 0x00C;
inline constexpr std::uint32_t kTimerCtrlEnable = 1u << 0, kTimerCtrlIntEn = 1u << 3;
inline constexpr unsigned kTimer0Irq = 8;

// Core peripherals.
inline constexpr std::uintptr_t kSystCsr = 0xE000E010, kSystRvr = 0xE000E014, kSystCvr = 0xE000E018;
inline constexpr std::uint32_t kSystEnable = 1u << 0, kSystProcessorClock = 1u << 2;
inline constexpr std::uintptr_t kNvicIser0 = 0xE000E100;
inline constexpr std::uintptr_t kScbCpacr = 0xE000ED88;

inline void enable_irq(unsigned n) { reg(kNvicIser0 + 4 * (n / 32)) = 1u << (n % 32); }
inline void disable_interrupts() { asm volatile("cpsid i" ::: "memory"); }
inline void enable_interrupts() { asm volatile("cpsie i" ::: "memory"); }

/// Masks interrupts for its scope and restores the mask it found (usable inside a handler).
class IrqLock {
 public:
  IrqLock() {
    asm volatile("mrs %0, primask" : "=r"(primask_));
    disable_interrupts();
  }
  ~IrqLock() { asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  IrqLock(const IrqLock&) = delete;
  IrqLock& operator=(const IrqLock&) = delete;

 private:
  std::uint32_t primask_ = 0;
};
inline void wait_for_interrupt() { asm volatile("wfi"); }

}  // namespace inkshape::board
