#include "common/dds/dds_context.h"


#include <cstdlib>
#include <filesystem>
#include <map>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "common/dds/security_settings.h"

namespace legged::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;
namespace fdds = eprosima::fastdds::dds;

class DdsContext::Listener : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    std::lock_guard<std::mutex> lock(mu_);
    const std::string name = info.info.m_participantName.to_string();
    if (info.status == Status::DISCOVERED_PARTICIPANT) {
      names_.push_back(name);
    } else if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
      for (auto it = names_.begin(); it != names_.end(); ++it) {
        if (*it == name) {
          names_.erase(it);
          break;
        }
      }
    }
  }
  std::vector<std::string> names() const {
    std::lock_guard<std::mutex> lock(mu_);
    return names_;
  }
  // Remote writers' partitions, by writer GUID: Fast DDS reports a writer
  // here before it matches it with a local reader, so a sample is never
  // taken from a writer not yet listed.
  void on_publisher_discovery(fdds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using Status = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    const eprosima::fastrtps::rtps::InstanceHandle_t handle(info.info.guid());
    std::lock_guard<std::mutex> lock(mu_);
    if (info.status == Status::REMOVED_WRITER) {
      writer_partitions_.erase(handle);
      return;
    }
    writer_partitions_[handle] = info.info.m_qos.m_partition.getNames();
  }
  bool writer_in_partition(const eprosima::fastrtps::rtps::InstanceHandle_t& writer, const std::string& partition) const {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = writer_partitions_.find(writer);
    return it != writer_partitions_.end() && it->second.size() == 1 && it->second.front() == partition;
  }

 private:
  mutable std::mutex mu_;
  std::vector<std::string> names_;
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, std::vector<std::string>> writer_partitions_;
};

namespace {

std::string partition_key(const std::vector<std::string>& partitions) {
  std::string key;
  for (const auto& p : partitions) key += p + "\n";
  return key;
}

}  // namespace

std::string default_profile_path(const std::string& config_dir) {
  if (const char* env = std::getenv("LEGGED_DDS_PROFILE"); env && *env) return env;
  return config_dir + "/dds/loopback.xml";
}

Status check_domain_id(int domain_id) {
  if (domain_id < 0 || domain_id > kMaxDomainId) {
    return Status::Error("--domain: " + std::to_string(domain_id) + " is out of range 0.." +
                         std::to_string(kMaxDomainId));
  }
  return Status::Ok();
}

bool participant_qos_from_profile(bool secure, fdds::DomainParticipantQos* qos) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (secure && factory->get_participant_qos_from_profile(kSecureParticipantProfile, *qos) == ReturnCode_t::RETCODE_OK) {
    return true;
  }
  return factory->get_participant_qos_from_profile(kParticipantProfile, *qos) == ReturnCode_t::RETCODE_OK;
}

Expected<std::unique_ptr<DdsContext>> DdsContext::create(int domain_id, const std::string& profile_path,
                                                         const std::string& participant_name, int participant_id,
                                                         const SecuritySettings* own_security) {
  if (Status s = check_domain_id(domain_id); !s.ok()) return s;
  if (!std::filesystem::exists(profile_path)) {
    return Status::Error(profile_path + ": DDS profile file not found");
  }
  auto* factory = DomainParticipantFactory::get_instance();
  // Profiles must be loaded before any default QoS is read (DESIGN 7).
  if (factory->load_XML_profiles_file(profile_path) != ReturnCode_t::RETCODE_OK) {
    return Status::Error(profile_path + ": cannot load the DDS XML profiles (malformed XML?)");
  }
  std::unique_ptr<DdsContext> ctx(new DdsContext());
  ctx->name_ = participant_name;
  ctx->domain_id_ = domain_id;
  ctx->listener_ = std::make_unique<Listener>();

  const SecuritySettings& security = own_security ? *own_security : process_security();
  fdds::DomainParticipantQos qos;
  if (!participant_qos_from_profile(security.enabled, &qos)) {
    return Status::Error(profile_path + ": has no participant profile '" + kParticipantProfile + "'");
  }
  qos.name(participant_name);
  if (participant_id >= 0) qos.wire_protocol().participant_id = participant_id;
  if (security.enabled) add_security_properties(qos, security);
  ctx->secure_ = security.enabled;
  ctx->identity_ = security.identity;
  fdds::StatusMask mask = fdds::StatusMask::none();
  ctx->participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos,
                                                  ctx->listener_.get(), mask);
  if (!ctx->participant_ && security.enabled) {
    return Status::Error("dds: the DDS-Security plugins refused the credentials of identity '" +
                         security.identity.name() + "' (" + security.paths.certificate + ")");
  }
  if (!ctx->participant_) return Status::Error("dds: cannot create a participant on domain " + std::to_string(domain_id));
  ctx->publisher_ = ctx->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ctx->subscriber_ = ctx->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!ctx->publisher_ || !ctx->subscriber_) return Status::Error("dds: cannot create publisher/subscriber");
  return ctx;
}

