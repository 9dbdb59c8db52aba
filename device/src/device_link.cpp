#include "rinscal/device/device_link.h"

#include <QSerialPort>
#include <QTcpSocket>
#include <QUrl>
#include <QUrlQuery>

namespace rinscal::device {

QString LinkEndpoint::toUrl() const {
  if (kind == Kind::Tcp) return QStringLiteral("tcp://%1:%2").arg(host).arg(port);
  return QStringLiteral("serial://%1?baud=%2&parity=%3").arg(device).arg(baud).arg(parity);
}

std::optional<LinkEndpoint> parseEndpoint(const QString& text, QString* error) {
  auto fail = [&](const QString& msg) {
    if (error) *error = msg;
    return std::nullopt;
  };
  const QUrl url(text, QUrl::StrictMode);
  LinkEndpoint e;
  if (url.scheme() == QLatin1String("tcp")) {
    if (url.host().isEmpty() || url.port() <= 0)
      return fail(QStringLiteral("%1: expected tcp://HOST:PORT").arg(text));
    e.kind = LinkEndpoint::Kind::Tcp;
    e.host = url.host();
    e.port = static_cast<quint16>(url.port());
    return e;
  }
  if (url.scheme() == QLatin1String("serial")) {
    if (url.path().isEmpty())
      return fail(QStringLiteral("%1: expected serial:///dev/DEVICE?baud=N&parity=none|even|odd").arg(text));
    e.kind = LinkEndpoint::Kind::Serial;
    e.device = url.path();
    const QUrlQuery q(url);
    if (q.hasQueryItem(QStringLiteral("baud"))) {
      bool ok = false;
      e.baud = q.queryItemValue(QStringLiteral("baud")).toInt(&ok);
      if (!ok || e.baud <= 0) return fail(QStringLiteral("%1: baud must be a positive integer").arg(text));
    }
    if (q.hasQueryItem(QStringLiteral("parity"))) {
      e.parity = q.queryItemValue(QStringLiteral("parity"));
      if (e.parity != QLatin1String("none") && e.parity != QLatin1String("even") &&
          e.parity != QLatin1String("odd"))
        return fail(QStringLiteral("%1: parity must be none, even or odd").arg(text));
    }
    return e;
  }
  return fail(QStringLiteral("%1: expected tcp://HOST:PORT or serial:///dev/DEVICE?baud=N").arg(text));
}

namespace {

class TcpTransport : public Transport {
 public:
  explicit TcpTransport(const LinkEndpoint& e) : e_(e) {
    connect(&socket_, &QTcpSocket::connected, this, [this] {
      socket_.setSocketOption(QAbstractSocket::LowDelayOption, 1);
      Q_EMIT opened();
    });
    connect(&socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
      if (!closing_) Q_EMIT failed(socket_.errorString());
    });
    connect(&socket_, &QTcpSocket::disconnected, this, [this] {
      if (!closing_) Q_EMIT failed(QStringLiteral("connection closed by the unit"));
    });
  }
  void open() override {
    closing_ = false;
    socket_.connectToHost(e_.host, e_.port);
  }
  void close() override {
    closing_ = true;
    socket_.flush();  // a last Stream stop goes out before the socket is dropped
    socket_.abort();
  }
  QIODevice* device() override { return &socket_; }

 private:
  LinkEndpoint e_;
  QTcpSocket socket_;
  bool closing_ = false;
};

class SerialTransport : public Transport {
 public:
  explicit SerialTransport(const LinkEndpoint& e) : e_(e) {
    connect(&port_, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError err) {
      if (err == QSerialPort::NoError || closing_ || !port_.isOpen()) return;
      if (err == QSerialPort::ResourceError || err == QSerialPort::ReadError ||
          err == QSerialPort::WriteError)
        Q_EMIT failed(port_.errorString());
    });
  }
  void open() override {
    closing_ = false;
    port_.setPortName(e_.device);
    port_.setBaudRate(e_.baud);
    port_.setDataBits(QSerialPort::Data8);
    port_.setStopBits(QSerialPort::OneStop);
    port_.setFlowControl(QSerialPort::NoFlowControl);
    port_.setParity(e_.parity == QLatin1String("even")  ? QSerialPort::EvenParity
                    : e_.parity == QLatin1String("odd") ? QSerialPort::OddParity
                                                        : QSerialPort::NoParity);
    // Opening is synchronous; report asynchronously like TCP.
    const bool ok = port_.open(QIODevice::ReadWrite);
    const QString msg = ok ? QString() : QStringLiteral("%1: %2").arg(e_.device, port_.errorString());
    QMetaObject::invokeMethod(
        this,
        [this, ok, msg] {
          if (ok)
            Q_EMIT opened();
          else
            Q_EMIT failed(msg);
        },
        Qt::QueuedConnection);
  }
  void close() override {
    closing_ = true;
    if (port_.isOpen()) port_.close();
  }
  QIODevice* device() override { return &port_; }

