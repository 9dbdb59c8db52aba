#pragma once
// One TCP client at a time on the emulator's server; a second is refused.

#include <QTcpServer>
#include <QTcpSocket>
#include <functional>

#include "transport/transport.h"

namespace rinscal::emulator {

class TcpTransport : public Transport {
 public:
  // on_disconnect runs after the client went away.
  TcpTransport(QTcpServer* server, EmulatedUnit* unit, std::function<void()> on_disconnect);
  bool connected() const override;
  void write(const EmulatedUnit::Bytes& b) override;
  void disconnect_for_outage() override;
  void end_outage() override;
  qint64 backlog() const override;

 private:
  void accept();

  QTcpServer* server_;
  EmulatedUnit* unit_;
  std::function<void()> on_disconnect_;
  QTcpSocket* client_ = nullptr;
};

}  // namespace rinscal::emulator
