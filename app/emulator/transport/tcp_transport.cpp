#include "transport/tcp_transport.h"

#include <cstdio>

namespace rinscal::emulator {

TcpTransport::TcpTransport(QTcpServer* server, EmulatedUnit* unit, std::function<void()> on_disconnect)
    : server_(server), unit_(unit), on_disconnect_(std::move(on_disconnect)) {
  QObject::connect(server_, &QTcpServer::newConnection, server_, [this] { accept(); });
}

bool TcpTransport::connected() const {
  return client_ && client_->state() == QAbstractSocket::ConnectedState;
}

void TcpTransport::write(const EmulatedUnit::Bytes& b) {
  if (connected()) client_->write(reinterpret_cast<const char*>(b.data()), static_cast<qint64>(b.size()));
}

void TcpTransport::disconnect_for_outage() {
  server_->pauseAccepting();
  if (client_) client_->disconnectFromHost();
}

void TcpTransport::end_outage() { server_->resumeAccepting(); }

qint64 TcpTransport::backlog() const { return client_ ? client_->bytesToWrite() : 0; }

void TcpTransport::accept() {
  while (QTcpSocket* s = server_->nextPendingConnection()) {
    if (client_) {  // one client at a time
      s->abort();
      s->deleteLater();
      continue;
    }
    client_ = s;
    s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    unit_->connection_opened();
    std::printf("rins-emulator: client %s:%u connected\n", qPrintable(s->peerAddress().toString()),
                s->peerPort());
    std::fflush(stdout);
    QObject::connect(s, &QTcpSocket::readyRead, s, [this, s] {
      const QByteArray in = s->readAll();
      unit_->receive(reinterpret_cast<const std::uint8_t*>(in.constData()),
                     static_cast<std::size_t>(in.size()));
    });
    QObject::connect(s, &QTcpSocket::disconnected, s, [this, s] {
      if (client_ == s) client_ = nullptr;
      s->deleteLater();
      std::printf("rins-emulator: client disconnected at t = %.3f s\n", unit_->time_s());
      std::fflush(stdout);
      on_disconnect_();
    });
  }
}

}  // namespace rinscal::emulator
