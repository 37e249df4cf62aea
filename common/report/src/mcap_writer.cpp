#include "heli/report/mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace heli::report {
namespace {

// The spec's opcodes (https://mcap.dev/spec, "Records").
enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// "\x89MCAP0\r\n": the spec's magic, format version '0'.
constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr const char* kLibrary = "heli-adrc heli::report::McapWriter";
/// zstd level 1: the JSON rows compress about 10x, at a few hundred MB/s of one core.
constexpr int kZstdLevel = 1;
/// Schema and channel ids are 16-bit.
constexpr std::size_t kMaxIds = 65535;
/// A message record's fixed part: opcode, length, channel, sequence, log and publish time.
constexpr std::size_t kMessageHead = 1 + 8 + 2 + 4 + 8 + 8;

/// CRC-32 tables for slicing by 8 (Kounavis and Berry, Intel 2005): table[0] is the classic
/// byte-wise table of the reflected polynomial 0xEDB88320; table[k] advances a byte k more
/// steps, so 8 bytes cost 8 lookups and no loop-carried byte chain.
using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;
constexpr CrcTables make_crc_tables() {
  CrcTables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0U ? 0xEDB88320U ^ (c >> 1U) : c >> 1U;
    t[0][i] = c;
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (std::uint32_t i = 0; i < 256; ++i)
      t[k][i] = (t[k - 1][i] >> 8U) ^ t[0][t[k - 1][i] & 0xFFU];
  }
  return t;
}
constexpr CrcTables kCrc = make_crc_tables();

// Little-endian fields, as every MCAP integer is.
template <std::size_t N>
void le(std::string& b, std::uint64_t v) {
  for (std::size_t i = 0; i < N; ++i) b.push_back(static_cast<char>((v >> (8U * i)) & 0xFFU));
}
void u8(std::string& b, std::uint64_t v) {
  le<1>(b, v);
}
void u16(std::string& b, std::uint64_t v) {
  le<2>(b, v);
}
void u32(std::string& b, std::uint64_t v) {
  le<4>(b, v);
}
void u64(std::string& b, std::uint64_t v) {
  le<8>(b, v);
}
void str(std::string& b, const std::string& s) {
  u32(b, s.size());
  b += s;
}
void map(std::string& b, const McapMap& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    str(entries, k);
    str(entries, v);
  }
  u32(b, entries.size());
  b += entries;
}
/// One record: opcode, content length, content.
std::string record(Op op, const std::string& content) {
  std::string r;
  r.reserve(9 + content.size());
  u8(r, op);
  u64(r, content.size());
  r += content;
  return r;
}

}  // namespace

std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc) noexcept {
  const auto* p = reinterpret_cast<const unsigned char*>(data);
  crc = ~crc;
  for (; size >= 8; size -= 8, p += 8) {
    const std::uint32_t lo = crc ^ (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8U |
                                    std::uint32_t{p[2]} << 16U | std::uint32_t{p[3]} << 24U);
    crc = kCrc[7][lo & 0xFFU] ^ kCrc[6][(lo >> 8U) & 0xFFU] ^ kCrc[5][(lo >> 16U) & 0xFFU] ^
          kCrc[4][lo >> 24U] ^ kCrc[3][p[4]] ^ kCrc[2][p[5]] ^ kCrc[1][p[6]] ^ kCrc[0][p[7]];
  }
  for (; size > 0; --size, ++p) crc = kCrc[0][(crc ^ *p) & 0xFFU] ^ (crc >> 8U);
  return ~crc;
}

