#pragma once
// A writer of MCAP files (format version 0, https://mcap.dev/spec), the log format Foxglove
// Studio, PlotJuggler and the `mcap` CLI read. It writes what the spec's own writers write for a
// seekable file: the header, schemas and channels in the data section, messages in chunks
// (zstd-compressed or not), a message index per channel after each chunk, then the data end, a
// summary (schemas, channels, chunk indexes, metadata indexes, statistics), the summary offsets
// and the footer, with the chunk and summary CRCs (the data section's optional one is left 0).
//
// Data reaches the file in whole chunks: flush() closes the open chunk and writes it, so a
// process killed between two flushes leaves a file whose chunks up to the last flush a
// streaming reader (or `mcap recover`) reads; finish() adds the index that indexed readers need.
// No C++ MCAP library is packaged by Debian 12; this one is written against the spec alone.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace heli::report {

enum class McapCompression { kNone, kZstd };

/// Key/value pairs of a channel's or a metadata record's map, in the order given.
using McapMap = std::vector<std::pair<std::string, std::string>>;

class McapWriter {
 public:
  /// A chunk is closed once its records reach this size [bytes] (the spec's writers use 1-4 MiB).
  static constexpr std::size_t kDefaultChunkBytes = 1U << 20U;

  struct Options {
    McapCompression compression{McapCompression::kZstd};
    std::size_t chunk_bytes{kDefaultChunkBytes};
    std::string profile;  ///< the header's profile ("" : none of the spec's well-known ones)
  };

  /// Creates or truncates `path` and writes the magic and the header. Throws std::runtime_error
  /// naming the file.
  McapWriter(std::string path, const Options& options);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema record (e.g. encoding "jsonschema"); returns its id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  /// A channel record on `schema_id` (0: none); returns its id (from 0).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding, const McapMap& metadata = {});
  /// A metadata record (name and key/value pairs), indexed in the summary.
  void add_metadata(const std::string& name, const McapMap& values);

  /// Appends one message to the open chunk (log and publish time [ns]); closes the chunk once it
  /// reaches chunk_bytes. Throws std::invalid_argument for an unknown channel,
  /// std::logic_error after finish(), and std::runtime_error on a write error (this one or an
  /// earlier: after a failed write the file is cut back to its last whole record and nothing
  /// more is written).
  void write(std::uint16_t channel, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             const char* data, std::size_t size);

  /// Closes the open chunk and hands everything to write(2). Throws std::runtime_error naming
  /// the file on a write error.
  void flush();
  /// Closes the last chunk and writes the data end, the summary, the footer and the closing
  /// magic; nothing may be written after. Throws std::runtime_error naming the file.
  void finish();

  const std::string& path() const noexcept { return path_; }
  std::uint64_t message_count() const noexcept { return message_count_; }
  std::uint32_t chunk_count() const noexcept { return static_cast<std::uint32_t>(chunks_.size()); }

 private:
  struct ChunkIndex {
    std::uint64_t start_ns, end_ns, offset, length, index_length, compressed, uncompressed;
    std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets;
  };
  struct Channel {
    std::string record;  ///< the channel record, repeated in the summary
    std::uint32_t sequence{0};
    std::uint64_t count{0};
    std::vector<std::pair<std::uint64_t, std::uint64_t>> index;  ///< open chunk: time, offset
  };

  void emit(const std::string& bytes);
  void check_usable() const;
  void release() noexcept;
  void close_chunk();
  void write_out();

  std::string path_;
  Options options_;
  int fd_{-1};
  bool finished_{false};
  bool failed_{false};         ///< a write failed: the counts below no longer match the file
  std::uint64_t position_{0};  ///< bytes emitted so far (the file offset of the next record)
  std::uint32_t crc_{0};       ///< running CRC-32 of the bytes emitted since the last reset
  std::string out_;            ///< emitted bytes not yet written
  std::string chunk_;          ///< the open chunk's records, uncompressed
  std::string packed_;         ///< the compression's output
  std::uint64_t chunk_start_ns_{0}, chunk_end_ns_{0};
  bool chunk_has_messages_{false};
  std::vector<std::string> schemas_;  ///< schema records, repeated in the summary
  std::vector<Channel> channels_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> metadata_;  ///< offset, length
  std::vector<std::string> metadata_names_;
  std::vector<ChunkIndex> chunks_;
  std::uint64_t message_count_{0};
  std::uint64_t first_ns_{0}, last_ns_{0};
  void* zstd_{nullptr};  ///< ZSTD_CCtx, reused for every chunk
};

/// CRC-32 (ISO-HDLC, the zlib one the MCAP spec names) of `size` bytes, continuing from `crc`.
std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc = 0) noexcept;

}  // namespace heli::report
