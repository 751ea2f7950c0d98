// security_probe: a stand-in intruder for the security tests. It joins a
// match's domain with the raw Fast DDS API (none of common/dds's own
// checks), with no certificate or with an identity's files from a keys
// directory (not checked beforehand, so only the plugins and the peers
// judge them), and tries one thing for --seconds:
//
//   write-referee-command   publishes `goal red` RefereeCommands (ids probe/N)
//   write-game-state        publishes a forged GameState (revision 1000000, score 9-9)
//   write-actuator          publishes ActuatorCommands for robot --as (a wire
//                           id's name, "red-2") in --partition
//   read-team               reads legged/TeamMessage/<--team> on all six robot partitions
//                           (the secure robots' writers), or with --default-partition on
//                           the default one (plain robots' writers)
//
// It prints one JSON line: {"participant": bool, "endpoint": bool (writer or
// reader created), "matched": the most peers matched at once, "written" or
// "samples": how many}. Exit 0 when it ran, 2 on bad arguments.
#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "actuatorPubSubTypes.h"
#include "common/core/robot_id.h"
#include "common/dds/dds_context.h"
#include "common/dds/security_identity.h"
#include "common/dds/security_settings.h"
#include "gamePubSubTypes.h"
#include "refereePubSubTypes.h"
#include "teamPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  int domain = -1;
  std::string profile, keys_dir, identity, action, as_robot = "red-2", partition, team = "blue";
  double seconds = 5.0;
  bool default_partition = false;
};

int usage(const std::string& what) {
  std::fprintf(stderr, "error: security_probe: %s\n", what.c_str());
  return 2;
}

template <typename T>
void emit_json(bool participant, bool endpoint, int matched, const char* count_name, T count) {
  std::printf("{\"participant\": %s, \"endpoint\": %s, \"matched\": %d, \"%s\": %lld}\n", participant ? "true" : "false",
              endpoint ? "true" : "false", matched, count_name, static_cast<long long>(count));
  std::fflush(stdout);
}

std::optional<legged::RobotId> robot_named(const std::string& name) {
  for (uint32_t w = 0; w < 6; ++w) {
    if (legged::RobotId::from_wire(w)->name() == name) return legged::RobotId::from_wire(w);
  }
  return std::nullopt;
}

