#include "inkshape/host/serial/serial_port.h"

#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "unix_socket.h"

namespace inkshape::host {
namespace {

TEST(SerialPort, APtyIsSetRawAndCarriesBytesBothWays) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(::grantpt(master), 0);
  ASSERT_EQ(::unlockpt(master), 0);
  const std::string slave = ::ptsname(master);
  auto port = SerialPort::open(slave);
  ASSERT_TRUE(port) << port.error().message;

  // Raw: a CR, a NUL and a ^C arrive as they are, with no echo and no line buffering.
  const std::uint8_t in[] = {0xA5, '\r', 0x00, 0x03, 0xFF};
  ASSERT_EQ(::write(master, in, sizeof in), static_cast<ssize_t>(sizeof in));
  std::string got;
  while (got.size() < sizeof in && port->read(1000, got) == SerialPort::Status::ok) {}
  EXPECT_EQ(got, std::string(reinterpret_cast<const char*>(in), sizeof in));

  const std::uint8_t out[] = {0x01, '\n', 0x7F};
  ASSERT_TRUE(port->write(out));
  char back[8] = {};
  std::size_t n = 0;
  while (n < sizeof out) {
    const ssize_t r = ::read(master, back + n, sizeof back - n);
    ASSERT_GT(r, 0);
    n += static_cast<std::size_t>(r);
  }
  EXPECT_EQ(std::memcmp(back, out, sizeof out), 0);

  std::string none;
  EXPECT_EQ(port->read(20, none), SerialPort::Status::timeout);
  ::close(master);  // the emulator exited
  EXPECT_EQ(port->read(1000, none), SerialPort::Status::closed);
}

// A pty standing in for the tablet's tty, and its path.
struct Pty {
  Pty() : master(::posix_openpt(O_RDWR | O_NOCTTY)) {
    if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) slave = ::ptsname(master);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  int master;
  std::string slave;
};

// Another program left the tty with hardware and software flow control on: opened, it is raw
// with neither, so a tablet that drives no RTS/CTS and sends no XON/XOFF is still heard.
TEST(SerialPort, FlowControlLeftOnByAnotherProgramIsCleared) {
  Pty pty;
  ASSERT_FALSE(pty.slave.empty());
  {
    const int fd = ::open(pty.slave.c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(fd, 0);
    termios t{};
    ASSERT_EQ(::tcgetattr(fd, &t), 0);
    t.c_cflag |= CRTSCTS;
    t.c_iflag |= IXON | IXOFF;
    ASSERT_EQ(::tcsetattr(fd, TCSANOW, &t), 0);
    ::close(fd);
  }
  auto port = SerialPort::open(pty.slave);
  ASSERT_TRUE(port) << port.error().message;
  const int look = ::open(pty.slave.c_str(), O_RDWR | O_NOCTTY);  // root may, despite TIOCEXCL
  ASSERT_GE(look, 0);
  termios t{};
  ASSERT_EQ(::tcgetattr(look, &t), 0);
  EXPECT_EQ(t.c_cflag & CRTSCTS, 0u);
  EXPECT_EQ(t.c_iflag & (IXON | IXOFF | IXANY), 0u);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO), 0u);
  // Opened exclusively: others (but root) are refused while inkshape reads it.
  int exclusive = 0;
  ASSERT_EQ(::ioctl(look, TIOCGEXCL, &exclusive), 0);
  EXPECT_EQ(exclusive, 1);
  ::close(look);
}

TEST(SerialPort, ABaudRateItCannotSetNamesTheOnesItCan) {
  Pty pty;
  auto port = SerialPort::open(pty.slave, 57600);
  ASSERT_FALSE(port);
  EXPECT_NE(port.error().message.find("57600 baud is not supported (115200, 230400, 460800, 921600, 1000000 or 2000000)"),
            std::string::npos)
      << port.error().message;
  EXPECT_TRUE(SerialPort::open(pty.slave, 115200));
}

// The tablet stopped reading (its buffer is full): a write gives up after its timeout, it never
// blocks the host.
TEST(SerialPort, AWriteToALinkThatTakesNothingTimesOut) {
  Pty pty;
  auto port = SerialPort::open(pty.slave);
  ASSERT_TRUE(port) << port.error().message;
  const std::vector<std::uint8_t> lots(1 << 20, 0x55);
  EXPECT_FALSE(port->write(lots, 50));
}

TEST(SerialPort, ASocketIsConnectedAndItsHangUpSeen) {
  const std::string path = "/tmp/inkshape-serial-port-" + std::to_string(::getpid()) + ".sock";
  const int listener = test::listen_unix(path);
  ASSERT_GE(listener, 0);
  auto port = SerialPort::open(path);
  ASSERT_TRUE(port) << port.error().message;
  const int peer = ::accept(listener, nullptr, nullptr);
  ASSERT_GE(peer, 0);
  ASSERT_EQ(::send(peer, "ab", 2, 0), 2);
  std::string got;
  EXPECT_EQ(port->read(1000, got), SerialPort::Status::ok);
  EXPECT_EQ(got, "ab");
  ::close(peer);
  EXPECT_EQ(port->read(1000, got), SerialPort::Status::closed);
  const std::uint8_t b[] = {1};
  EXPECT_FALSE(port->write(b));  // no SIGPIPE: a write to a closed link fails
  ::close(listener);
  ::unlink(path.c_str());
}

TEST(SerialPort, ErrorsNameThePathAndTheCause) {
  auto missing = SerialPort::open("/nonexistent/ttyUSB0");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "/nonexistent/ttyUSB0: No such file or directory");
  auto regular = SerialPort::open("/dev/null");
  ASSERT_FALSE(regular);
  EXPECT_EQ(regular.error().message, "/dev/null: not a serial device or socket");
  const std::string stale = "/tmp/inkshape-stale-" + std::to_string(::getpid()) + ".sock";
  ::unlink(stale.c_str());
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  const sockaddr_un a = test::unix_address(stale);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  ::close(s);  // bound, never listened: what a crashed emulator leaves
  auto refused = SerialPort::open(stale);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, stale + ": cannot connect: Connection refused (is the emulator running?)");
  ::unlink(stale.c_str());
}

}  // namespace
}  // namespace inkshape::host
