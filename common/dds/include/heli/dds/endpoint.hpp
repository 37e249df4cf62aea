#pragma once
// Typed DataWriter / DataReader wrappers created from a named XML QoS profile
// (deploy/dds/profiles.xml: loop_stream, latched, heartbeat) plus an optional deadline override.
//
// Every writer has its own DataWriterListener: in 2.9.1 a missed deadline on a writer without
// one falls through to the publisher/participant listener and crashes (docs/fastdds-notes.md §1,
// fixed only in 2.9.2). Listener callbacks run on the participant's one listener thread; they only
// bump atomic counters (docs/fastdds-notes.md §9: keep callbacks short, create or delete nothing in
// them).
#include <atomic>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "heli/dds/checked_type.hpp"
#include "heli/dds/participant.hpp"

namespace heli::dds {

/// Counters of one writer, updated by its listener.
struct WriterCounters {
  std::atomic<std::uint64_t> offered_deadline_missed{0};  ///< [-] total, DDS status
  std::atomic<std::uint64_t> liveliness_lost{0};          ///< [-] total (manual liveliness)
  std::atomic<std::uint64_t> incompatible_qos{0};         ///< [-] readers refused for QoS
  std::atomic<std::int32_t> matched{0};                   ///< [-] readers matched now
};

/// Counters of one reader, updated by its listener (and taken by take_*()).
struct ReaderCounters {
  std::atomic<std::uint64_t> requested_deadline_missed{0};  ///< [-] total, DDS status
  std::atomic<std::uint64_t> liveliness_alive{0};           ///< [-] writer became alive (changes)
  std::atomic<std::uint64_t> liveliness_not_alive{0};  ///< [-] writer became not alive (changes)
  std::atomic<std::int32_t> alive_writers{0};          ///< [-] writers alive now
  std::atomic<std::uint64_t> sample_lost{0};           ///< [-] total, DDS status
  std::atomic<std::uint64_t> sample_rejected{0};       ///< [-] total, DDS status
  /// SampleRejectedStatusKind of the last rejection (0 = none): which resource limit was hit.
  std::atomic<std::int32_t> sample_rejected_reason{0};
  std::atomic<std::uint64_t> incompatible_qos{0};  ///< [-] writers refused for QoS
  std::atomic<std::int32_t> matched{0};            ///< [-] writers matched now

  /// GUIDs of the writers matched now, comma-separated (names a second writer on a topic that
  /// has one: a stale process or another run). Match events only, never the loop.
  std::string matched_writers() const;
  void writer_matched(const std::string& guid, bool matched);

 private:
  mutable std::mutex writers_mutex_;
  std::vector<std::string> writers_;
};

namespace detail {

class WriterListener final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  explicit WriterListener(WriterCounters& c) : counters_(c) {}
  void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override;
  void on_offered_deadline_missed(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& s) override;
  void on_offered_incompatible_qos(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& s) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter* writer,
                          const eprosima::fastdds::dds::LivelinessLostStatus& s) override;

 private:
  WriterCounters& counters_;
};

class ReaderListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit ReaderListener(ReaderCounters& c) : counters_(c) {}
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override;
  void on_requested_deadline_missed(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader* reader,
                      const eprosima::fastdds::dds::SampleLostStatus& s) override;
  void on_sample_rejected(eprosima::fastdds::dds::DataReader* reader,
                          const eprosima::fastdds::dds::SampleRejectedStatus& s) override;
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader* reader,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;

 private:
  ReaderCounters& counters_;
};

/// The untyped part of a writer (creation, deletion, write of a typed sample's address).
class WriterCore final : public Endpoint {
 public:
  /// Throws std::invalid_argument if the profile is unknown or the deadline is not finite or
  /// below kMinDeadlineS; std::runtime_error if Fast DDS refuses to create the writer.
  WriterCore(Participant& p, const std::string& topic_name,
             eprosima::fastdds::dds::TypeSupport type, const std::string& qos_profile,
             std::optional<double> deadline_s);
  ~WriterCore() override;
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  bool write(void* sample) noexcept;
  /// Renews a MANUAL_BY_TOPIC lease without data. Remote readers see it only from a RELIABLE
  /// writer (an RTPS heartbeat); for a BEST_EFFORT one (profile heartbeat) only writes renew
  /// their lease.
  bool assert_liveliness() noexcept;
  void detach() noexcept override;

  const WriterCounters& counters() const noexcept { return counters_; }
  std::uint64_t written() const noexcept { return written_; }
  std::uint64_t write_failures() const noexcept { return write_failures_; }
  eprosima::fastdds::dds::DataWriter* native() noexcept { return writer_; }

 private:
  Participant* participant_;
  WriterCounters counters_;
  WriterListener listener_{counters_};
  eprosima::fastdds::dds::DataWriter* writer_{nullptr};
  std::uint64_t written_{0};
  std::uint64_t write_failures_{0};
};

