// Where a lockstep tick's wall time goes, for the match-throughput
// benchmark: the world's own work (cameras, sensors, publishing, physics),
// waiting for the robots' commands (their compute plus DDS), and the extra
// wait for the referee's answer after the last robot's (the referee works
// in parallel with the robots), and of the world's work the part spent on
// its journal. Measurement only: wall time never
// enters a decision.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>

namespace legged::worldsim {

class TickTiming {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;

  // t0 truth published, t1 frames published, t2 commands collected,
  // t3 referee's answer applied (it worked while the robots did), t4
  // physics stepped.
  void add(TimePoint t0, TimePoint t1, TimePoint t2, TimePoint t3, TimePoint t4) {
    world_ns_ += ns(t0, t1) + ns(t3, t4);
    robot_wait_ns_ += ns(t1, t2);
    referee_wait_ns_ += ns(t2, t3);
    ++ticks_;
  }

  // The part of the world's own work spent journaling the tick (encoding,
  // appending and flushing its record; --journal), from `a` to `b`.
  void add_journal(TimePoint a, TimePoint b) { journal_ns_ += ns(a, b); }

  // Writes {"ticks","world_us_per_tick","referee_wait_us_per_tick",
  // "robot_wait_us_per_tick","journal_us_per_tick"}; an empty path writes
  // nothing.
  bool write(const std::string& path) const {
    if (path.empty()) return true;
    std::ofstream out(path);
    const double n = ticks_ > 0 ? static_cast<double>(ticks_) : 1.0;
    out << "{\"ticks\": " << ticks_ << ", \"world_us_per_tick\": " << world_ns_ / n / 1e3
        << ", \"referee_wait_us_per_tick\": " << referee_wait_ns_ / n / 1e3
        << ", \"robot_wait_us_per_tick\": " << robot_wait_ns_ / n / 1e3
        << ", \"journal_us_per_tick\": " << journal_ns_ / n / 1e3 << "}\n";
    return static_cast<bool>(out);
  }

 private:
  static int64_t ns(TimePoint a, TimePoint b) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count();
  }
  int64_t ticks_ = 0;
  int64_t world_ns_ = 0;
  int64_t referee_wait_ns_ = 0;
  int64_t robot_wait_ns_ = 0;
  int64_t journal_ns_ = 0;
};

}  // namespace legged::worldsim
