// The DDS glue's lock order (common/dds/dds_context.h, TopicReader::take_all)
// under real Fast DDS: a reader whose data callback takes samples and then
// a lock of ours, while another thread of the same process takes from the
// same reader at the same time, the way a robot's main thread does at its
// start. Fast DDS runs the callback with its reader's lock held; the glue
// once held a lock of its own around its take, and the two deadlocked
// (a robot that never answered a tick). Stress: thousands of samples
// written while both takers run; a deadlock fails the test after a bound
// instead of hanging it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <future>
#include <mutex>
#include <thread>

#include "common/dds/dds_context.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "tests/integration/process_runner.h"

namespace legged::itest {
namespace {

constexpr const char* kProfile = "configs/dds/loopback.xml";
constexpr int kSamples = 3000;

using GameReader = dds::TopicReader<msg::GameState, msg::GameStatePubSubType>;
using GameWriter = dds::TopicWriter<msg::GameState, msg::GameStatePubSubType>;

TEST(DdsGlue, TakingFromACallbackAndAnotherThreadAtOnceNeverDeadlocks) {
  auto ctx = dds::DdsContext::create(test_domain(7), kProfile, "legged lock-order test");
  ASSERT_TRUE(ctx.ok()) << ctx.status().message();
  const std::string topic = "legged/test/LockOrder";
  GameWriter writer;
  GameReader reader;
  ASSERT_TRUE(writer.init(**ctx, topic, dds::kGameState.writer_profile).ok());
  ASSERT_TRUE(reader.init(**ctx, topic, dds::kGameState.reader_profile).ok());

  std::mutex ours;  // what a process guards its state with (the robot's mu_)
  std::atomic<int> taken{0};
  int newest_tick = -1;  // under `ours`
  // The rule the glue documents: take first, then lock ours.
  auto take_then_lock = [&] {
    const auto samples = reader.take_samples();
    std::lock_guard<std::mutex> lock(ours);
    taken += static_cast<int>(samples.size());
    for (const msg::GameState& s : samples) newest_tick = std::max(newest_tick, static_cast<int>(s.tick()));
  };
  auto newest = [&] {
    std::lock_guard<std::mutex> lock(ours);
    return newest_tick;
  };
  reader.set_on_data(**ctx, take_then_lock);

  auto stress = std::async(std::launch::async, [&] {
    std::atomic<bool> done{false};
    std::thread other([&] {
      while (!done) take_then_lock();
    });
    msg::GameState s;
    for (int i = 0; i < kSamples; ++i) {
      s.tick(i);
      writer.write(s);
    }
    // The profile keeps the newest 8 (KEEP_LAST), so the last one written
    // must arrive, taken by one taker or the other.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (newest() < kSamples - 1 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    done = true;
    other.join();
    return newest();
  });
  if (stress.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    // The takers are deadlocked and cannot be joined: report and leave.
    std::fprintf(stderr, "DdsGlue: takers deadlocked after %d of %d samples\n", taken.load(), kSamples);
    std::fflush(stderr);
    std::_Exit(1);
  }
  EXPECT_EQ(stress.get(), kSamples - 1);
  EXPECT_GT(taken.load(), 0);
  reader.close_callbacks();
}

}  // namespace
}  // namespace legged::itest