/// The untyped part of a reader.
class ReaderCore final : public Endpoint {
 public:
  ReaderCore(Participant& p, const std::string& topic_name,
             eprosima::fastdds::dds::TypeSupport type, const std::string& qos_profile,
             std::optional<double> deadline_s);
  ~ReaderCore() override;
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  /// Takes the next unread sample into `sample` (a Msg). False when none is left. Allocates
  /// nothing for a BEST_EFFORT reader; a RELIABLE one may send an ACKNACK through the
  /// transport on take (3 allocations with SHM, 2.9).
  bool take_next(void* sample) noexcept;
  void detach() noexcept override;

  ReaderCounters& counters() noexcept { return counters_; }
  const ReaderCounters& counters() const noexcept { return counters_; }
  std::uint64_t taken() const noexcept { return taken_; }
  eprosima::fastdds::dds::DataReader* native() noexcept { return reader_; }

 private:
  Participant* participant_;
  ReaderCounters counters_;
  ReaderListener listener_{counters_};
  eprosima::fastdds::dds::DataReader* reader_{nullptr};
  eprosima::fastdds::dds::SampleInfo info_{};
  std::uint64_t taken_{0};
};

}  // namespace detail

/// A DataWriter of Msg (fastddsgen type) on `topic_name`. Destroy before its Participant
/// (or the participant deletes the entity first and write() then returns false).
template <typename Msg, typename PubSubType>
class Writer {
 public:
  Writer(Participant& p, const std::string& topic_name, const std::string& qos_profile,
         std::optional<double> deadline_s = std::nullopt)
      : core_(p, topic_name,
              eprosima::fastdds::dds::TypeSupport(new CheckedPubSubType<PubSubType>()), qos_profile,
              deadline_s) {}

  /// Publishes one sample. False if Fast DDS refused it (counted). May block up to the
  /// reliability max_blocking_time (docs/fastdds-notes.md §7). Heap allocations on the calling
  /// thread (2.9, measured): none when every matched reader is served by data-sharing and the
  /// writer is BEST_EFFORT; 3 per write when a reader is served by the SHM transport (data-sharing
  /// off at either end, e.g. loop_stream_copy); ~10 for a RELIABLE writer, whatever the delivery.
  bool write(const Msg& m) noexcept {
    // DataWriter::write takes void* in 2.9 although it only reads the sample.
    return core_.write(const_cast<Msg*>(&m));
  }
  bool assert_liveliness() noexcept { return core_.assert_liveliness(); }

  std::uint64_t offered_deadline_missed() const noexcept {
    return core_.counters().offered_deadline_missed.load();
  }
  std::uint64_t liveliness_lost() const noexcept { return core_.counters().liveliness_lost.load(); }
  std::int32_t matched() const noexcept { return core_.counters().matched.load(); }
  std::uint64_t written() const noexcept { return core_.written(); }
  std::uint64_t write_failures() const noexcept { return core_.write_failures(); }
  const WriterCounters& counters() const noexcept { return core_.counters(); }
  eprosima::fastdds::dds::DataWriter* native() noexcept { return core_.native(); }

 private:
  detail::WriterCore core_;
};

/// A DataReader of Msg on `topic_name`. take_*() never block and allocate nothing after
/// construction (the scratch sample is a member). Destroy before its Participant.
template <typename Msg, typename PubSubType>
class Reader {
 public:
  Reader(Participant& p, const std::string& topic_name, const std::string& qos_profile,
         std::optional<double> deadline_s = std::nullopt)
      : core_(p, topic_name,
              eprosima::fastdds::dds::TypeSupport(new CheckedPubSubType<PubSubType>()), qos_profile,
              deadline_s) {}

  /// The next unread sample, oldest first. False when there is none.
  bool take_next(Msg& out) noexcept { return core_.take_next(&out); }

  /// Takes every unread sample and keeps the newest in `out`; false (out untouched) when there
  /// was none. Older ones are counted in superseded().
  bool take_latest(Msg& out) noexcept {
    bool got = false;
    while (core_.take_next(&scratch_)) {
      if (got) {
        ++superseded_;
      }
      out = scratch_;
      got = true;
    }
    return got;
  }

  std::uint64_t taken() const noexcept { return core_.taken(); }
  std::uint64_t superseded() const noexcept { return superseded_; }
  std::uint64_t requested_deadline_missed() const noexcept {
    return core_.counters().requested_deadline_missed.load();
  }
  std::uint64_t liveliness_alive() const noexcept {
    return core_.counters().liveliness_alive.load();
  }
  std::uint64_t liveliness_not_alive() const noexcept {
    return core_.counters().liveliness_not_alive.load();
  }
  std::int32_t alive_writers() const noexcept { return core_.counters().alive_writers.load(); }
  std::uint64_t sample_lost() const noexcept { return core_.counters().sample_lost.load(); }
  std::uint64_t sample_rejected() const noexcept { return core_.counters().sample_rejected.load(); }
  std::int32_t matched() const noexcept { return core_.counters().matched.load(); }
  const ReaderCounters& counters() const noexcept { return core_.counters(); }
  eprosima::fastdds::dds::DataReader* native() noexcept { return core_.native(); }

 private:
  detail::ReaderCore core_;
  Msg scratch_{};
  std::uint64_t superseded_{0};
};

}  // namespace heli::dds
