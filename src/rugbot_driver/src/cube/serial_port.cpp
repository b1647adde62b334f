// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rugbot_driver {
namespace cube {
namespace {

speed_t speedOf(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
  }
  std::string list;
  for (int b : SerialPort::supportedBauds()) list += (list.empty() ? "" : ", ") + std::to_string(b);
  throw std::invalid_argument("baud " + std::to_string(baud) + " is not a serial speed (one of " + list + ")");
}

std::string why(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

}  // namespace

const std::vector<int>& SerialPort::supportedBauds() {
  static const std::vector<int> bauds = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
  return bauds;
}

SerialPort::SerialPort(const std::string& path, int baud) : path_(path) {
  const speed_t speed = speedOf(baud);
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(why("cannot open", path));
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const std::string reason = why("not a serial line:", path);
    ::close(fd_);
    throw std::runtime_error(reason);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const std::string reason = why("cannot configure", path);
    ::close(fd_);
    throw std::runtime_error(reason);
  }
  ::tcflush(fd_, TCIOFLUSH);  // nothing stale from before we opened it
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t SerialPort::read(uint8_t* data, std::size_t size, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, std::max(0, timeout_ms));
  if (r < 0) {
    if (errno == EINTR) return 0;
    throw PortLost(why("poll on", path_));
  }
  if (r == 0) return 0;
  if (p.revents & (POLLERR | POLLNVAL)) throw PortLost(path_ + ": the line went away");
  const ssize_t n = ::read(fd_, data, size);
  if (n > 0) return static_cast<std::size_t>(n);
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
  // 0 with POLLIN/POLLHUP, or EIO: the other end closed (a pty's master, an unplugged adapter).
  throw PortLost(n == 0 ? path_ + ": hung up" : why("read from", path_));
}

void SerialPort::write(const uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, 100) <= 0) throw PortLost(path_ + ": write blocked for 100 ms");
        continue;
      }
      throw PortLost(why("write to", path_));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace cube
}  // namespace rugbot_driver
