#include "heli/dds/participant.hpp"

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "heli/dds/thread_fault.hpp"

namespace heli::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

std::mutex& profiles_mutex() {
  static std::mutex m;
  return m;
}

// Paths already loaded: 2.9 reports an error when the same file is loaded twice.
std::set<std::string>& loaded_files() {
  static std::set<std::string> files;
  return files;
}

}  // namespace

void load_profiles_file(const std::string& path) {
  const std::lock_guard<std::mutex> lock(profiles_mutex());
  if (loaded_files().count(path) != 0U) {
    return;
  }
  if (!std::ifstream(path).good()) {
    throw std::runtime_error("DDS profiles file '" + path + "': cannot be opened");
  }
  const ReturnCode_t rc =
      fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path);
  if (rc != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("DDS profiles file '" + path +
                             "': Fast DDS could not parse it (see the Fast DDS log above)");
  }
  loaded_files().insert(path);
}

bool participant_profile_exists(const std::string& name) {
  fdds::DomainParticipantQos qos;
  return fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
             name, qos) == ReturnCode_t::RETCODE_OK;
}

bool writer_profile_exists(const std::string& name) {
  eprosima::fastrtps::PublisherAttributes attr;
  return eprosima::fastrtps::xmlparser::XMLProfileManager::fillPublisherAttributes(
             name, attr, false) == eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK;
}

bool reader_profile_exists(const std::string& name) {
  eprosima::fastrtps::SubscriberAttributes attr;
  return eprosima::fastrtps::xmlparser::XMLProfileManager::fillSubscriberAttributes(
             name, attr, false) == eprosima::fastrtps::xmlparser::XMLP_ret::XML_OK;
}

bool in_heli_container() noexcept {
  const char* v = std::getenv(kInContainerEnv);
  return v != nullptr && std::string(v) == "1";
}

bool container_only_profile(const std::string& name) noexcept {
  return name.rfind(kContainerProfilePrefix, 0) == 0;
}

int resolve_domain_id(std::optional<long> given, const std::string& given_name) {
  const std::string accepted = "accepted: an integer in [0, " + std::to_string(kMaxDomainId) + "]";
  if (given) {
    if (*given < 0 || *given > kMaxDomainId) {
      throw std::invalid_argument(given_name + ": got " + std::to_string(*given) + ", " + accepted);
    }
    return static_cast<int>(*given);
  }
  const char* env = std::getenv(kDomainIdEnv);
  if (env == nullptr || *env == '\0') return kDefaultDomainId;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(env, &end, 10);
  if (errno != 0 || end == env || *end != '\0' || v < 0 || v > kMaxDomainId) {
    throw std::invalid_argument(std::string(kDomainIdEnv) + ": got '" + env + "', " + accepted);
  }
  return static_cast<int>(v);
}

