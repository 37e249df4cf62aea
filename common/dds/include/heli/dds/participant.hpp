#pragma once
// One DomainParticipant per process (docs/fastdds-notes.md §9: one listener thread and
// one event thread per participant; CPU grows with participants), created from a named XML
// participant profile, with its one Publisher, one Subscriber and the topics.
//
// Trap avoided (docs/fastdds-notes.md §4): the XML is loaded explicitly with load_XML_profiles_file
// (once per file and process: loading a file twice is an error in 2.9) and the participant is
// created with create_participant_with_profile; FASTRTPS_DEFAULT_PROFILES_FILE is never relied
// upon.
#include <atomic>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "heli/dds/security.hpp"

namespace heli::dds {

/// Environment variable giving the domain id when no option does (tools, services, compose).
constexpr const char* kDomainIdEnv = "HELI_DOMAIN_ID";
/// Domain id used when neither an option nor HELI_DOMAIN_ID gives one.
constexpr int kDefaultDomainId = 42;
/// Largest domain id whose UDP ports stay below 65535 (7400 + 250 * 232 + offsets,
/// RTPS 2.2 9.6.1.1).
constexpr int kMaxDomainId = 232;

/// Loads a Fast DDS XML profiles file into the process's factory, once per path (a second call
/// with the same path does nothing). Throws std::runtime_error naming the file if it does not
/// exist or does not parse.
void load_profiles_file(const std::string& path);

/// True when a participant / data_writer / data_reader profile of that name has been loaded.
bool participant_profile_exists(const std::string& name);
bool writer_profile_exists(const std::string& name);
bool reader_profile_exists(const std::string& name);

/// Participant profiles whose name starts with this are for containers on a compose bridge
/// network (deploy/compose/): UDPv4 on every interface of the network namespace.
constexpr const char* kContainerProfilePrefix = "compose_";
/// Set to 1 by the heli image (deploy/Dockerfile): only then are the compose_ profiles
/// accepted. An explicit mark rather than /.dockerenv, which a CI sandbox has as well.
constexpr const char* kInContainerEnv = "HELI_IN_CONTAINER";

/// True when kInContainerEnv is "1".
bool in_heli_container() noexcept;
/// True for a participant profile meant for the heli containers only (kContainerProfilePrefix).
bool container_only_profile(const std::string& name) noexcept;

/// The one domain-id rule of every participant: `given` (an option, named `given_name` in
/// messages, e.g. "--domain"), else HELI_DOMAIN_ID, else kDefaultDomainId. Throws
/// std::invalid_argument naming the option or the variable, the value and [0, kMaxDomainId].
int resolve_domain_id(std::optional<long> given, const std::string& given_name);

/// Called on a Fast DDS thread for every remote participant that failed authentication or
/// access control: its GUID as text. Keep it short (it runs on the participant's listener thread).
using RefusedParticipantHandler = std::function<void(const std::string& guid)>;

struct ParticipantOptions {
  std::string profiles_file;     ///< path of deploy/dds/profiles.xml (or another profiles file)
  std::string profile{"shm"};    ///< participant profile name in that file
  std::optional<int> domain_id;  ///< else resolve_domain_id(): HELI_DOMAIN_ID, else 42
  SecurityOptions security;      ///< DDS-Security level, material folder and identity
  /// DDS partition of the participant's publisher and subscriber: endpoints match only within
  /// one partition, so two runs on one domain never exchange a sample. "" = the default one.
  std::string partition;
  RefusedParticipantHandler on_refused;  ///< optional
};

namespace detail {
/// A Writer or Reader registered with its Participant, so that the participant can delete the
/// DDS entity first if the wrapper outlives it.
class Endpoint {
 public:
  virtual ~Endpoint() = default;
  /// Deletes the DDS entity now; the wrapper then does nothing. Called by ~Participant.
  virtual void detach() noexcept = 0;
};
}  // namespace detail

class Participant {
 public:
  /// Loads the profiles file, checks the profile exists, resolves the domain id (argument, then
  /// HELI_DOMAIN_ID, then the profile's), creates the participant, its publisher and subscriber.
  /// Throws std::runtime_error / std::invalid_argument with the profile name and file in the
  /// message when the profile is unknown or creation fails.
  explicit Participant(const ParticipantOptions& options);
  /// Deletes every endpoint still alive, then delete_contained_entities() and delete_participant():
  /// a clean exit leaves no fastrtps_* / fast_datasharing_* files in /dev/shm
  /// (docs/fastdds-notes.md §6).
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The topic of that name, created on first use with the message type of PubSubType
  /// (registered once). Throws std::invalid_argument if the name is taken by another type.
  template <typename PubSubType>
  eprosima::fastdds::dds::Topic& topic(const std::string& name) {
    return topic(name, eprosima::fastdds::dds::TypeSupport(new PubSubType()));
  }
  eprosima::fastdds::dds::Topic& topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DomainParticipant& native() { return *participant_; }
  eprosima::fastdds::dds::Publisher& publisher() { return *publisher_; }
  eprosima::fastdds::dds::Subscriber& subscriber() { return *subscriber_; }
  int domain_id() const { return domain_id_; }
  SecurityLevel security_level() const { return options_.security.level; }
  /// Remote participants refused so far (failed authentication or join access control).
  std::uint64_t refused_participants() const { return listener_.refused.load(); }
  const std::string& profile() const { return options_.profile; }

  // Used by Writer / Reader (setup time only, not thread-safe).
  void attach(detail::Endpoint* e);
  void detach(detail::Endpoint* e) noexcept;

 private:
  /// Reports DDS-Security's verdict on each remote participant (Fast DDS calls it whatever the
  /// status mask; every writer and reader keeps its own listener for the rest,
  /// docs/fastdds-notes.md §1).
  struct Listener : eprosima::fastdds::dds::DomainParticipantListener {
    void onParticipantAuthentication(
        eprosima::fastdds::dds::DomainParticipant* participant,
        eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
    RefusedParticipantHandler on_refused;
    std::atomic<std::uint64_t> refused{0};
  };

  ParticipantOptions options_;
  Listener listener_;
  int domain_id_{0};
  eprosima::fastdds::dds::DomainParticipant* participant_{nullptr};
  eprosima::fastdds::dds::Publisher* publisher_{nullptr};
  eprosima::fastdds::dds::Subscriber* subscriber_{nullptr};
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::vector<detail::Endpoint*> endpoints_;
};

}  // namespace heli::dds
