#include "launch/view/live_source.h"

#include <array>
#include <mutex>

#include "common/core/robot_id.h"
#include "common/dds/bounded_pubsub.h"
#include "common/dds/dds_context.h"
#include "common/dds/topics.h"
#include "gamePubSubTypes.h"
#include "refereePubSubTypes.h"
#include "sensorPubSubTypes.h"
#include "statusPubSubTypes.h"
#include "worldPubSubTypes.h"

namespace legged::launch::view {

namespace msg = legged::msg;

// RobotStatus is unkeyed and all six robots write it each tick: a reader
// that keeps several samples loses none between two callbacks.
constexpr const char* kStatusReaderProfile = "scenario_robot_status_reader";

struct CameraFeed {
  dds::TopicReader<msg::SensorFrame, dds::Bounded<msg::SensorFramePubSubType>> reader;
  std::mutex mu;
  std::optional<msg::SensorFrame> newest;
};

struct LiveSource::Impl {
  std::unique_ptr<dds::DdsContext> ctx;
  dds::TopicReader<msg::WorldTruth, dds::Bounded<msg::WorldTruthPubSubType>> truth;
  dds::TopicReader<msg::GameState, msg::GameStatePubSubType> game;
  dds::TopicReader<msg::RefereeEvent, msg::RefereeEventPubSubType> events;
  dds::TopicReader<msg::RobotStatus, msg::RobotStatusPubSubType> status;
  std::array<std::unique_ptr<CameraFeed>, kRobots> cameras;
  bool status_watched = false;

  ~Impl() {
    truth.close_callbacks();
    game.close_callbacks();
    events.close_callbacks();
    status.close_callbacks();
    for (auto& c : cameras) {
      if (c) c->reader.close_callbacks();
    }
  }
};

LiveSource::LiveSource() : impl_(std::make_unique<Impl>()) {}

LiveSource::~LiveSource() { impl_.reset(); }

Expected<std::unique_ptr<LiveSource>> LiveSource::create(int domain_id, const std::string& dds_profile) {
  std::unique_ptr<LiveSource> s(new LiveSource());
  // Under DDS-Security the view reads as the monitor, whatever identity the
  // process holds (the launcher of `legged match --view` is the operator).
  auto security = dds::security_as(dds::SecurityIdentity::monitor());
  if (!security) return security.status();
  auto ctx = dds::DdsContext::create(domain_id, dds_profile, "legged view", -1, &*security);
  if (!ctx) return ctx.status();
  Impl& m = *s->impl_;
  m.ctx = std::move(*ctx);
  dds::DdsContext& c = *m.ctx;
  for (Status st : {m.truth.init(c, dds::kWorldTruth.name, dds::kWorldTruth.reader_profile),
                    m.game.init(c, dds::kGameState.name, dds::kGameState.reader_profile),
                    m.events.init(c, dds::kRefereeEvent.name, dds::kRefereeEvent.reader_profile)}) {
    if (!st.ok()) return st;
  }
  LatestState* state = &s->state_;
  m.truth.set_on_data(c, [&m, state] { m.truth.take_all([&](const msg::WorldTruth& t) { state->on_truth(t); }); });
  m.game.set_on_data(c, [&m, state] { m.game.take_all([&](const msg::GameState& g) { state->on_game(g); }); });
  m.events.set_on_data(c, [&m, state] { m.events.take_all([&](const msg::RefereeEvent& e) { state->on_event(e); }); });
  // Samples that came before the callbacks were set.
  m.truth.take_all([&](const msg::WorldTruth& t) { state->on_truth(t); });
  m.game.take_all([&](const msg::GameState& g) { state->on_game(g); });
  m.events.take_all([&](const msg::RefereeEvent& e) { state->on_event(e); });
  return s;
}

Status LiveSource::watch_statuses() {
  Impl& m = *impl_;
  if (m.status_watched) return Status::Ok();
  if (Status st = m.status.init(*m.ctx, dds::kRobotStatus.name, kStatusReaderProfile); !st.ok()) return st;
  LatestState* state = &state_;
  m.status.set_on_data(*m.ctx, [&m, state] {
    m.status.take_all([&](const msg::RobotStatus& r) { state->on_status(r); });
  });
  m.status_watched = true;
  return Status::Ok();
}

Status LiveSource::watch_camera(int wire) {
  if (wire < 0 || wire >= kRobots) return Status::Error("camera: no robot " + std::to_string(wire));
  auto& slot = impl_->cameras[static_cast<size_t>(wire)];
  if (slot) return Status::Ok();
  auto feed = std::make_unique<CameraFeed>();
  const std::string topic = dds::sensor_frame_topic(*RobotId::from_wire(static_cast<uint32_t>(wire)));
  if (Status st = feed->reader.init(*impl_->ctx, topic, dds::kSensorFrame.reader_profile); !st.ok()) return st;
  CameraFeed* f = feed.get();
  feed->reader.set_on_data(*impl_->ctx, [f] {
    f->reader.take_all([&](const msg::SensorFrame& frame) {
      std::lock_guard<std::mutex> lock(f->mu);
      if (!f->newest || frame.tick() >= f->newest->tick()) f->newest = frame;
    });
  });
  slot = std::move(feed);
  return Status::Ok();
}

std::optional<msg::SensorFrame> LiveSource::camera_frame_if_newer(int wire, int64_t* seen_tick) {
  if (wire < 0 || wire >= kRobots || !impl_->cameras[static_cast<size_t>(wire)]) return std::nullopt;
  CameraFeed& f = *impl_->cameras[static_cast<size_t>(wire)];
  std::lock_guard<std::mutex> lock(f.mu);
  if (!f.newest || f.newest->tick() <= *seen_tick) return std::nullopt;
  *seen_tick = f.newest->tick();
  return f.newest;
}

}  // namespace legged::launch::view