Participant::Participant(const ParticipantOptions& options) : options_(options) {
  load_profiles_file(options_.profiles_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options_.profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::invalid_argument("DDS participant profile '" + options_.profile +
                                "': not found in '" + options_.profiles_file +
                                "', accepted: a <participant profile_name=...> of that file");
  }
  if (container_only_profile(options_.profile) && !in_heli_container()) {
    throw std::invalid_argument(
        "DDS participant profile '" + options_.profile +
        "': for the heli containers on a compose bridge network only (it uses every interface "
        "of its network namespace, which on a host means every interface of the machine; the "
        "image sets " +
        std::string(kInContainerEnv) +
        "=1); accepted here: shm or udp_loopback (or lan from deploy/dds/make_lan_profiles.sh; " +
        options_.profiles_file + ")");
  }
  const std::optional<long> given =
      options_.domain_id ? std::optional<long>(*options_.domain_id) : std::nullopt;
  const int domain = resolve_domain_id(given, "DDS domain id");
  // A secure Discovery Server came with Fast DDS 2.10.0 ("Feature: secure discovery server",
  // eProsima/Fast-DDS #3283); a 2.9.1 client with security never discovers anyone through one.
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const DiscoveryProtocol_t discovery =
      qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  if (options_.security.level != SecurityLevel::kOff &&
      (discovery == DiscoveryProtocol_t::CLIENT || discovery == DiscoveryProtocol_t::SUPER_CLIENT ||
       discovery == DiscoveryProtocol_t::SERVER || discovery == DiscoveryProtocol_t::BACKUP)) {
    throw std::invalid_argument(
        "DDS participant profile '" + options_.profile + "' of '" + options_.profiles_file +
        "': discovers through a Discovery Server, which Fast DDS 2.9.1 cannot secure; got "
        "security '" +
        to_string(options_.security.level) +
        "', accepted with this profile: off (--security off or HELI_SECURITY=off; unencrypted), "
        "or a profile with peer or multicast discovery (compose_bridge, lan without "
        "--discovery-server), which is encrypted");
  }
  // The qos is the profile's (transports, discovery) plus the security properties; it is passed
  // whole, so the XML default profile plays no part (docs/fastdds-notes.md §4).
  apply_security(options_.security, qos);
  listener_.on_refused = options_.on_refused;
  install_thread_fault_guard();  // before Fast DDS starts its threads
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(domain), qos, &listener_,
                                             fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error(
        "DDS participant with profile '" + options_.profile + "' on domain " +
        std::to_string(domain) + ", security " + to_string(options_.security.level) +
        (options_.security.level == SecurityLevel::kOff
             ? std::string()
             : " (identity '" + options_.security.identity + "' of " + options_.security.dir +
                   ": a certificate, key or signed document that does not verify)") +
        ": Fast DDS refused to create it (see the Fast DDS log above)");
  }
  domain_id_ = static_cast<int>(participant_->get_domain_id());
  fdds::PublisherQos pub_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos sub_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (!options_.partition.empty()) {
    pub_qos.partition().push_back(options_.partition.c_str());
    sub_qos.partition().push_back(options_.partition.c_str());
  }
  publisher_ = participant_->create_publisher(pub_qos, nullptr, fdds::StatusMask::none());
  subscriber_ = participant_->create_subscriber(sub_qos, nullptr, fdds::StatusMask::none());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("DDS participant '" + options_.profile +
                             "': cannot create its publisher/subscriber");
  }
}

void Participant::Listener::onParticipantAuthentication(
    fdds::DomainParticipant* /*participant*/,
    eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status !=
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) {
    return;
  }
  refused.fetch_add(1);
  if (on_refused) {
    std::ostringstream guid;
    guid << info.guid;
    on_refused(guid.str());
  }
}

Participant::~Participant() {
  // Endpoints still alive lose their entity now, so their destructors do not touch freed memory.
  while (!endpoints_.empty()) {
    detail::Endpoint* e = endpoints_.back();
    endpoints_.pop_back();
    e->detach();
  }
  if (thread_fault()) return;  // deleting would block on the dead peer's lock (thread_fault.hpp)
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic& Participant::topic(const std::string& name, fdds::TypeSupport type) {
  const auto it = topics_.find(name);
  if (it != topics_.end()) {
    if (it->second->get_type_name() != type.get_type_name()) {
      throw std::invalid_argument("DDS topic '" + name + "': got type " + type.get_type_name() +
                                  ", accepted: " + it->second->get_type_name() +
                                  " (the topic's type)");
    }
    return *it->second;
  }
  const std::string type_name = type.get_type_name();
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("DDS type '" + type_name + "': cannot be registered");
  }
  fdds::Topic* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) {
    throw std::runtime_error("DDS topic '" + name + "': cannot be created");
  }
  topics_.emplace(name, t);
  return *t;
}

void Participant::attach(detail::Endpoint* e) {
  endpoints_.push_back(e);
}

void Participant::detach(detail::Endpoint* e) noexcept {
  endpoints_.erase(std::remove(endpoints_.begin(), endpoints_.end(), e), endpoints_.end());
}

}  // namespace heli::dds
