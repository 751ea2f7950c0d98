#include "referee/app/referee_journal.h"

#include "common/journal/byte_codec.h"

namespace legged::referee {

namespace msg = legged::msg;
using journal::ByteReader;
using journal::ByteWriter;

std::string JournalHeader::difference_from(const JournalHeader& o) const {
  if (home != o.home) return "home " + home + ", not " + o.home;
  if (away != o.away) return "away " + away + ", not " + o.away;
  if (half_s != o.half_s) return "half " + std::to_string(half_s) + " s, not " + std::to_string(o.half_s);
  if (seed != o.seed) return "seed " + std::to_string(seed) + ", not " + std::to_string(o.seed);
  if (camera != o.camera) return "camera " + camera + ", not " + o.camera;
  if (manual != o.manual) return std::string(manual ? "a manual start" : "an automatic start");
  if (rules_text != o.rules_text) return "other rules";
  return "";
}

std::string encode_header(const JournalHeader& h) {
  ByteWriter w;
  w.put_string(h.home);
  w.put_string(h.away);
  w.put(h.half_s);
  w.put(h.seed);
  w.put_string(h.camera);
  w.put<uint8_t>(h.manual ? 1 : 0);
  w.put_string(h.rules_text);
  return w.take();
}

Expected<JournalHeader> decode_header(const std::string& payload) {
  ByteReader r(payload);
  JournalHeader h;
  h.home = r.get_string();
  h.away = r.get_string();
  h.half_s = r.get<double>();
  h.seed = r.get<uint64_t>();
  h.camera = r.get_string();
  h.manual = r.get<uint8_t>() != 0;
  h.rules_text = r.get_string();
  if (r.failed() || !r.at_end()) return Status::Error("the journal's header record is malformed");
  return h;
}

std::string encode_tick(const msg::WorldTruth& t, const std::vector<RefereeOrder>& orders) {
  ByteWriter w;
  w.put<int32_t>(t.tick());
  w.put(t.sim_time_s());
  w.put(t.ball_x_m());
  w.put(t.ball_y_m());
  w.put(t.ball_vx_mps());
  w.put(t.ball_vy_mps());
  w.put<uint8_t>(static_cast<uint8_t>(t.robots().size()));
  for (const msg::RobotTruth& r : t.robots()) {
    w.put<uint16_t>(r.robot_id());
    w.put(r.pose().x_m());
    w.put(r.pose().y_m());
    w.put(r.pose().heading_rad());
    w.put(r.vx_mps());
    w.put(r.vy_mps());
    w.put(r.omega_radps());
    w.put<uint8_t>(static_cast<uint8_t>((r.active() ? 1 : 0) | (r.answered() ? 2 : 0)));
  }
  w.put<uint8_t>(static_cast<uint8_t>(t.ball_in_goal()));
  w.put<uint8_t>(t.paused() ? 1 : 0);
  w.put<uint32_t>(t.controls_applied());
  w.put<uint64_t>(t.state_hash());
  w.put<uint16_t>(static_cast<uint16_t>(orders.size()));
  for (const RefereeOrder& o : orders) {
    w.put_string(o.command_id);
    w.put_string(o.verb);
    w.put<uint8_t>(static_cast<uint8_t>(o.args.size()));
    for (const std::string& a : o.args) w.put_string(a);
    w.put_string(o.reason);
  }
  return w.take();
}

Expected<JournalTick> decode_tick(const std::string& payload) {
  ByteReader r(payload);
  JournalTick j;
  msg::WorldTruth& t = j.truth;
  t.tick(r.get<int32_t>());
  t.sim_time_s(r.get<double>());
  t.ball_x_m(r.get<double>());
  t.ball_y_m(r.get<double>());
  t.ball_vx_mps(r.get<double>());
  t.ball_vy_mps(r.get<double>());
  const uint8_t robots = r.get<uint8_t>();
  if (robots > 6) return Status::Error("a tick record names " + std::to_string(robots) + " robots");
  for (uint8_t i = 0; i < robots && !r.failed(); ++i) {
    msg::RobotTruth rt;
    rt.robot_id(r.get<uint16_t>());
    rt.pose().x_m(r.get<double>());
    rt.pose().y_m(r.get<double>());
    rt.pose().heading_rad(r.get<double>());
    rt.vx_mps(r.get<double>());
    rt.vy_mps(r.get<double>());
    rt.omega_radps(r.get<double>());
    const uint8_t flags = r.get<uint8_t>();
    rt.active((flags & 1) != 0);
    rt.answered((flags & 2) != 0);
    t.robots().push_back(rt);
  }
  const uint8_t goal = r.get<uint8_t>();
  if (goal > static_cast<uint8_t>(msg::GOAL_BLUE)) return Status::Error("a tick record has a bad goal side");
  t.ball_in_goal(static_cast<msg::GoalSide>(goal));
  t.paused(r.get<uint8_t>() != 0);
  t.controls_applied(r.get<uint32_t>());
  t.state_hash(r.get<uint64_t>());
  const uint16_t orders = r.get<uint16_t>();
  for (uint16_t i = 0; i < orders && !r.failed(); ++i) {
    RefereeOrder o;
    o.command_id = r.get_string();
    o.verb = r.get_string();
    const uint8_t args = r.get<uint8_t>();
    for (uint8_t k = 0; k < args && !r.failed(); ++k) o.args.push_back(r.get_string());
    o.reason = r.get_string();
    j.orders.push_back(std::move(o));
  }
  if (r.failed() || !r.at_end()) return Status::Error("a tick record is malformed");
  return j;
}

}  // namespace legged::referee
