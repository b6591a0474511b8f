// The tablet firmware on the MPS2 AN386 board: the report-rate timer's interrupt runs the tablet
// application on the scripted sensor and queues each input report on the UART; the main loop
// answers the host's requests (docs/serial_link.md) and sleeps in between.
#include "inkshape/device_proto/pen_script.h"
#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/serial_requests.h"
#include "inkshape/device_proto/tablet_app.h"

#include "cmsdk.h"
#include "uart.h"

namespace {

using namespace inkshape;
using namespace inkshape::board;

constexpr std::uint32_t kBaud = 1'000'000;  // 1 kHz of 15-byte frames needs 150 kbit/s

Uart uart;
device_proto::TabletApp app({1000, 10, 2, 0x0100});
device_proto::ScriptedPen sensor;
device_proto::LinkStats stats;
volatile bool script_over = false;

void start_timer() {
  reg(kTimer0 + kTimerCtrl) = 0;
  reg(kTimer0 + kTimerReload) = kSysclkHz / app.report_rate_hz() - 1;
  reg(kTimer0 + kTimerValue) = kSysclkHz / app.report_rate_hz() - 1;
  reg(kTimer0 + kTimerCtrl) = kTimerCtrlEnable | kTimerCtrlIntEn;
}

void stop_timer() { reg(kTimer0 + kTimerCtrl) = 0; }

#if INKSHAPE_BOARD_EMULATED
/// Semihosting SYS_EXIT (ADP_Stopped_ApplicationExit): the emulated board powers off once the
/// script is over, so a run under qemu ends by itself. Only in the emulator's image: a real board
/// with no debugger attached would take the breakpoint as a fault.
[[noreturn]] void power_off() {
  register std::uint32_t r0 asm("r0") = 0x18;
  register std::uint32_t r1 asm("r1") = 0x20026;
  asm volatile("bkpt 0xAB" ::"r"(r0), "r"(r1) : "memory");
  for (;;) wait_for_interrupt();
}
#else
/// A real board has no host to end the run: it idles, still answering the link.
void power_off() {}
#endif

void answer(const device_proto::Frame& request, const device_proto::FrameDecoder& decoder) {
  stats.dropped = app.dropped_reports();
  stats.rx_garbage = decoder.errors().garbage_bytes;
  stats.rx_crc_errors = decoder.errors().crc_errors + decoder.errors().bad_lengths;
  std::uint8_t out[device_proto::kMaxFrameSize];
  std::size_t n = 0;
  device_proto::LinkAction action = device_proto::LinkAction::none;
  if (device_proto::answer_request(request, app, stats, out, &n, &action) != device_proto::Status::ok) return;
  while (!uart.write({out, n})) wait_for_interrupt();  // an answer is never dropped
  if (action == device_proto::LinkAction::started) {
    sensor.restart(app.sample_period_us());
    script_over = false;
    start_timer();
  } else if (action == device_proto::LinkAction::stopped) {
    stop_timer();
  }
}

}  // namespace

extern "C" void uart0_rx_handler() { uart.on_rx_interrupt(); }
// Sending a report's bytes is part of its cost: the transmit interrupt's time is counted too.
extern "C" void uart0_tx_handler() {
  const std::uint32_t t0 = reg(kSystCvr);
  uart.on_tx_interrupt();
  stats.work_ticks += (t0 - reg(kSystCvr)) & 0xFFFFFFu;
}

extern "C" void timer0_handler() {
  reg(kTimer0 + kTimerIntClear) = 1;
  const std::uint32_t t0 = reg(kSystCvr);
  UartReportPort port{uart, stats.reports};
  const bool more = app.tick(sensor, port);
  const std::uint32_t ticks = (t0 - reg(kSystCvr)) & 0xFFFFFFu;  // SysTick counts down
  stats.work_ticks += ticks;
  if (ticks > stats.work_ticks_max) stats.work_ticks_max = ticks;
  if (!more) {
    stop_timer();
    script_over = true;
  }
}

int main() {
  reg(kSystRvr) = 0xFFFFFF;
  reg(kSystCvr) = 0;
  reg(kSystCsr) = kSystEnable | kSystProcessorClock;
  stats.clock_hz = kSysclkHz;
  uart.init(kBaud);
  enable_irq(kTimer0Irq);
  enable_interrupts();
  device_proto::FrameDecoder decoder;
  device_proto::Frame frame;
  for (;;) {
    std::uint8_t b = 0;
    while (uart.read(b)) {
      decoder.push(b);
      while (decoder.next(frame)) answer(frame, decoder);
    }
    if (app.take_rate_change()) {
      sensor.set_period(app.sample_period_us());
      if (app.streaming()) start_timer();
    }
    if (script_over && uart.tx_idle()) power_off();
    disable_interrupts();  // sleep only if nothing arrived since the check; WFI wakes regardless
    if (uart.rx_empty()) wait_for_interrupt();
    enable_interrupts();
  }
}
