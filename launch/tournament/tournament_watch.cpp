#include "launch/tournament/tournament_watch.h"

#include <chrono>

#include "common/dds/dds_context.h"
#include "common/dds/topics.h"
#include "tournamentPubSubTypes.h"

namespace legged::launch {

struct TournamentWatch::Impl {
  std::unique_ptr<dds::DdsContext> ctx;
  dds::TopicReader<msg::TournamentState, msg::TournamentStatePubSubType> reader;
};

TournamentWatch::TournamentWatch() : impl_(std::make_unique<Impl>()) {}
TournamentWatch::~TournamentWatch() = default;

Expected<std::unique_ptr<TournamentWatch>> TournamentWatch::create(int domain_id, const std::string& dds_profile) {
  std::unique_ptr<TournamentWatch> w(new TournamentWatch());
  auto ctx = dds::DdsContext::create(domain_id, dds_profile, "legged tournament watch");
  if (!ctx) return ctx.status();
  w->impl_->ctx = std::move(*ctx);
  if (Status s = w->impl_->reader.init(*w->impl_->ctx, dds::kTournamentState.name, dds::kTournamentState.reader_profile);
      !s.ok()) {
    return s;
  }
  return w;
}

bool TournamentWatch::poll() {
  bool newer = false;
  impl_->reader.take_all([&](const msg::TournamentState& m) {
    if (!latest_ || m.revision() > latest_->revision()) {
      latest_ = m;
      newer = true;
    }
  });
  return newer;
}

bool TournamentWatch::wait_and_poll(int timeout_ms) {
  impl_->reader.wait(std::chrono::milliseconds(timeout_ms));
  return poll();
}

}  // namespace legged::launch
