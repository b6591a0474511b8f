// The tablet firmware booted under qemu-system-arm (mps2-an386), read through SerialPenSource:
//  - its cost per report: the timer handler's work (scan the scripted sensor, sample, encode,
//    frame with CRC-16, queue) as the board's SysTick counts it, under qemu's -icount so that the
//    count is of instructions and repeatable: at shift 5 an instruction takes 32 ns of virtual
//    time and SysTick ticks every 40 ns (25 MHz), so instructions = ticks * 40 / 32;
//    The cost counts the report-rate timer's handler and the transmit interrupts sending the
//    report, measurement included;
//  - the share of a 48 MHz Cortex-M4 that cost is at 1 kHz, taking one cycle per instruction
//    (the M4's pipeline) and, as a bound, two (every load and taken branch a cycle more).
#include <chrono>

#include <benchmark/benchmark.h>

#include "inkshape/host/serial/serial_pen_source.h"

#include "qemu_tablet.h"

namespace {

using namespace inkshape;

void BM_FirmwareCostPerReport(benchmark::State& state) {
  const int shift = static_cast<int>(state.range(0));
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) {
    state.SkipWithError(why->c_str());
    return;
  }
  device_proto::LinkStats stats;
  std::size_t reports = 0;
  for (auto _ : state) {
    test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "pty",
                          {"-icount", "shift=" + std::to_string(shift) + ",align=off,sleep=on"});
    const std::string pty = qemu.wait_for_pty();
    auto source = host::SerialPenSource::open({.path = pty, .report_rate_hz = 1000});
    if (!source) {
      state.SkipWithError(source.error().message.c_str());
      return;
    }
    reports = 0;
    while (reports < 3500)  // most of the script; then ask before the board powers off
      if ((*source)->read(2000).status == host::ReadResult::Kind::report) ++reports;
    auto s = (*source)->tablet_stats();
    if (!s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
    stats = *s;
    (void)qemu.wait(20000);
  }
  const double ns_per_tick = 1e9 / stats.clock_hz;
  const double ns_per_insn = static_cast<double>(1 << shift);
  const double mean_insn = static_cast<double>(stats.work_ticks) / stats.reports * ns_per_tick / ns_per_insn;
  const double max_insn = stats.work_ticks_max * ns_per_tick / ns_per_insn;
  state.counters["reports"] = stats.reports;
  state.counters["insn_per_report"] = mean_insn;
  state.counters["timer_handler_insn_max"] = max_insn;
  state.counters["pct_48MHz_1kHz_cpi1"] = 100.0 * mean_insn * 1000 / 48e6;
  state.counters["pct_48MHz_1kHz_cpi2"] = 100.0 * 2 * mean_insn * 1000 / 48e6;
  state.counters["dropped"] = stats.dropped;
}
BENCHMARK(BM_FirmwareCostPerReport)->Arg(5)->Arg(4)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

