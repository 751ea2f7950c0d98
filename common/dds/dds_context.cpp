#include "common/dds/dds_context.h"


#include <cstdlib>
#include <filesystem>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>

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

 private:
  mutable std::mutex mu_;
  std::vector<std::string> names_;
};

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

Expected<std::unique_ptr<DdsContext>> DdsContext::create(int domain_id, const std::string& profile_path,
                                                         const std::string& participant_name, int participant_id) {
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

  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("legged_participant", qos) != ReturnCode_t::RETCODE_OK) {
    return Status::Error(profile_path + ": has no participant profile 'legged_participant'");
  }
  qos.name(participant_name);
  if (participant_id >= 0) qos.wire_protocol().participant_id = participant_id;
  fdds::StatusMask mask = fdds::StatusMask::none();
  ctx->participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain_id), qos,
                                                  ctx->listener_.get(), mask);
  if (!ctx->participant_) return Status::Error("dds: cannot create a participant on domain " + std::to_string(domain_id));
  ctx->publisher_ = ctx->participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ctx->subscriber_ = ctx->participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!ctx->publisher_ || !ctx->subscriber_) return Status::Error("dds: cannot create publisher/subscriber");
  return ctx;
}

DdsContext::~DdsContext() {
  if (!participant_) return;
  for (auto* w : writers_) publisher_->delete_datawriter(w);
  for (auto* r : readers_) subscriber_->delete_datareader(r);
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

Expected<fdds::DataWriter*> DdsContext::create_writer(fdds::Topic* topic, const std::string& profile) {
  fdds::DataWriter* w = publisher_->create_datawriter_with_profile(topic, profile);
  if (!w) return Status::Error("dds: cannot create writer for " + topic->get_name() + " with QoS profile '" + profile + "'");
  writers_.push_back(w);
  return w;
}

Expected<fdds::DataReader*> DdsContext::create_reader(fdds::TopicDescription* topic, const std::string& profile) {
  fdds::DataReader* r = subscriber_->create_datareader_with_profile(topic, profile);
  if (!r) {
    return Status::Error("dds: cannot create reader for " + topic->get_name() + " with QoS profile '" + profile + "'");
  }
  readers_.push_back(r);
  return r;
}

std::vector<std::string> DdsContext::participant_names_seen() const { return listener_->names(); }

}  // namespace legged::dds
