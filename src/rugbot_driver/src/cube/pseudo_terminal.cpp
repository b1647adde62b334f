// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rugbot_driver {
namespace cube {

PseudoTerminal::PseudoTerminal() {
  fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0 || ::grantpt(fd_) != 0 || ::unlockpt(fd_) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    throw std::runtime_error("cannot create a pseudo-terminal: " + reason);
  }
  char name[128];
  if (::ptsname_r(fd_, name, sizeof(name)) != 0) {
    ::close(fd_);
    throw std::runtime_error("ptsname failed");
  }
  slave_path_ = name;
  // Raw on the master side too, so no byte is translated (0x0D, 0x11 ...) on its way through.
  termios tio{};
  ::tcgetattr(fd_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(fd_, TCSANOW, &tio);
}

PseudoTerminal::~PseudoTerminal() {
  if (!link_.empty()) ::unlink(link_.c_str());
  if (fd_ >= 0) ::close(fd_);
}

void PseudoTerminal::link(const std::string& path) {
  ::unlink(path.c_str());  // a link left by an emulator that was killed
  if (::symlink(slave_path_.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot link " + path + " -> " + slave_path_ + ": " + std::strerror(errno));
  link_ = path;
}

std::size_t PseudoTerminal::read(uint8_t* data, std::size_t size, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int r = ::poll(&p, 1, std::max(0, timeout_ms));
  if (r <= 0) return 0;
  const ssize_t n = ::read(fd_, data, size);
  if (n > 0) return static_cast<std::size_t>(n);
  // EIO while no one has the slave open: not lost, the driver may still (re)open it.
  if (n < 0 && (errno == EAGAIN || errno == EINTR || errno == EIO)) {
    if (errno == EIO) ::poll(nullptr, 0, std::max(0, timeout_ms));  // POLLHUP stays set: don't spin
    return 0;
  }
  throw PortLost(std::string("pty master: ") + std::strerror(errno));
}

void PseudoTerminal::write(const uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {  // the driver is not reading: its side of the line is full
        pollfd p{fd_, POLLOUT, 0};
        if (::poll(&p, 1, 100) <= 0) return;  // a real UART drops bytes too
        continue;
      }
      if (errno == EIO) return;  // no one on the slave side: bytes go nowhere, as on a cable
      throw PortLost(std::string("pty master: ") + std::strerror(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace cube
}  // namespace rugbot_driver
