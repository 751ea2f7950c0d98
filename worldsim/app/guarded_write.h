// A DDS write that survives a dead reader.
//
// Fast DDS 2.9's data sharing (the per-tick topics, configs/dds/loopback.xml)
// wakes a reader through a mutex in the reader's own shared memory. A reader
// process that is SIGKILLed while it holds that mutex leaves it locked, and
// until the dead reader is unmatched (its participant's lease ends: 10 s in
// loopback.xml) every write to its topic blocks for about 1 s and then
// throws boost::interprocess::interprocess_exception ("Interprocess mutex
// timeout when locking"). Uncaught, that ends the writing process: a robot
// killed at the wrong instant would take the world down with it.
//
// GuardedWriter::write() catches it: the write counts as failed, and the
// writer is then skipped (no write, no second 1 s stall) for as long as its
// matched-reader count stays what it was when the write threw; once a
// reader comes (a restarted robot) or goes (the dead one unmatched), writing
// is tried again. So a dead reader costs the world at most about 1 s per
// change of its topic's matches, not 1 s per tick.
//
// Not thread-safe: one per writer, used from the world's main thread.
#pragma once

#include <cstdio>
#include <exception>
#include <string>
#include <utility>

namespace legged::worldsim {

class GuardedWriter {
 public:
  // `what` names the topic in the message.
  void set_name(std::string what) { what_ = std::move(what); }

  // True while the writer is skipped after a throw (the throw was reported).
  bool blocked() const { return blocked_; }

  // False when DDS refused the sample, the write threw, or the writer is
  // skipped after a throw.
  template <typename Writer, typename Sample>
  bool write(Writer& writer, const Sample& sample) {
    if (blocked_) {
      if (writer.matched() == blocked_matched_) return false;
      blocked_ = false;
    }
    try {
      return writer.write(sample);
    } catch (const std::exception& e) {
      blocked_ = true;
      blocked_matched_ = writer.matched();
      std::fprintf(stderr,
                   "worldsim: writing %s failed (%s): a reader died holding its shared-memory lock; "
                   "not written until its readers change\n",
                   what_.c_str(), e.what());
      return false;
    }
  }

 private:
  std::string what_ = "a sample";
  bool blocked_ = false;
  int blocked_matched_ = 0;
};

}  // namespace legged::worldsim