 private:
  LinkEndpoint e_;
  QSerialPort port_;
  bool closing_ = false;
};

}  // namespace

std::unique_ptr<Transport> Transport::create(const LinkEndpoint& e) {
  if (e.kind == LinkEndpoint::Kind::Tcp) return std::make_unique<TcpTransport>(e);
  return std::make_unique<SerialTransport>(e);
}

DeviceLink::DeviceLink(QObject* parent) : QObject(parent) {
  retry_.setSingleShot(true);
  connect(&retry_, &QTimer::timeout, this, &DeviceLink::startAttempt);
  watchdog_.setInterval(250);
  connect(&watchdog_, &QTimer::timeout, this, [this] {
    if (connected_ && silenceMs_ > 0 && sinceData_.isValid() && sinceData_.elapsed() > silenceMs_)
      onFailed(QStringLiteral("no data for %1 ms").arg(silenceMs_));
  });
  rate_.setInterval(1000);
  connect(&rate_, &QTimer::timeout, this, [this] {
    const quint64 f = parser_.stats().frames;
    framesPerSecond_ = static_cast<double>(f - framesAtLastRate_);
    framesAtLastRate_ = f;
  });
}

DeviceLink::~DeviceLink() { close(); }

void DeviceLink::open(const LinkEndpoint& endpoint) {
  close();
  endpoint_ = endpoint;
  wanted_ = true;
  backoffMs_ = backoffInitialMs_;
  rate_.start();
  watchdog_.start();
  startAttempt();
}

void DeviceLink::close() {
  wanted_ = false;
  retry_.stop();
  watchdog_.stop();
  rate_.stop();
  if (transport_) {
    transport_->disconnect(this);
    transport_->close();
    transport_.reset();
  }
  connected_ = false;
}

void DeviceLink::startAttempt() {
  if (!wanted_) return;
  if (transport_) {
    transport_->disconnect(this);
    transport_->close();
    transport_.release()->deleteLater();
  }
  transport_ = Transport::create(endpoint_);
  connect(transport_.get(), &Transport::opened, this, &DeviceLink::onOpened);
  connect(transport_.get(), &Transport::failed, this, &DeviceLink::onFailed);
  connect(transport_->device(), &QIODevice::readyRead, this, &DeviceLink::onReadyRead);
  transport_->open();
}

void DeviceLink::onOpened() {
  connected_ = true;
  ++connects_;
  backoffMs_ = backoffInitialMs_;
  parser_.reset_stream();
  sinceData_.start();
  Q_EMIT connected();
  onReadyRead();
}

void DeviceLink::onFailed(const QString& message) {
  lastError_ = message;
  const bool was = connected_;
  // Take what arrived before the break.
  if (was) onReadyRead();
  connected_ = false;
  if (transport_) {
    transport_->disconnect(this);
    transport_->device()->disconnect(this);
    transport_->close();
    transport_.release()->deleteLater();
  }
  if (was) Q_EMIT disconnected(message);
  scheduleRetry();
}

void DeviceLink::scheduleRetry() {
  if (!wanted_) return;
  retry_.start(backoffMs_);
  backoffMs_ = std::min(backoffMs_ * 2, backoffMaxMs_);
}

void DeviceLink::onReadyRead() {
  if (!transport_) return;
  const QByteArray in = transport_->device()->readAll();
  if (in.isEmpty()) return;
  sinceData_.start();
  parser_.feed(reinterpret_cast<const std::uint8_t*>(in.constData()), static_cast<std::size_t>(in.size()));
  Q_EMIT framesReady();
}

bool DeviceLink::send(const std::vector<std::uint8_t>& frame) {
  if (!connected_ || !transport_) return false;
  return transport_->device()->write(reinterpret_cast<const char*>(frame.data()),
                                     static_cast<qint64>(frame.size())) == static_cast<qint64>(frame.size());
}

bool DeviceLink::nextFrame(link::Frame& out) { return parser_.next(out); }

std::vector<link::SequenceGap> DeviceLink::takeGaps() { return parser_.take_gaps(); }

LinkStats DeviceLink::stats() const {
  const link::ParserStats& p = parser_.stats();
  LinkStats s;
  s.connected = connected_;
  s.framesPerSecond = framesPerSecond_;
  s.frames = p.frames;
  s.bytes = p.bytes;
  s.crcErrors = p.crc_errors;
  s.garbageBytes = p.garbage_bytes;
  s.oversize = p.oversize;
  s.malformed = malformed_;
  s.sequenceGaps = p.sequence_gaps;
  s.missingFrames = p.missing_frames;
  s.connects = connects_;
  s.lastError = lastError_;
  return s;
}

}  // namespace rinscal::device