McapWriter::McapWriter(std::string path, const Options& options)
    : path_(std::move(path)), options_(options) {
  if (options_.chunk_bytes == 0) {
    throw std::invalid_argument(path_ + ": chunk_bytes: got 0, accepted: > 0");
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot create: " + std::strerror(errno));
  if (options_.compression == McapCompression::kZstd) {
    zstd_ = ZSTD_createCCtx();
    if (zstd_ == nullptr) {
      ::close(fd_);
      throw std::runtime_error(path_ + ": cannot create a zstd context");
    }
  }
  try {
    chunk_.reserve(options_.chunk_bytes + options_.chunk_bytes / 4);
    emit(std::string(kMagic, sizeof kMagic));
    std::string header;
    str(header, options_.profile);
    str(header, kLibrary);
    emit(record(kHeader, header));
    write_out();
  } catch (...) {
    release();  // no destructor runs for a constructor that throws
    throw;
  }
}

McapWriter::~McapWriter() {
  release();
}

void McapWriter::release() noexcept {
  if (zstd_ != nullptr) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
  zstd_ = nullptr;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void McapWriter::check_usable() const {
  if (failed_) throw std::runtime_error(path_ + ": not written after an earlier write error");
  if (finished_) throw std::logic_error(path_ + ": written after finish()");
}

void McapWriter::emit(const std::string& bytes) {
  crc_ = crc32(bytes.data(), bytes.size(), crc_);
  out_ += bytes;
  position_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::string& data) {
  check_usable();
  if (schemas_.size() >= kMaxIds) throw std::length_error(path_ + ": more than 65535 schemas");
  close_chunk();  // a streaming reader meets the schema before the messages that follow it
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1U);
  std::string c;
  u16(c, id);
  str(c, name);
  str(c, encoding);
  str(c, data);
  schemas_.push_back(record(kSchema, c));
  emit(schemas_.back());
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const McapMap& metadata) {
  check_usable();
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument(path_ + ": channel '" + topic + "': schema " +
                                std::to_string(schema_id) + " does not exist");
  }
  if (channels_.size() >= kMaxIds) throw std::length_error(path_ + ": more than 65535 channels");
  close_chunk();
  const auto id = static_cast<std::uint16_t>(channels_.size());
  std::string c;
  u16(c, id);
  u16(c, schema_id);
  str(c, topic);
  str(c, message_encoding);
  map(c, metadata);
  channels_.push_back(Channel{record(kChannel, c), 0, 0, {}});
  emit(channels_.back().record);
  return id;
}

void McapWriter::add_metadata(const std::string& name, const McapMap& values) {
  check_usable();
  close_chunk();
  std::string c;
  str(c, name);
  map(c, values);
  const std::string r = record(kMetadata, c);
  metadata_.emplace_back(position_, r.size());
  metadata_names_.push_back(name);
  emit(r);
}

void McapWriter::write(std::uint16_t channel, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const char* data, std::size_t size) {
  check_usable();
  if (channel >= channels_.size()) {
    throw std::invalid_argument(path_ + ": message on channel " + std::to_string(channel) +
                                ", which does not exist");
  }
  Channel& c = channels_[channel];
  c.index.emplace_back(log_time_ns, chunk_.size());
  u8(chunk_, kMessage);
  u64(chunk_, kMessageHead - 9 + size);
  u16(chunk_, channel);
  u32(chunk_, c.sequence++);
  u64(chunk_, log_time_ns);
  u64(chunk_, publish_time_ns);
  chunk_.append(data, size);
  if (!chunk_has_messages_ || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (!chunk_has_messages_ || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns < first_ns_) first_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > last_ns_) last_ns_ = log_time_ns;
  chunk_has_messages_ = true;
  ++c.count;
  ++message_count_;
  if (chunk_.size() >= options_.chunk_bytes) {
    close_chunk();
    write_out();
  }
}

