#pragma once
// rinscal --batch --db-push: a station's sessions copied into the lab's shared
// archive. Each session is one transaction there, found again by its uid, so
// a second push copies nothing and a push cut off (a lost connection, a
// killed process) is finished by running it again.

#include <QList>
#include <QString>
#include <functional>

#include "rinscal/db/archive.h"

namespace rinscal::db {

struct PushedSession {
  qint64 fromId = 0, toId = 0;
  QString uid, unitSerial;
  bool activated = false;  // its set became the unit's active one there
};

struct PushReport {
  QList<PushedSession> copied;
  int alreadyThere = 0;
  QList<SessionRecord> stillRecording;  // not copied until they end
  QString error;                        // why the push stopped; empty when it went through
};

// Oldest first. A session that names no station (archived before schema 5)
// goes as from's station. copiedOne is called after each commit.
PushReport pushSessions(const Archive& from, Archive& to,
                        const std::function<void(const PushedSession&)>& copiedOne = {});

}  // namespace rinscal::db
