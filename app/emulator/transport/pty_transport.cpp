#include "transport/pty_transport.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>

#include "die.h"

namespace rinscal::emulator {

PtyTransport::PtyTransport(EmulatedUnit* unit, std::string link) : unit_(unit), link_(std::move(link)) {
  open_pty();
}

PtyTransport::~PtyTransport() { close_pty(); }

void PtyTransport::write(const EmulatedUnit::Bytes& b) {
  if (!connected()) return;
  out_.insert(out_.end(), b.begin(), b.end());
  drain();
}

void PtyTransport::disconnect_for_outage() {
  outage_ = true;
  out_.clear();
  write_->setEnabled(false);
}

void PtyTransport::hang_up() {
  close_pty();
  out_.clear();
}

void PtyTransport::reopen() {
  open_pty();
  unit_->connection_opened();
}

void PtyTransport::open_pty() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) die("cannot create a pseudo-terminal");
  const char* name = ptsname(master_);
  if (!name) die("ptsname failed");
  path_ = name;
  slave_ = ::open(name, O_RDWR | O_NOCTTY);
  if (slave_ < 0) die("cannot open " + path_);
  termios t{};
  tcgetattr(slave_, &t);
  cfmakeraw(&t);
  tcsetattr(slave_, TCSANOW, &t);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  read_ = new QSocketNotifier(master_, QSocketNotifier::Read);
  write_ = new QSocketNotifier(master_, QSocketNotifier::Write);
  write_->setEnabled(false);
  QObject::connect(read_, &QSocketNotifier::activated, read_, [this] { on_read(); });
  QObject::connect(write_, &QSocketNotifier::activated, write_, [this] { drain(); });
  if (!link_.empty()) {
    // Replaced atomically: a client never sees the link missing.
    const std::string tmp = link_ + ".new";
    ::unlink(tmp.c_str());
    if (::symlink(path_.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), link_.c_str()) != 0)
      die("cannot link " + link_ + " to " + path_);
  }
}

void PtyTransport::close_pty() {
  if (master_ < 0) return;
  delete read_;
  delete write_;
  read_ = write_ = nullptr;
  ::close(slave_);
  ::close(master_);
  master_ = slave_ = -1;
}

void PtyTransport::on_read() {
  std::uint8_t buf[4096];
  for (;;) {
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n <= 0) break;
    if (!outage_) unit_->receive(buf, static_cast<std::size_t>(n));
  }
}

void PtyTransport::drain() {
  std::size_t done = 0;
  while (done < out_.size()) {
    const ssize_t n = ::write(master_, out_.data() + done, out_.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  out_.erase(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(done));
  write_->setEnabled(!out_.empty());
}

}  // namespace rinscal::emulator
