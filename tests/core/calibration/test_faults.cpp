// Fault injection in core: the disk filling up under the recorder, and
// cancellation of a calibration at random moments.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <random>
#include <thread>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/simulation/scenario.h"

using namespace rinscal;

namespace {

std::vector<ImuSample> short_session(double duration_s, double rate_hz) {
  Scenario sc = default_scenario();
  sc.rate_hz = rate_hz;
  sc.duration_s = sc.path.end_s = duration_s;
  sc.path.steps = {{40.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}, {60.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
  Simulator sim(sc);
  std::vector<ImuSample> out(sim.sample_count());
  for (auto& s : out) sim.next(s);
  return out;
}

}  // namespace

TEST(Faults, DiskFullWhileRecordingStopsCleanlyAndKeepsEveryCompleteBlock) {
  // The recorder runs in a child limited to 20000 bytes of file
  // (RLIMIT_FSIZE); it must stop with a message naming the file, and every
  // block written before stays readable.
  const std::vector<ImuSample> samples = short_session(100.0, 100.0);
  const std::string file = (std::filesystem::temp_directory_path() / "rinscal_disk_full.rlog").string();
  int msg[2];
  ASSERT_EQ(::pipe(msg), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // get EFBIG from write() instead of being killed
    const rlimit limit{20000, 20000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::string what = "no error";
    try {
      LogHeader h;
      h.rate_hz = 100.0;
      NativeLogWriter w(file, h, 50);
      for (const ImuSample& s : samples) w.append(s);
      w.close();
    } catch (const LogError& e) {
      what = e.what();
    }
    if (::write(msg[1], what.data(), what.size()) < 0) _exit(2);
    _exit(0);
  }
  ::close(msg[1]);
  std::string what(512, '\0');
  const ssize_t n = ::read(msg[0], what.data(), what.size());
  ::close(msg[0]);
  what.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(what, file + ": cannot write: File too large");

  RecoveryReport report;
  const ImuLog back = read_native_log(file, &report);
  // Whole 50-sample blocks up to the limit, each identical to what was sent.
  ASSERT_GT(back.samples.size(), 0u);
  EXPECT_EQ(back.samples.size() % 50, 0u);
  EXPECT_LE(std::filesystem::file_size(file), 20000u);
  for (std::size_t i = 0; i < back.samples.size(); ++i) {
    ASSERT_EQ(back.samples[i].t_s, samples[i].t_s);
    ASSERT_EQ(back.samples[i].dtheta_rad, samples[i].dtheta_rad);
  }
  std::printf("disk full after %zu samples; %zu skipped range(s) reported\n", back.samples.size(),
              report.skipped.size());
  std::filesystem::remove(file);
}

TEST(Faults, CancelAtRandomMomentsNeverCrashesOrHangs) {
  // 100 runs of a short session, each stopped after a random 0-30 ms from
  // another thread: every run ends, cancelled or complete, with finite numbers.
  const std::vector<ImuSample> samples = short_session(120.0, 50.0);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> delay_us(0, 30000);
  int cancelled = 0;
  for (int run = 0; run < 100; ++run) {
    CalibrationSettings cs;
    cs.filter.filter_rate_hz = 25.0;
    Calibrator cal(default_scenario().site, cs);
    for (const ImuSample& s : samples) cal.push(s);
    std::atomic<bool> stop{false};
    CalibrationResult r;
    std::thread worker([&] { r = cal.run(nullptr, &stop); });
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    stop = true;
    worker.join();
    ASSERT_TRUE(r.cancelled || r.ok) << "run " << run << ": " << r.error;
    cancelled += r.cancelled;
    if (r.cancelled && r.passes.empty() && r.history.empty()) continue;  // stopped before the filter started
    EXPECT_TRUE(r.estimate.to_vector().allFinite()) << "run " << run;
  }
  std::printf("%d of 100 runs cancelled mid-way\n", cancelled);
  EXPECT_GT(cancelled, 10);
}
