// DDS glue: one participant per process, created from the XML profiles in
// configs/dds/ (DESIGN section 7), and typed topic writers and readers whose
// QoS comes from the named XML profiles.
//
// - DdsContext::create loads the profile file with
//   DomainParticipantFactory::load_XML_profiles_file *before* any QoS is
//   read (otherwise the profile is silently ignored), checks the domain id
//   (0..232), and creates the participant from profile "legged_participant"
//   (kParticipantProfile), or with DDS-Security from
//   "legged_participant_secure" (kSecureParticipantProfile) where the file
//   has it. The default profile keeps all traffic on shared memory; its
//   secure variant adds UDP on 127.0.0.1.
// - Every DDS return code is checked; failures come back as Status.
// - Peers: the participant's name is announced in discovery, and
//   participant_names_seen() lists the names of the peers discovered so far
//   (used to refuse a second robot with the same team and player).
//
// - DDS-Security: when the process configured it (security_settings.h),
//   the participant authenticates, is access-controlled and protects its
//   traffic; writers of the topics robots write go into the robot's own
//   partition, their readers listen on all six, and a sample whose
//   robot_id is not its writer's partition is dropped (security_identity.h).
//
// Destruction deletes all entities in reverse order of creation.
#pragma once

#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/core/status.h"
#include "common/dds/security_identity.h"
#include "common/dds/security_settings.h"

namespace legged::dds {

inline constexpr const char* kParticipantProfile = "legged_participant";
inline constexpr const char* kSecureParticipantProfile = "legged_participant_secure";

// The participant QoS of the loaded profiles: kSecureParticipantProfile when
// `secure` and the profiles have it, else kParticipantProfile. False when
// neither is there. The profile file must be loaded first.
bool participant_qos_from_profile(bool secure, eprosima::fastdds::dds::DomainParticipantQos* qos);

constexpr int kMaxDomainId = 232;

// The default profile file: $LEGGED_DDS_PROFILE, else configs/dds/loopback.xml.
std::string default_profile_path(const std::string& config_dir);

// The participant id of a process's restart number `incarnation` (>= 1),
// `slot` 0..5 for the robots by wire id, 6 the world, 7 the referee. Fast
// DDS derives a participant's shared-memory port from its id, and a process
// restarted after a SIGKILL that took the lowest free id would take its
// predecessor's, whose port segment the dead process left behind and its
// peers still write into: it would hear nothing. Restarts alternate between
// two banks of ids above those first starts take (16..23 and 24..31, by
// slot), below the 32 ids the loopback profile's unicast discovery reaches
// (maxInitialPeersRange).
constexpr int kWorldParticipantSlot = 6;
constexpr int kRefereeParticipantSlot = 7;
inline int restart_participant_id(int slot, int incarnation) { return 16 + (incarnation % 2) * 8 + slot; }

// "error"-free check of a domain id: Status naming the flag on failure.
Status check_domain_id(int domain_id);

// Calls a function from DDS's own receive thread when samples arrive, until
// close(): close() waits for a call in flight and lets none start after it,
// so the function's owner may then be destroyed. The listener object itself
// is owned by the DdsContext and outlives the DDS reader that calls it.
class DataCallbackListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit DataCallbackListener(std::function<void()> on_data) : on_data_(std::move(on_data)) {}
  // An exception out of the callback (Fast DDS's shared-memory locks throw
  // when a peer died holding one: see TopicWriter::write) is reported and
  // dropped here; it would otherwise end the process from DDS's thread.
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    std::lock_guard<std::mutex> lock(gate_);
    if (!open_) return;
    try {
      on_data_();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dds: a data callback failed (%s); samples are taken again on the next arrival\n", e.what());
    }
  }
  void close() {
    std::lock_guard<std::mutex> lock(gate_);
    open_ = false;
  }

 private:
  std::mutex gate_;
  bool open_ = true;
  std::function<void()> on_data_;
};

class DdsContext {
 public:
  // `participant_id` -1 lets Fast DDS pick the lowest free one; a process
  // restarted after a SIGKILL passes one its dead predecessor did not use
  // (see restart_participant_id()). `security` null: the process's
  // (process_security()); else this participant's own, e.g. security_as().
  static Expected<std::unique_ptr<DdsContext>> create(int domain_id, const std::string& profile_path,
                                                      const std::string& participant_name, int participant_id = -1,
                                                      const SecuritySettings* security = nullptr);
  ~DdsContext();
  DdsContext(const DdsContext&) = delete;
  DdsContext& operator=(const DdsContext&) = delete;

