#include "heli/dds/endpoint.hpp"

#include <algorithm>
#include <cmath>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <sstream>
#include <stdexcept>

#include "heli/dds/thread_fault.hpp"
#include "heli/dds/topics.hpp"

namespace heli::dds::detail {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// The statuses each listener handles; data_available stays off (readers are polled or waited
// on), and nothing falls through to the publisher/participant, which have no listener.
fdds::StatusMask writer_mask() {
  fdds::StatusMask m = fdds::StatusMask::none();
  m << fdds::StatusMask::publication_matched() << fdds::StatusMask::offered_deadline_missed()
    << fdds::StatusMask::offered_incompatible_qos() << fdds::StatusMask::liveliness_lost();
  return m;
}

fdds::StatusMask reader_mask() {
  fdds::StatusMask m = fdds::StatusMask::none();
  m << fdds::StatusMask::subscription_matched() << fdds::StatusMask::requested_deadline_missed()
    << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::sample_lost()
    << fdds::StatusMask::sample_rejected() << fdds::StatusMask::requested_incompatible_qos();
  return m;
}

eprosima::fastrtps::Duration_t checked_deadline(double deadline_s, const std::string& topic_name) {
  if (!std::isfinite(deadline_s) || deadline_s < kMinDeadlineS) {
    throw std::invalid_argument("DDS topic '" + topic_name + "' deadline_s: got " +
                                std::to_string(deadline_s) +
                                ", accepted: finite >= " + std::to_string(kMinDeadlineS) +
                                " (2.9 truncates deadline timers to whole ms)");
  }
  return eprosima::fastrtps::Duration_t(deadline_s);
}

std::uint64_t positive_change(std::int32_t change) {
  return change > 0 ? static_cast<std::uint64_t>(change) : 0U;
}

}  // namespace

// --- Listeners -----------------------------------------------------------------------------------

void WriterListener::on_publication_matched(fdds::DataWriter*,
                                            const fdds::PublicationMatchedStatus& s) {
  counters_.matched.store(s.current_count);
}

void WriterListener::on_offered_deadline_missed(fdds::DataWriter*,
                                                const fdds::OfferedDeadlineMissedStatus& s) {
  counters_.offered_deadline_missed.store(static_cast<std::uint64_t>(s.total_count));
}

void WriterListener::on_offered_incompatible_qos(fdds::DataWriter*,
                                                 const fdds::OfferedIncompatibleQosStatus& s) {
  counters_.incompatible_qos.store(static_cast<std::uint64_t>(s.total_count));
}

void WriterListener::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& s) {
  counters_.liveliness_lost.store(static_cast<std::uint64_t>(s.total_count));
}

void ReaderListener::on_subscription_matched(fdds::DataReader*,
                                             const fdds::SubscriptionMatchedStatus& s) {
  counters_.matched.store(s.current_count);
  std::ostringstream guid;
  guid << eprosima::fastrtps::rtps::iHandle2GUID(s.last_publication_handle);
  counters_.writer_matched(guid.str(), s.current_count_change > 0);
}

void ReaderListener::on_requested_deadline_missed(fdds::DataReader*,
                                                  const fdds::RequestedDeadlineMissedStatus& s) {
  counters_.requested_deadline_missed.store(static_cast<std::uint64_t>(s.total_count));
}

void ReaderListener::on_liveliness_changed(fdds::DataReader*,
                                           const fdds::LivelinessChangedStatus& s) {
  counters_.liveliness_alive.fetch_add(positive_change(s.alive_count_change));
  counters_.liveliness_not_alive.fetch_add(positive_change(s.not_alive_count_change));
  counters_.alive_writers.store(s.alive_count);
}

void ReaderListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) {
  counters_.sample_lost.store(static_cast<std::uint64_t>(s.total_count));
}

void ReaderListener::on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& s) {
  counters_.sample_rejected.store(static_cast<std::uint64_t>(s.total_count));
  counters_.sample_rejected_reason.store(static_cast<std::int32_t>(s.last_reason));
}

void ReaderListener::on_requested_incompatible_qos(fdds::DataReader*,
                                                   const fdds::RequestedIncompatibleQosStatus& s) {
  counters_.incompatible_qos.store(static_cast<std::uint64_t>(s.total_count));
}

// --- WriterCore ----------------------------------------------------------------------------------

