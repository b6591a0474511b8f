#include "uart.h"

#include "cmsdk.h"

namespace inkshape::board {

void Uart::init(std::uint32_t baud) {
  reg(kUart0 + kUartBauddiv) = kSysclkHz / baud;  // the CMSDK UART needs a divider of 16 or more
  reg(kUart0 + kUartCtrl) = kUartCtrlTxEn | kUartCtrlRxEn | kUartCtrlTxIntEn | kUartCtrlRxIntEn;
  enable_irq(kUart0RxIrq);
  enable_irq(kUart0TxIrq);
}

bool Uart::write(std::span<const std::uint8_t> bytes) {
  const IrqLock lock;  // the main loop and the timer interrupt both send
  if (tx_.free() < bytes.size()) return false;
  tx_.put(bytes);
  if (!tx_busy_) send_next();
  return true;
}

bool Uart::read(std::uint8_t& b) {
  if (rx_.empty()) return false;
  b = rx_.take();
  return true;
}

// Feeds the transmitter while it takes bytes: one per interrupt on the CMSDK UART, whose buffer
// holds one byte, more on a UART with a FIFO (and in qemu, which sends at once).
void Uart::send_next() {
  while (!tx_.empty() && !(reg(kUart0 + kUartState) & kUartStateTxFull)) {
    tx_busy_ = true;
    reg(kUart0 + kUartData) = tx_.take();
  }
}

void Uart::on_rx_interrupt() {
  reg(kUart0 + kUartIntStatus) = kUartIntRx;
  while (reg(kUart0 + kUartState) & kUartStateRxFull) {
    const auto b = static_cast<std::uint8_t>(reg(kUart0 + kUartData));
    if (rx_.free() > 0) rx_.put(b);  // a full ring loses the byte; the framing resynchronizes
  }
}

void Uart::on_tx_interrupt() {
  reg(kUart0 + kUartIntStatus) = kUartIntTx;
  tx_busy_ = false;
  send_next();
}

}  // namespace inkshape::board
