#include "launch/restart_policy.h"

#include <gtest/gtest.h>

#include <csignal>

namespace legged::launch {
namespace {

TEST(RestartPolicy, OnFailureRestartsUpToTheLimitWithDoublingBackoff) {
  const RestartPolicy p{RestartMode::kOnFailure, 3, 100};
  const int expected_delay[] = {100, 200, 400};
  for (int k = 0; k < 3; ++k) {
    const RestartDecision d = decide_restart(p, k);
    EXPECT_TRUE(d.restart) << k;
    EXPECT_EQ(d.delay_ms, expected_delay[k]) << k;
  }
  const RestartDecision out = decide_restart(p, 3);
  EXPECT_FALSE(out.restart);
  EXPECT_EQ(out.why_not, "restart limit 3 reached");
}

TEST(RestartPolicy, NeverNeverRestarts) {
  const RestartDecision d = decide_restart({RestartMode::kNever, 3, 100}, 0);
  EXPECT_FALSE(d.restart);
  EXPECT_EQ(d.why_not, "--restart never");
}

TEST(RestartPolicy, NoRestartsAllowedAbortsAtTheFirstFailure) {
  EXPECT_FALSE(decide_restart({RestartMode::kOnFailure, 0, 100}, 0).restart);
}

TEST(RestartPolicy, BackoffIsCappedAndMayBeZero) {
  const RestartPolicy p{RestartMode::kOnFailure, 100, 5000};
  EXPECT_EQ(decide_restart(p, 0).delay_ms, 5000);
  EXPECT_EQ(decide_restart(p, 1).delay_ms, kMaxBackoffMs);
  EXPECT_EQ(decide_restart(p, 60).delay_ms, kMaxBackoffMs);  // no overflow
  EXPECT_EQ(decide_restart({RestartMode::kOnFailure, 3, 0}, 2).delay_ms, 0);
}

TEST(RestartPolicy, ParsesAndChecksItsOptions) {
  EXPECT_EQ(*parse_restart_mode("on-failure"), RestartMode::kOnFailure);
  EXPECT_EQ(*parse_restart_mode("never"), RestartMode::kNever);
  auto bad = parse_restart_mode("always");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "--restart: 'always' must be on-failure or never");
  EXPECT_TRUE(check_restart_policy({}).ok());
  EXPECT_EQ(check_restart_policy({RestartMode::kOnFailure, -1, 100}).message().rfind("--max-restarts: ", 0), 0u);
  EXPECT_EQ(check_restart_policy({RestartMode::kOnFailure, 101, 100}).message().rfind("--max-restarts: ", 0), 0u);
  EXPECT_EQ(check_restart_policy({RestartMode::kOnFailure, 3, -1}).message().rfind("--restart-backoff-ms: ", 0), 0u);
  EXPECT_EQ(check_restart_policy({RestartMode::kOnFailure, 3, 10001}).message().rfind("--restart-backoff-ms: ", 0),
            0u);
}

TEST(RestartPolicy, DescribesHowAChildEnded) {
  EXPECT_EQ(describe_exit(137, SIGKILL), "killed by signal 9 (SIGKILL)");
  EXPECT_EQ(describe_exit(139, SIGSEGV), "killed by signal 11 (SIGSEGV)");
  EXPECT_EQ(describe_exit(3, 0), "exited with code 3");
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
  EXPECT_EQ(signal_name(64), "SIG64");
}

}  // namespace
}  // namespace legged::launch
