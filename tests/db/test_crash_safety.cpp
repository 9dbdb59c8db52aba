#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QTemporaryDir>
#include <chrono>
#include <random>
#include <sstream>
#include <thread>

#include "archive_backend.h"
#include "crash_pattern.h"
#include "qt_print.h"
#include "rinscal/db/archive.h"
#include "rinscal/io/log/native_log.h"

extern char** environ;

namespace {

struct ChildReport {
  std::size_t samples = 0;       // last "B": samples the child saw reach the file
  std::vector<qint64> sessions;  // every "S": sessions committed
  std::string errors;            // "E" lines
};

// Runs the child until its first report plus `ms` milliseconds (the kill
// lands mid-work however slow the start under load), kills it with SIGKILL
// and returns what it reported.
ChildReport runAndKill(const std::string& log, const std::string& db, int ms) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const std::string exe = RINSCAL_CRASH_CHILD;
  std::vector<char*> argv = {const_cast<char*>(exe.c_str()), const_cast<char*>(log.c_str()),
                             const_cast<char*>(db.c_str()), nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  while (out.find('\n') == std::string::npos) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended by itself";

  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  ChildReport r;
  std::istringstream lines(out.substr(0, out.rfind('\n') + 1));  // a torn last line is not trusted
  std::string kind;
  while (lines >> kind) {
    if (kind == "B") {
      lines >> r.samples;
    } else if (kind == "S") {
      qint64 id = 0;
      lines >> id;
      r.sessions.push_back(id);
    } else {
      std::string rest;
      std::getline(lines, rest);
      r.errors += rest + "\n";
    }
  }
  return r;
}

}  // namespace

// A recorder killed at a random moment loses at most the block it was
// writing and never a committed session, and both files stay readable.
TEST(CrashSafety, KilledRecorderKeepsEveryCompleteBlockAndCommit) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const std::string log = dir.filePath(QStringLiteral("rec.rlog")).toStdString();
  const QString db = test::newArchiveLocation(dir);  // a file, or a database on the server (pg.*)
  std::mt19937 rng(2026);                            // fixed: a failure can be rerun with the same kill times
  std::uniform_int_distribution<int> delay_ms(50, 300);
  std::vector<qint64> committed;
  std::size_t reported_samples = 0;
  for (int run = 0; run < 5; ++run) {
    const int ms = delay_ms(rng);
    SCOPED_TRACE("run " + std::to_string(run) + ", killed after " + std::to_string(ms) + " ms");
    const ChildReport r = runAndKill(log, db.toStdString(), ms);
    ASSERT_EQ(r.errors, "");
    committed.insert(committed.end(), r.sessions.begin(), r.sessions.end());
    reported_samples = std::max(reported_samples, r.samples);

    rinscal::RecoveryReport recovery;
    const rinscal::ImuLog back = rinscal::read_native_log(log, &recovery);
    ASSERT_GE(back.samples.size(), reported_samples);
    for (std::size_t i = 0; i < back.samples.size(); ++i) {
      const rinscal::ImuSample want = rinscal::test::crash_sample(i);
      ASSERT_TRUE(back.samples[i].t_s == want.t_s && back.samples[i].dtheta_rad == want.dtheta_rad &&
                  back.samples[i].dv_m_s == want.dv_m_s)
          << "sample " << i;
    }
    // The only damage a kill may leave is a torn block at the end.
    ASSERT_LE(recovery.skipped.size(), 1u);
    if (!recovery.skipped.empty()) {
      EXPECT_EQ(recovery.skipped[0].offset + recovery.skipped[0].length, recovery.file_size);
    }

    rinscal::db::Archive archive;
    ASSERT_EQ(archive.open(db), QString());
    EXPECT_EQ(archive.integrityCheck(), QStringLiteral("ok"));
    for (qint64 id : committed) {
      const std::optional<rinscal::db::SessionRecord> s = archive.session(id);
      ASSERT_TRUE(s) << "committed session " << id << " is missing";
      EXPECT_EQ(s->state, rinscal::db::SessionState::Complete);
    }
    if (!committed.empty()) {
      EXPECT_TRUE(archive.activeParameterSet(QStringLiteral("CRASH-1")));
    }
  }
  EXPECT_GT(committed.size(), 0u) << "the child never got to commit; the test proved nothing";
  EXPECT_GT(reported_samples, 0u);
}