  // The topic of the given name and type, created on first use.
  template <typename PubSubType>
  Expected<eprosima::fastdds::dds::Topic*> topic(const std::string& name) {
    eprosima::fastdds::dds::TypeSupport type(new PubSubType());
    return topic_for(name, type);
  }

  Expected<eprosima::fastdds::dds::DataWriter*> create_writer(eprosima::fastdds::dds::Topic* topic,
                                                              const std::string& profile);
  Expected<eprosima::fastdds::dds::DataReader*> create_reader(eprosima::fastdds::dds::TopicDescription* topic,
                                                              const std::string& profile);

  // A callback listener owned by this context (see DataCallbackListener).
  DataCallbackListener* make_listener(std::function<void()> on_data) {
    listeners_.push_back(std::make_unique<DataCallbackListener>(std::move(on_data)));
    return listeners_.back().get();
  }

  std::vector<std::string> participant_names_seen() const;
  const std::string& name() const { return name_; }
  int domain_id() const { return domain_id_; }

  // True when this participant runs with DDS-Security.
  bool secure() const { return secure_; }
  // Under DDS-Security, whether a sample of a robot-written topic that
  // claims robot `robot_wire_id` came from a writer in that robot's
  // partition (`writer` is SampleInfo::publication_handle). Always true
  // without security.
  bool sender_is_robot(const eprosima::fastrtps::rtps::InstanceHandle_t& writer, uint32_t robot_wire_id) const;

 private:
  class Listener;
  DdsContext() = default;
  Expected<eprosima::fastdds::dds::Topic*> topic_for(const std::string& name,
                                                     eprosima::fastdds::dds::TypeSupport& type);

  // The publisher or subscriber for a partition list (created on first use).
  Expected<eprosima::fastdds::dds::Publisher*> publisher_for(const std::vector<std::string>& partitions);
  Expected<eprosima::fastdds::dds::Subscriber*> subscriber_for(const std::vector<std::string>& partitions);

  std::string name_;
  int domain_id_ = 0;
  bool secure_ = false;
  SecurityIdentity identity_;  // under DDS-Security, whose permissions this participant has
  std::unique_ptr<Listener> listener_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Publisher*> partition_publishers_;
  std::map<std::string, eprosima::fastdds::dds::Subscriber*> partition_subscribers_;
  std::vector<eprosima::fastdds::dds::Topic*> topics_;
  std::vector<std::pair<eprosima::fastdds::dds::Publisher*, eprosima::fastdds::dds::DataWriter*>> writers_;
  std::vector<std::pair<eprosima::fastdds::dds::Subscriber*, eprosima::fastdds::dds::DataReader*>> readers_;
  // Declared last, destroyed after the readers that may call them are gone
  // (the destructor deletes every DDS entity first).
  std::vector<std::unique_ptr<DataCallbackListener>> listeners_;
};

// A typed writer. T is the generated type, PubSubType its TopicDataType.
template <typename T, typename PubSubType>
class TopicWriter {
 public:
  Status init(DdsContext& ctx, const std::string& topic_name, const std::string& profile) {
    auto topic = ctx.topic<PubSubType>(topic_name);
    if (!topic) return topic.status();
    auto writer = ctx.create_writer(*topic, profile);
    if (!writer) return writer.status();
    writer_ = *writer;
    return Status::Ok();
  }
  // False when DDS refused the sample (the caller reports it).
  //
  // Never throws. Fast DDS 2.9's data sharing wakes a reader through a
  // mutex in that reader's shared memory; a reader process killed while it
  // held it leaves it locked, and until the dead reader is unmatched (its
  // lease ends) every write to the topic blocks about 1 s and then throws
  // boost::interprocess::interprocess_exception. Uncaught, that would end
  // the writing process with the one that died. Here the write counts as
  // failed (reported once per writer): the lockstep asks again for what it
  // misses (docs/reliability.md), and once the dead reader is gone writes
  // go through again.
  bool write(const T& sample) {
    try {
      return writer_->write(const_cast<T*>(&sample));
    } catch (const std::exception& e) {
      if (!write_threw_) {
        std::fprintf(stderr, "dds: a write to %s failed (%s): a reader died holding its shared-memory lock\n",
                     writer_->get_topic()->get_name().c_str(), e.what());
      }
      write_threw_ = true;
      return false;
    }
  }
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus st;
    writer_->get_publication_matched_status(st);
    return st.current_count;
  }
  bool ready() const { return writer_ != nullptr; }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  bool write_threw_ = false;
};

