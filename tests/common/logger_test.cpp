#include "snbv/common/logger.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "snbv/testing/allocation_counter.hpp"

using namespace std::chrono_literals;

namespace {

class CollectingSink final : public snbv::LogSink {
 public:
  void write(const snbv::LogRecord& r) noexcept override {
    lines.push_back(std::string(1, snbv::levelLetter(r.level)) + " " + r.component + ": " + r.text);
    times.push_back(r.time);
  }
  std::vector<std::string> lines;
  std::vector<snbv::TimePoint> times;
};

}  // namespace

TEST(Logger, FormatsAndDrainsInOrder) {
  snbv::ManualClock clock;
  CollectingSink sink;
  snbv::Logger log(clock, sink, 16);
  clock.advance(1500ms);
  log.log(snbv::LogLevel::kWarn, "mapping", "pool full (%d blocks)", 4096);
  log.log(snbv::LogLevel::kInfo, "planner", "mode %s, gain %.2f", "search", 3.14159);
  EXPECT_EQ(log.drain(), 2u);
  ASSERT_EQ(sink.lines.size(), 2u);
  EXPECT_EQ(sink.lines[0], "W mapping: pool full (4096 blocks)");
  EXPECT_EQ(sink.lines[1], "I planner: mode search, gain 3.14");
  EXPECT_EQ(sink.times[0], snbv::TimePoint(1500ms));
}

TEST(Logger, HotPathDoesNotAllocate) {
  snbv::ManualClock clock;
  CollectingSink sink;
  snbv::Logger log(clock, sink, 256);
  snbv::testing::AllocationCounter heap;
  for (int i = 0; i < 200; ++i) {
    log.log(snbv::LogLevel::kInfo, "control", "cycle %d took %.3f ms (budget %s)", i, 0.123 * i, "2 ms");
  }
  EXPECT_EQ(heap.count(), 0u);
  EXPECT_EQ(log.stats().logged, 200u);
}

TEST(Logger, FullQueueDropsAndCounts) {
  snbv::ManualClock clock;
  CollectingSink sink;
  snbv::Logger log(clock, sink, 4);
  for (int i = 0; i < 10; ++i) log.log(snbv::LogLevel::kInfo, "x", "%d", i);
  const auto stats = log.stats();
  EXPECT_EQ(stats.logged, 4u);
  EXPECT_EQ(stats.dropped, 6u);
  EXPECT_EQ(log.drain(), 4u);
  EXPECT_EQ(sink.lines.front(), "I x: 0");
  // After a drain there is room again.
  log.log(snbv::LogLevel::kInfo, "x", "again");
  EXPECT_EQ(log.drain(), 1u);
}

TEST(Logger, TruncatesLongTextAndCounts) {
  snbv::ManualClock clock;
  CollectingSink sink;
  snbv::Logger log(clock, sink, 4);
  const std::string long_text(1000, 'a');
  log.log(snbv::LogLevel::kError, "a-very-long-component-name", "%s", long_text.c_str());
  EXPECT_EQ(log.stats().truncated, 1u);
  log.drain();
  ASSERT_EQ(sink.lines.size(), 1u);
  EXPECT_EQ(sink.lines[0].size(),
            2 + (snbv::LogRecord::kComponentChars - 1) + 2 + (snbv::LogRecord::kTextChars - 1));
}

TEST(Logger, ThresholdFilters) {
  snbv::ManualClock clock;
  CollectingSink sink;
  snbv::Logger log(clock, sink, 8, snbv::LogLevel::kWarn);
  log.log(snbv::LogLevel::kInfo, "x", "hidden");
  log.log(snbv::LogLevel::kError, "x", "shown");
  log.drain();
  ASSERT_EQ(sink.lines.size(), 1u);
  EXPECT_EQ(sink.lines[0], "E x: shown");
  EXPECT_EQ(log.stats().filtered, 1u);
}

TEST(Logger, ManyProducersNothingLostOrTorn) {
  snbv::ManualClock clock;
  CollectingSink sink;
  constexpr int kThreads = 4;
  constexpr int kPerThread = 500;
  snbv::Logger log(clock, sink, kThreads * kPerThread);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kPerThread; ++i) log.log(snbv::LogLevel::kInfo, "t", "%d:%d", t, i);
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(log.drain(), static_cast<std::size_t>(kThreads * kPerThread));
  std::vector<int> next(kThreads, 0);
  for (const auto& line : sink.lines) {
    int t = -1;
    int i = -1;
    ASSERT_EQ(std::sscanf(line.c_str(), "I t: %d:%d", &t, &i), 2) << line;
    ASSERT_GE(t, 0);
    ASSERT_LT(t, kThreads);
    EXPECT_EQ(i, next[static_cast<std::size_t>(t)]++);  // each producer's order is kept
  }
  EXPECT_EQ(log.stats().dropped, 0u);
}

TEST(FdLogSink, WritesOneLinePerRecord) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  snbv::ManualClock clock(snbv::TimePoint(12345678us));
  snbv::FdLogSink sink(fds[1]);
  snbv::Logger log(clock, sink, 4);
  log.log(snbv::LogLevel::kWarn, "link", "autopilot silent %.1f s", 0.5);
  log.drain();
  ::close(fds[1]);
  char buf[256] = {};
  const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
  ::close(fds[0]);
  ASSERT_GT(n, 0);
  EXPECT_STREQ(buf, "[    12.345678] W link: autopilot silent 0.5 s\n");
}