int run_writer(fdds::DomainParticipant* p, const Args& a, fdds::TypeSupport type, const std::string& topic_name,
               const std::string& profile, const std::function<void(void*, int)>& fill, void* sample) {
  type.register_type(p);
  fdds::Topic* topic = p->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
  if (!a.partition.empty()) pq.partition().push_back(a.partition.c_str());
  fdds::Publisher* pub = topic ? p->create_publisher(pq) : nullptr;
  fdds::DataWriter* w = pub ? pub->create_datawriter_with_profile(topic, profile) : nullptr;
  if (!w) {
    emit_json(true, false, 0, "written", 0);
    return 0;
  }
  int matched = 0, written = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(a.seconds);
  while (Clock::now() < end) {
    fdds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    matched = std::max(matched, st.current_count);
    fill(sample, written);
    if (w->write(sample)) ++written;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  emit_json(true, true, matched, "written", written);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if (k == "--domain") a.domain = std::atoi(next().c_str());
    else if (k == "--dds-profile") a.profile = next();
    else if (k == "--keys-dir") a.keys_dir = next();
    else if (k == "--identity") a.identity = next();
    else if (k == "--as") a.as_robot = next();
    else if (k == "--partition") a.partition = next();
    else if (k == "--team") a.team = next();
    else if (k == "--seconds") a.seconds = std::atof(next().c_str());
    else if (k == "--default-partition") a.default_partition = true;
    else if (k[0] != '-' && a.action.empty()) a.action = k;
    else return usage("unknown argument '" + k + "'");
  }
  if (a.domain < 0 || a.domain > 232) return usage("--domain: 0..232 needed");
  if (a.profile.empty()) return usage("--dds-profile: needed");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(a.profile) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    return usage("--dds-profile: cannot load " + a.profile);
  }
  // The transports of the secure match it probes: the profile's secure
  // variant where it has one (a real intruder picks what reaches its target).
  fdds::DomainParticipantQos qos;
  legged::dds::participant_qos_from_profile(true, &qos);
  qos.name("security probe");
  if (!a.identity.empty()) {
    auto id = legged::dds::parse_identity(a.identity);
    if (!id) return usage("--identity: " + id.status().message());
    legged::dds::SecuritySettings s;
    s.enabled = true;
    s.identity = *id;
    s.paths = legged::dds::credential_paths(a.keys_dir, *id);
    legged::dds::add_security_properties(qos, s);
  }
  fdds::DomainParticipant* p = factory->create_participant(a.domain, qos);
  if (!p) {
    emit_json(false, false, 0, "written", 0);
    return 0;
  }
  int code = 0;
  if (a.action == "write-referee-command") {
    legged::msg::RefereeCommand c;
    code = run_writer(p, a, fdds::TypeSupport(new legged::msg::RefereeCommandPubSubType()), "legged/RefereeCommand",
                      "referee_command_writer",
                      [](void* s, int n) {
                        auto* command = static_cast<legged::msg::RefereeCommand*>(s);
                        command->command_id("probe/" + std::to_string(n));
                        command->verb("goal");
                        command->args({"red"});
                      },
                      &c);
  } else if (a.action == "write-game-state") {
    legged::msg::GameState g;
    code = run_writer(p, a, fdds::TypeSupport(new legged::msg::GameStatePubSubType()), "legged/GameState",
                      "game_state_writer",
                      [](void* s, int n) {
                        auto* game = static_cast<legged::msg::GameState*>(s);
                        game->revision(1000000 + n);
                        game->tick(0);
                        game->teams()[0].score(9);
                        game->teams()[1].score(9);
                      },
                      &g);
  } else if (a.action == "write-actuator") {
    auto victim = robot_named(a.as_robot);
    if (!victim) return usage("--as: not a robot name (red-1 .. blue-3)");
    legged::msg::ActuatorCommand c;
    const uint16_t wire = victim->wire();
    code = run_writer(p, a, fdds::TypeSupport(new legged::msg::ActuatorCommandPubSubType()), "legged/ActuatorCommand",
                      "actuator_command_writer",
                      [wire](void* s, int n) {
                        auto* command = static_cast<legged::msg::ActuatorCommand*>(s);
                        command->robot_id(wire);
                        command->tick(n);
                      },
                      &c);
  } else if (a.action == "read-team") {
    fdds::TypeSupport type(new legged::msg::TeamMessagePubSubType());
    type.register_type(p);
    fdds::Topic* topic = p->create_topic("legged/TeamMessage/" + a.team, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
    if (!a.default_partition) {
      for (const auto& part : legged::dds::all_robot_partitions()) sq.partition().push_back(part.c_str());
    }
    fdds::Subscriber* sub = topic ? p->create_subscriber(sq) : nullptr;
    fdds::DataReader* r = sub ? sub->create_datareader_with_profile(topic, "team_message_reader") : nullptr;
    if (!r) {
      emit_json(true, false, 0, "samples", 0);
    } else {
      int matched = 0;
      long long samples = 0;
      legged::msg::TeamMessage m;
      fdds::SampleInfo info;
      const auto end = Clock::now() + std::chrono::duration<double>(a.seconds);
      while (Clock::now() < end) {
        fdds::SubscriptionMatchedStatus st;
        r->get_subscription_matched_status(st);
        matched = std::max(matched, st.current_count);
        while (r->take_next_sample(&m, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
          if (info.valid_data) ++samples;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      emit_json(true, true, matched, "samples", samples);
    }
  } else {
    return usage("unknown action '" + a.action + "'");
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  return code;
}