// A typed reader with bounded waits, or with a callback on arrival.
template <typename T, typename PubSubType>
class TopicReader {
 public:
  TopicReader() = default;
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;
  ~TopicReader() { close_callbacks(); }
  // Calls on_data from DDS's receive thread whenever samples arrive, so a
  // process can answer without a thread handoff (each handoff is a
  // context switch, the dominant cost of a lockstep tick). The callback
  // takes the samples itself and must guard what it shares with other
  // threads; calls are serialised per reader.
  void set_on_data(DdsContext& ctx, std::function<void()> on_data) {
    listener_ = ctx.make_listener(std::move(on_data));
    reader_->set_listener(listener_, eprosima::fastdds::dds::StatusMask::data_available());
  }
  // No callback runs after this returns (one in flight is waited for).
  void close_callbacks() {
    if (listener_) listener_->close();
  }
  Status init(DdsContext& ctx, const std::string& topic_name, const std::string& profile) {
    auto topic = ctx.topic<PubSubType>(topic_name);
    if (!topic) return topic.status();
    auto reader = ctx.create_reader(*topic, profile);
    if (!reader) return reader.status();
    reader_ = *reader;
    if constexpr (kHasRobotId) {
      if (ctx.secure() && is_robot_written_topic(topic_name)) sender_check_ = &ctx;
    }
    return Status::Ok();
  }
  // Takes every available sample and calls on_sample(const T&) for each one
  // that carries data. Returns how many were delivered.
  //
  // Lock order: Fast DDS calls a listener's on_data_available with its
  // reader's lock held, so a callback that then takes a lock of ours orders
  // "reader, then ours". A take made while holding a lock of ours orders
  // them the other way, and the two deadlock the first time they meet (a
  // robot hung this way at its start). So: never call take_all or
  // take_samples while holding a lock that a data callback also takes;
  // take first (take_samples), then lock. take_all holds no lock of its
  // own for the same reason (a sample per call, not a shared scratch).
  //
  // A take that throws (a writer process died holding the lock of its
  // shared-memory pool) ends this call: what was taken so far is kept.
  template <typename F>
  int take_all(F&& on_sample) {
    int n = 0;
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (true) {
      try {
        if (reader_->take_next_sample(&sample, &info) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "dds: a take from %s failed (%s): a writer died holding its shared-memory lock\n",
                     reader_->get_topicdescription()->get_name().c_str(), e.what());
        break;
      }
      if (info.valid_data) {
        if (!sender_matches(sample, info)) continue;
        on_sample(static_cast<const T&>(sample));
        ++n;
      }
    }
    return n;
  }
  // Every available sample that carries data, oldest first (see take_all's
  // lock order: call this before taking the lock that guards them).
  std::vector<T> take_samples() {
    std::vector<T> samples;
    take_all([&](const T& s) { samples.push_back(s); });
    return samples;
  }
  // Blocks until a sample is unread or the timeout passes.
  bool wait(std::chrono::nanoseconds timeout) {
    const auto secs = std::chrono::duration_cast<std::chrono::seconds>(timeout);
    const auto nanos = std::chrono::duration_cast<std::chrono::nanoseconds>(timeout - secs);
    eprosima::fastrtps::Duration_t d(static_cast<int32_t>(secs.count()), static_cast<uint32_t>(nanos.count()));
    return reader_->wait_for_unread_message(d);
  }
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus st;
    reader_->get_subscription_matched_status(st);
    return st.current_count;
  }

 private:
  template <typename U, typename = void>
  struct HasRobotId : std::false_type {};
  template <typename U>
  struct HasRobotId<U, std::void_t<decltype(std::declval<const U&>().robot_id())>> : std::true_type {};
  static constexpr bool kHasRobotId = HasRobotId<T>::value;

  // Under DDS-Security a robot-written sample must come from the partition
  // of the robot it names; one that does not is dropped (reported once).
  bool sender_matches(const T& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    if constexpr (kHasRobotId) {
      if (sender_check_ && !sender_check_->sender_is_robot(info.publication_handle, sample.robot_id())) {
        if (!spoof_reported_) {
          std::fprintf(stderr, "dds: %s: dropped a sample for robot %u from a writer outside that robot's partition\n",
                       reader_->get_topicdescription()->get_name().c_str(), static_cast<unsigned>(sample.robot_id()));
        }
        spoof_reported_ = true;
        return false;
      }
    }
    (void)sample;
    (void)info;
    return true;
  }

  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  DataCallbackListener* listener_ = nullptr;  // owned by the DdsContext
  const DdsContext* sender_check_ = nullptr;  // set when samples must come from their robot's partition
  bool spoof_reported_ = false;
};

}  // namespace legged::dds
