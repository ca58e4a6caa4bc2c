#include "net/auth_throttle.h"

#include <gtest/gtest.h>

#include "net/log_limiter.h"

namespace classmate::net {
namespace {

AuthThrottleConfig Config() {
  AuthThrottleConfig c;
  c.free_failures = 3;
  c.first_wait = 1.0;
  c.max_wait = 8.0;
  c.forget_after = 100.0;
  c.max_sources = 4;
  return c;
}

TEST(AuthThrottle, FreeFailuresThenAWaitThatDoublesUpToTheCap) {
  AuthThrottle t(Config());
  const std::string a = "10.0.0.5";
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(t.WaitFor(a, 10.0), 0.0);
    t.OnFailure(a, 10.0);
  }
  EXPECT_EQ(t.WaitFor(a, 10.0), 0.0);  // three failures are free
  t.OnFailure(a, 10.0);                // the fourth: wait 1 s
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 10.5), 0.5);
  EXPECT_EQ(t.WaitFor(a, 11.0), 0.0);
  t.OnFailure(a, 11.0);
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 11.0), 2.0);
  t.OnFailure(a, 13.0);
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 13.0), 4.0);
  t.OnFailure(a, 17.0);
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 17.0), 8.0);
  for (int i = 0; i < 100; ++i) t.OnFailure(a, 25.0);  // no overflow, capped
  EXPECT_DOUBLE_EQ(t.WaitFor(a, 25.0), 8.0);
}

TEST(AuthThrottle, OtherSourcesAreNotAffected) {
  AuthThrottle t(Config());
  for (int i = 0; i < 6; ++i) t.OnFailure("10.0.0.5", 1.0);
  EXPECT_GT(t.WaitFor("10.0.0.5", 1.0), 0.0);
  EXPECT_EQ(t.WaitFor("10.0.0.6", 1.0), 0.0);
}

TEST(AuthThrottle, SuccessAndQuietTimeStartAfresh) {
  AuthThrottle t(Config());
  for (int i = 0; i < 5; ++i) t.OnFailure("a", 1.0);
  t.OnSuccess("a");
  EXPECT_EQ(t.WaitFor("a", 1.0), 0.0);
  t.OnFailure("a", 1.0);
  EXPECT_EQ(t.WaitFor("a", 1.0), 0.0);  // the first free failure again

  for (int i = 0; i < 5; ++i) t.OnFailure("b", 1.0);
  t.OnFailure("b", 200.0);  // more than forget_after later: counts as the first
  EXPECT_EQ(t.WaitFor("b", 200.0), 0.0);
}

TEST(AuthThrottle, RemembersABoundedNumberOfSources) {
  AuthThrottle t(Config());
  for (int i = 0; i < 50; ++i) t.OnFailure("10.0.1." + std::to_string(i), i);
  EXPECT_LE(t.sources(), 4u);
}

TEST(AuthThrottle, AnIpv6HostCountsAsItsSlash64) {
  EXPECT_EQ(AuthSource("10.1.2.3"), "10.1.2.3");
  EXPECT_EQ(AuthSource("::ffff:10.1.2.3"), "10.1.2.3");
  EXPECT_EQ(AuthSource("2001:db8:1:2:aaaa::1"), AuthSource("2001:db8:1:2:bbbb::7"));
  EXPECT_NE(AuthSource("2001:db8:1:2::1"), AuthSource("2001:db8:1:3::1"));
  EXPECT_EQ(AuthSource("2001:db8:1:2::1"), "2001:db8:1:2::/64");
  EXPECT_EQ(AuthSource("?"), "?");
}

TEST(LogLimiter, ABurstThenAFewLinesAndTheRestIsCounted) {
  LogLimitConfig c;
  c.burst = 3;
  c.lines_per_second = 1.0;
  c.summary_after = 5.0;
  LogLimiter log(c);
  std::uint64_t held = 0;
  int written = 0;
  for (int i = 0; i < 1000; ++i) written += log.Allow("AUTH_FAILED", 0.001 * i, &held) ? 1 : 0;  // one second
  EXPECT_LE(written, 5);
  EXPECT_GE(written, 3);
  EXPECT_EQ(log.held_back_total(), static_cast<std::uint64_t>(1000 - written));
  EXPECT_TRUE(log.Allow("OVERLOADED", 0.5, &held));  // categories are apart
  EXPECT_TRUE(log.Allow("AUTH_FAILED", 3.0, &held));
  EXPECT_GE(held, 990u);  // told with the next line
}

TEST(LogLimiter, HeldBackLinesAreSummedUpWhenTheFloodStops) {
  LogLimitConfig c;
  c.burst = 1;
  c.lines_per_second = 0.01;
  c.summary_after = 5.0;
  LogLimiter log(c);
  std::uint64_t held = 0;
  for (int i = 0; i < 20; ++i) log.Allow("HANDSHAKE_TIMEOUT", 1.0, &held);
  EXPECT_TRUE(log.Summaries(2.0).empty());
  const auto lines = log.Summaries(6.5);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("19 more 'HANDSHAKE_TIMEOUT' lines held back"), std::string::npos) << lines[0];
  EXPECT_TRUE(log.Summaries(20.0).empty());
}

}  // namespace
}  // namespace classmate::net