WriterCore::WriterCore(Participant& p, const std::string& topic_name, fdds::TypeSupport type,
                       const std::string& qos_profile, std::optional<double> deadline_s)
    : participant_(&p) {
  fdds::Topic& topic = p.topic(topic_name, type);
  fdds::DataWriterQos qos;
  if (p.publisher().get_datawriter_qos_from_profile(qos_profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::invalid_argument("DDS writer on '" + topic_name + "': data_writer profile '" +
                                qos_profile + "' not found");
  }
  if (deadline_s) {
    qos.deadline().period = checked_deadline(*deadline_s, topic_name);
  }
  writer_ = p.publisher().create_datawriter(&topic, qos, &listener_, writer_mask());
  if (writer_ == nullptr) {
    throw std::runtime_error("DDS writer on '" + topic_name + "' with profile '" + qos_profile +
                             "': Fast DDS refused to create it");
  }
  p.attach(this);
}

WriterCore::~WriterCore() {
  if (writer_ != nullptr) {
    participant_->detach(this);
    detach();
  }
}

void WriterCore::detach() noexcept {
  if (writer_ != nullptr) {
    // After a thread fault deletion would block on a dead peer's lock: the process exits next.
    if (!thread_fault()) participant_->publisher().delete_datawriter(writer_);
    writer_ = nullptr;
  }
}

bool WriterCore::write(void* sample) noexcept {
  try {
    if (writer_ != nullptr && writer_->write(sample)) {
      ++written_;
      return true;
    }
  } catch (const std::exception&) {
    // Fast DDS 2.9 data-sharing throws boost::interprocess_exception ("owner died without
    // unlocking") when a reader process was killed holding its notification mutex: a failed
    // write, counted, rather than std::terminate of this service.
  }
  ++write_failures_;
  return false;
}

bool WriterCore::assert_liveliness() noexcept {
  return writer_ != nullptr && writer_->assert_liveliness() == ReturnCode_t::RETCODE_OK;
}

// --- ReaderCore ----------------------------------------------------------------------------------

ReaderCore::ReaderCore(Participant& p, const std::string& topic_name, fdds::TypeSupport type,
                       const std::string& qos_profile, std::optional<double> deadline_s)
    : participant_(&p) {
  fdds::Topic& topic = p.topic(topic_name, type);
  fdds::DataReaderQos qos;
  if (p.subscriber().get_datareader_qos_from_profile(qos_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::invalid_argument("DDS reader on '" + topic_name + "': data_reader profile '" +
                                qos_profile + "' not found");
  }
  if (deadline_s) {
    qos.deadline().period = checked_deadline(*deadline_s, topic_name);
  }
  reader_ = p.subscriber().create_datareader(&topic, qos, &listener_, reader_mask());
  if (reader_ == nullptr) {
    throw std::runtime_error("DDS reader on '" + topic_name + "' with profile '" + qos_profile +
                             "': Fast DDS refused to create it");
  }
  p.attach(this);
}

ReaderCore::~ReaderCore() {
  if (reader_ != nullptr) {
    participant_->detach(this);
    detach();
  }
}

void ReaderCore::detach() noexcept {
  if (reader_ != nullptr) {
    if (!thread_fault()) participant_->subscriber().delete_datareader(reader_);
    reader_ = nullptr;
  }
}

bool ReaderCore::take_next(void* sample) noexcept {
  if (reader_ == nullptr) {
    return false;
  }
  // Samples without valid data (a writer's dispose/unregister) are consumed and skipped.
  while (reader_->take_next_sample(sample, &info_) == ReturnCode_t::RETCODE_OK) {
    if (info_.valid_data) {
      ++taken_;
      return true;
    }
  }
  return false;
}

}  // namespace heli::dds::detail

namespace heli::dds {

std::string ReaderCounters::matched_writers() const {
  const std::lock_guard<std::mutex> lock(writers_mutex_);
  std::string all;
  for (const std::string& w : writers_) all += (all.empty() ? "" : ", ") + w;
  return all;
}

void ReaderCounters::writer_matched(const std::string& guid, bool is_matched) {
  const std::lock_guard<std::mutex> lock(writers_mutex_);
  const auto it = std::find(writers_.begin(), writers_.end(), guid);
  if (is_matched && it == writers_.end()) writers_.push_back(guid);
  if (!is_matched && it != writers_.end()) writers_.erase(it);
}

}  // namespace heli::dds
