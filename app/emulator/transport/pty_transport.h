#pragma once
// A pseudo-terminal: the client opens the slave as a serial port. The
// emulator keeps a slave descriptor open in raw mode so that the line
// discipline never echoes or translates and a client closing it is no hang-up.

#include <QSocketNotifier>
#include <string>
#include <vector>

#include "transport/transport.h"

namespace rinscal::emulator {

class PtyTransport : public Transport {
 public:
  // `link`, when not empty, is kept a symbolic link to the current slave, as
  // a udev name is to a serial adapter: a client reopens it after a hang-up.
  PtyTransport(EmulatedUnit* unit, std::string link);
  ~PtyTransport() override;
  const std::string& path() const { return path_; }
  bool connected() const override { return !outage_ && master_ >= 0; }
  void write(const EmulatedUnit::Bytes& b) override;
  void disconnect_for_outage() override;
  void end_outage() override { outage_ = false; }
  qint64 backlog() const override { return static_cast<qint64>(out_.size()); }
  // Closes the pseudo-terminal: the client's reads fail (EIO), as when a
  // serial adapter is pulled out.
  void hang_up();
  // A new pseudo-terminal behind the link (plugged in again).
  void reopen();

 private:
  void open_pty();
  void close_pty();
  void on_read();
  void drain();

  EmulatedUnit* unit_;
  std::string link_;
  int master_ = -1, slave_ = -1;
  std::string path_;
  QSocketNotifier* read_ = nullptr;
  QSocketNotifier* write_ = nullptr;
  std::vector<std::uint8_t> out_;
  bool outage_ = false;
};

}  // namespace rinscal::emulator