void McapWriter::close_chunk() {
  if (!chunk_has_messages_) return;
  const bool zstd = options_.compression == McapCompression::kZstd;
  const std::string* records = &chunk_;
  if (zstd) {
    packed_.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n =
        ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), packed_.data(), packed_.size(),
                          chunk_.data(), chunk_.size(), kZstdLevel);
    if (ZSTD_isError(n) != 0U) {
      throw std::runtime_error(path_ + ": zstd: " + ZSTD_getErrorName(n));
    }
    packed_.resize(n);
    records = &packed_;
  }
  const std::string compression = zstd ? "zstd" : "";
  std::string head;
  u64(head, chunk_start_ns_);
  u64(head, chunk_end_ns_);
  u64(head, chunk_.size());
  u32(head, crc32(chunk_.data(), chunk_.size()));
  str(head, compression);
  u64(head, records->size());
  std::string r;
  u8(r, kChunk);
  u64(r, head.size() + records->size());
  r += head;

  ChunkIndex ci{chunk_start_ns_, chunk_end_ns_, position_, 0, 0,
                records->size(), chunk_.size(), {}};
  emit(r);
  emit(*records);
  ci.length = position_ - ci.offset;
  for (std::size_t id = 0; id < channels_.size(); ++id) {
    auto& index = channels_[id].index;
    if (index.empty()) continue;
    // Readers look messages up by time: the index is in log-time order (stable for ties).
    std::stable_sort(index.begin(), index.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string c;
    u16(c, id);
    u32(c, index.size() * 16U);
    for (const auto& [t, offset] : index) {
      u64(c, t);
      u64(c, offset);
    }
    ci.index_offsets.emplace_back(static_cast<std::uint16_t>(id), position_);
    emit(record(kMessageIndex, c));
    index.clear();
  }
  ci.index_length = position_ - ci.offset - ci.length;
  chunks_.push_back(std::move(ci));
  chunk_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::write_out() {
  std::size_t done = 0;
  while (done < out_.size()) {
    const ssize_t n = ::write(fd_, out_.data() + done, out_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing written";
      // Cut back to the records written whole before, so the file stays readable up to there.
      const auto keep = static_cast<off_t>(position_ - out_.size());
      if (::ftruncate(fd_, keep) != 0) {
        // The error already reported is the one that matters.
      }
      out_.clear();
      failed_ = true;  // offsets and CRCs count what was cut: nothing more may follow
      throw std::runtime_error(path_ + ": write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  out_.clear();
}

void McapWriter::flush() {
  if (failed_) throw std::runtime_error(path_ + ": not written after an earlier write error");
  close_chunk();
  write_out();
}

void McapWriter::finish() {
  if (finished_) return;
  if (failed_) throw std::runtime_error(path_ + ": not written after an earlier write error");
  close_chunk();
  std::string data_end;
  // The data section's CRC is optional (0: not available), as the spec's C++ writer leaves it;
  // readers check the chunks' and the summary's, which are written.
  u32(data_end, 0);
  emit(record(kDataEnd, data_end));

  const std::uint64_t summary_start = position_;
  crc_ = 0;  // the summary CRC covers the summary section up to the footer's CRC field
  std::vector<std::array<std::uint64_t, 3>> groups;  // opcode, start, length
  const auto group = [&](Op op, const auto& emit_all) {
    const std::uint64_t start = position_;
    emit_all();
    if (position_ > start) groups.push_back({op, start, position_ - start});
  };
  group(kSchema, [&] {
    for (const std::string& s : schemas_) emit(s);
  });
  group(kChannel, [&] {
    for (const Channel& c : channels_) emit(c.record);
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& ci : chunks_) {
      std::string c;
      u64(c, ci.start_ns);
      u64(c, ci.end_ns);
      u64(c, ci.offset);
      u64(c, ci.length);
      u32(c, ci.index_offsets.size() * 10U);
      for (const auto& [id, offset] : ci.index_offsets) {
        u16(c, id);
        u64(c, offset);
      }
      u64(c, ci.index_length);
      str(c, options_.compression == McapCompression::kZstd ? "zstd" : "");
      u64(c, ci.compressed);
      u64(c, ci.uncompressed);
      emit(record(kChunkIndex, c));
    }
  });
  group(kMetadataIndex, [&] {
    for (std::size_t i = 0; i < metadata_.size(); ++i) {
      std::string c;
      u64(c, metadata_[i].first);
      u64(c, metadata_[i].second);
      str(c, metadata_names_[i]);
      emit(record(kMetadataIndex, c));
    }
  });
  group(kStatistics, [&] {
    std::string c;
    u64(c, message_count_);
    u16(c, schemas_.size());
    u32(c, channels_.size());
    u32(c, 0);  // attachments
    u32(c, metadata_.size());
    u32(c, chunks_.size());
    u64(c, first_ns_);
    u64(c, last_ns_);
    u32(c, channels_.size() * 10U);
    for (std::size_t id = 0; id < channels_.size(); ++id) {
      u16(c, id);
      u64(c, channels_[id].count);
    }
    emit(record(kStatistics, c));
  });
  const std::uint64_t summary_offset_start = position_;
  for (const auto& [op, start, length] : groups) {
    std::string c;
    u8(c, op);
    u64(c, start);
    u64(c, length);
    emit(record(kSummaryOffset, c));
  }
  std::string footer;
  u8(footer, kFooter);
  u64(footer, 8 + 8 + 4);
  u64(footer, summary_start);
  u64(footer, summary_offset_start);
  emit(footer);
  std::string crc;
  u32(crc, crc_);
  emit(crc);
  emit(std::string(kMagic, sizeof kMagic));
  write_out();
  finished_ = true;
}

}  // namespace heli::report
