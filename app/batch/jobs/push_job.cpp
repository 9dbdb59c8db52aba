// rinscal --batch --db-push STATION.sqlite --db postgresql://...: a station's
// sessions copied into the lab's shared archive (db/archive_push.h).

#include <cstdio>

#include "batch.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/db/archive_push.h"

namespace rinscal::app {

int runDbPush(const Options& o) {
  if (!o.isSet("db")) throw Failure{kBadInput, "--db-push: name the shared archive with --db"};
  db::Archive from, to;
  open_archive(from, o, o.value("db-push"));
  open_archive(to, o, o.value("db"));
  const bool verbose = !o.isSet("quiet");
  if (verbose) std::printf("pushing %s into %s\n", qPrintable(from.path()), qPrintable(to.path()));
  const db::PushReport r = db::pushSessions(from, to, [&](const db::PushedSession& p) {
    if (verbose)
      std::printf("copied session %lld (unit %s, uid %s) as session %lld%s\n",
                  static_cast<long long>(p.fromId), qPrintable(p.unitSerial), qPrintable(p.uid),
                  static_cast<long long>(p.toId), p.activated ? ", now the unit's active parameter set" : "");
    std::fflush(stdout);
  });
  if (verbose) {
    for (const db::SessionRecord& s : r.stillRecording)
      std::printf("not copied: session %lld (unit %s) is still recording\n", static_cast<long long>(s.id),
                  qPrintable(s.unitSerial));
    std::printf("%lld session(s) copied, %d already there, %lld still recording\n",
                static_cast<long long>(r.copied.size()), r.alreadyThere,
                static_cast<long long>(r.stillRecording.size()));
  }
  if (!r.error.isEmpty())
    throw Failure{kBadInput,
                  str(r.error) + "; " + std::to_string(r.copied.size()) +
                      " session(s) were copied before it, each whole: run the push again to copy the rest"};
  return kAccepted;
}

}  // namespace rinscal::app