DdsContext::~DdsContext() {
  if (!participant_) return;
  for (auto& [p, w] : writers_) p->delete_datawriter(w);
  for (auto& [s, r] : readers_) s->delete_datareader(r);
  for (auto& [key, p] : partition_publishers_) participant_->delete_publisher(p);
  for (auto& [key, s] : partition_subscribers_) participant_->delete_subscriber(s);
  if (publisher_) participant_->delete_publisher(publisher_);
  if (subscriber_) participant_->delete_subscriber(subscriber_);
  for (auto* t : topics_) participant_->delete_topic(t);
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Expected<fdds::Topic*> DdsContext::topic_for(const std::string& name, fdds::TypeSupport& type) {
  for (auto* t : topics_) {
    if (t->get_name() == name) return t;
  }
  if (!participant_->find_type(type.get_type_name())) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      return Status::Error("dds: cannot register type " + type.get_type_name());
    }
  }
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) return Status::Error("dds: cannot create topic " + name);
  topics_.push_back(t);
  return t;
}

Expected<fdds::Publisher*> DdsContext::publisher_for(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return publisher_;
  auto& slot = partition_publishers_[partition_key(partitions)];
  if (!slot) {
    fdds::PublisherQos qos = fdds::PUBLISHER_QOS_DEFAULT;
    for (const auto& p : partitions) qos.partition().push_back(p.c_str());
    slot = participant_->create_publisher(qos);
    if (!slot) return Status::Error("dds: cannot create a publisher for partition " + partitions.front());
  }
  return slot;
}

Expected<fdds::Subscriber*> DdsContext::subscriber_for(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return subscriber_;
  auto& slot = partition_subscribers_[partition_key(partitions)];
  if (!slot) {
    fdds::SubscriberQos qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    for (const auto& p : partitions) qos.partition().push_back(p.c_str());
    slot = participant_->create_subscriber(qos);
    if (!slot) return Status::Error("dds: cannot create a subscriber for partitions " + partitions.front() + "...");
  }
  return slot;
}

Expected<fdds::DataWriter*> DdsContext::create_writer(fdds::Topic* topic, const std::string& profile) {
  // Under DDS-Security a robot writes its topics in its own partition; any
  // other writer of them stays in the default one (and the permissions
  // refuse it).
  std::vector<std::string> partitions;
  const SecurityIdentity& who = identity_;
  if (secure_ && who.robot && is_robot_written_topic(topic->get_name())) partitions = {robot_partition(*who.robot)};
  auto publisher = publisher_for(partitions);
  if (!publisher) return publisher.status();
  fdds::DataWriter* w = (*publisher)->create_datawriter_with_profile(topic, profile);
  if (!w && secure_) {
    return Status::Error("dds: identity '" + who.name() + "' may not write " + topic->get_name() +
                         " (refused by the DDS-Security permissions)");
  }
  if (!w) return Status::Error("dds: cannot create writer for " + topic->get_name() + " with QoS profile '" + profile + "'");
  writers_.emplace_back(*publisher, w);
  return w;
}

Expected<fdds::DataReader*> DdsContext::create_reader(fdds::TopicDescription* topic, const std::string& profile) {
  std::vector<std::string> partitions;
  if (secure_ && is_robot_written_topic(topic->get_name())) partitions = all_robot_partitions();
  auto subscriber = subscriber_for(partitions);
  if (!subscriber) return subscriber.status();
  fdds::DataReader* r = (*subscriber)->create_datareader_with_profile(topic, profile);
  if (!r && secure_) {
    return Status::Error("dds: identity '" + identity_.name() + "' may not read " +
                         topic->get_name() + " (refused by the DDS-Security permissions)");
  }
  if (!r) {
    return Status::Error("dds: cannot create reader for " + topic->get_name() + " with QoS profile '" + profile + "'");
  }
  readers_.emplace_back(*subscriber, r);
  return r;
}

bool DdsContext::sender_is_robot(const eprosima::fastrtps::rtps::InstanceHandle_t& writer, uint32_t robot_wire_id) const {
  if (!secure_) return true;
  const auto id = RobotId::from_wire(robot_wire_id);
  return id && listener_->writer_in_partition(writer, robot_partition(*id));
}

std::vector<std::string> DdsContext::participant_names_seen() const { return listener_->names(); }

}  // namespace legged::dds
