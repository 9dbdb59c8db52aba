#pragma once
// The link to a RINS: TCP (QTcpSocket) or a serial line (QSerialPort) behind
// one interface, framing with the core protocol parser (docs/protocol.md),
// automatic reconnection with back-off, and link statistics.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <optional>

#include "rinscal/io/link/protocol.h"

class QIODevice;

namespace rinscal::device {

// Where the unit is: tcp://HOST:PORT or serial:///dev/ttyX?baud=115200&parity=none.
struct LinkEndpoint {
  enum class Kind { Tcp, Serial } kind = Kind::Tcp;
  QString host;
  quint16 port = 0;
  QString device;
  qint32 baud = 115200;
  QString parity = QStringLiteral("none");  // none, even, odd
  QString toUrl() const;
};
// nullopt and a message in *error when the URL is not one of the two forms.
std::optional<LinkEndpoint> parseEndpoint(const QString& url, QString* error = nullptr);

struct LinkStats {
  bool connected = false;
  double framesPerSecond = 0.0;  // over the last second
  quint64 frames = 0, bytes = 0;
  quint64 crcErrors = 0, garbageBytes = 0, oversize = 0, malformed = 0;
  quint64 sequenceGaps = 0, missingFrames = 0;
  int connects = 0;  // successful connections, the first included
  QString lastError;
};

// One transport: opens, closes and moves bytes. Implemented for TCP and serial.
class Transport : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  virtual void open() = 0;   // asynchronous: opened() or failed()
  virtual void close() = 0;  // no signal
  virtual QIODevice* device() = 0;
  static std::unique_ptr<Transport> create(const LinkEndpoint& endpoint);
 Q_SIGNALS:
  void opened();
  void failed(const QString& message);  // open failed or the link broke
};

class DeviceLink : public QObject {
  Q_OBJECT

 public:
  explicit DeviceLink(QObject* parent = nullptr);
  ~DeviceLink() override;

  // Connects and keeps the link up (reconnecting with back-off) until close().
  void open(const LinkEndpoint& endpoint);
  void close();
  bool isConnected() const { return connected_; }
  const LinkEndpoint& endpoint() const { return endpoint_; }

  // Sends one encoded frame; false when the link is down.
  bool send(const std::vector<std::uint8_t>& frame);
  // The frames received, in order (after framesReady()).
  bool nextFrame(link::Frame& out);
  // Sequence gaps found since the last call.
  std::vector<link::SequenceGap> takeGaps();
  void countMalformed() { ++malformed_; }
  LinkStats stats() const;

  // Back-off: first retry after initialMs, doubling up to maxMs. A link that
  // delivers nothing for silenceMs is taken as lost (0: never).
  void setReconnect(int initialMs, int maxMs) {
    backoffInitialMs_ = initialMs;
    backoffMaxMs_ = maxMs;
  }
  void setSilenceTimeout(int ms) { silenceMs_ = ms; }

 Q_SIGNALS:
  void connected();
  void disconnected(const QString& reason);
  void framesReady();

 private:
  void startAttempt();
  void onOpened();
  void onFailed(const QString& message);
  void onReadyRead();
  void scheduleRetry();

  LinkEndpoint endpoint_;
  std::unique_ptr<Transport> transport_;
  link::Parser parser_;
  bool wanted_ = false, connected_ = false;
  int backoffInitialMs_ = 100, backoffMaxMs_ = 5000, backoffMs_ = 100, silenceMs_ = 3000;
  QTimer retry_, watchdog_, rate_;
  QElapsedTimer sinceData_;
  quint64 malformed_ = 0, framesAtLastRate_ = 0;
  double framesPerSecond_ = 0.0;
  int connects_ = 0;
  QString lastError_;
};

}  // namespace rinscal::device
