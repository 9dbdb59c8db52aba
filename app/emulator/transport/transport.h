#pragma once
// The transport the emulated unit talks over: one TCP client
// (tcp_transport.h) or a pseudo-terminal (pty_transport.h).

#include <QtGlobal>

#include "emulated_unit.h"

namespace rinscal::emulator {

class Transport {
 public:
  virtual ~Transport() = default;
  virtual bool connected() const = 0;
  virtual void write(const EmulatedUnit::Bytes& b) = 0;
  virtual void disconnect_for_outage() = 0;  // TCP: close the client and refuse new ones
  virtual void end_outage() = 0;
  // Outbound bytes waiting in the transport.
  virtual qint64 backlog() const = 0;
};

}  // namespace rinscal::emulator