namespace {

// Sets JOURNAL_STREAM for one test and restores what was there (CI may run under systemd).
class JournalStreamEnv {
 public:
  JournalStreamEnv() {
    if (const char* v = std::getenv("JOURNAL_STREAM")) saved_ = v, had_ = true;
  }
  ~JournalStreamEnv() {
    if (had_) {
      ::setenv("JOURNAL_STREAM", saved_.c_str(), 1);
    } else {
      ::unsetenv("JOURNAL_STREAM");
    }
  }
  void set(const std::string& value) { ::setenv("JOURNAL_STREAM", value.c_str(), 1); }
  void unset() { ::unsetenv("JOURNAL_STREAM"); }
  static std::string devIno(int fd) {
    struct stat st {};
    EXPECT_EQ(::fstat(fd, &st), 0);
    return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }

 private:
  std::string saved_;
  bool had_ = false;
};

// Logs one record per level through an FdLogSink(fd) made now, returns the lines written.
std::string logEveryLevel() {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  std::string out;
  {
    // The sink decides at construction, from JOURNAL_STREAM and fstat of its descriptor.
    snbv::ManualClock clock(snbv::TimePoint(1s));
    snbv::FdLogSink sink(fds[1]);
    snbv::Logger log(clock, sink, 8, snbv::LogLevel::kDebug);
    log.log(snbv::LogLevel::kError, "link", "bus off");
    log.log(snbv::LogLevel::kWarn, "link", "autopilot silent");
    log.log(snbv::LogLevel::kInfo, "main", "ready");
    log.log(snbv::LogLevel::kDebug, "main", "detail");
    log.drain();
  }
  ::close(fds[1]);
  char buf[512] = {};
  const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
  ::close(fds[0]);
  if (n > 0) out.assign(buf, static_cast<std::size_t>(n));
  return out;
}

}  // namespace

TEST(JournalStream, PriorityPrefixesWhenStderrIsTheJournal) {
  // A pipe stands in for journald's stream socket: what counts is that JOURNAL_STREAM
  // names the descriptor's device and inode, as systemd sets it (systemd.exec(5),
  // "$JOURNAL_STREAM"; priorities as in sd-daemon(3): <3> error, <4> warning, <6> info, <7> debug).
  JournalStreamEnv env;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  env.set(JournalStreamEnv::devIno(fds[1]));
  EXPECT_TRUE(snbv::isJournalStream(fds[1]));
  {
    snbv::ManualClock clock(snbv::TimePoint(1s));
    snbv::FdLogSink sink(fds[1]);
    EXPECT_TRUE(sink.priorityPrefix());
    snbv::Logger log(clock, sink, 8, snbv::LogLevel::kDebug);
    log.log(snbv::LogLevel::kError, "link", "bus off");
    log.log(snbv::LogLevel::kWarn, "link", "autopilot silent");
    log.log(snbv::LogLevel::kInfo, "main", "ready");
    log.log(snbv::LogLevel::kDebug, "main", "detail");
    log.drain();
  }
  ::close(fds[1]);
  char buf[512] = {};
  const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
  ::close(fds[0]);
  ASSERT_GT(n, 0);
  EXPECT_STREQ(buf,
               "<3>[     1.000000] E link: bus off\n"
               "<4>[     1.000000] W link: autopilot silent\n"
               "<6>[     1.000000] I main: ready\n"
               "<7>[     1.000000] D main: detail\n");
}

TEST(JournalStream, NoPrefixWithoutTheVariableOrOnAnotherStream) {
  JournalStreamEnv env;
  env.unset();
  EXPECT_EQ(logEveryLevel(),
            "[     1.000000] E link: bus off\n"
            "[     1.000000] W link: autopilot silent\n"
            "[     1.000000] I main: ready\n"
            "[     1.000000] D main: detail\n");
  // The variable names some other stream (stderr redirected after systemd set it).
  int other[2];
  ASSERT_EQ(::pipe(other), 0);
  env.set(JournalStreamEnv::devIno(other[1]));
  EXPECT_EQ(logEveryLevel().rfind("[     1.000000] E link: bus off\n", 0), 0u);
  ::close(other[0]);
  ::close(other[1]);
}

TEST(JournalStream, MalformedVariableMeansNoJournal) {
  JournalStreamEnv env;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string good = JournalStreamEnv::devIno(fds[1]);
  const std::string dev = good.substr(0, good.find(':'));
  const std::string ino = good.substr(good.find(':') + 1);
  env.set(good);
  EXPECT_TRUE(snbv::isJournalStream(fds[1]));
  for (const std::string& bad :
       {std::string(""), std::string(":"), dev + ":", ":" + ino, dev, good + ":1", dev + ":" + ino + "x",
        " " + good, dev + ":-" + ino, dev + ":99999999999999999999999999" + ino}) {
    env.set(bad);
    EXPECT_FALSE(snbv::isJournalStream(fds[1])) << "JOURNAL_STREAM='" << bad << "'";
  }
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(JournalStream, PriorityOfEachLevel) {
  EXPECT_EQ(snbv::journalPriority(snbv::LogLevel::kError), 3);
  EXPECT_EQ(snbv::journalPriority(snbv::LogLevel::kWarn), 4);
  EXPECT_EQ(snbv::journalPriority(snbv::LogLevel::kInfo), 6);
  EXPECT_EQ(snbv::journalPriority(snbv::LogLevel::kDebug), 7);
}
