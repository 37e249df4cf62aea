// unit.report.mcap_writer: the MCAP file's layout as the spec (https://mcap.dev/spec) defines
// it, read back here byte by byte from an uncompressed file; integration.tools.mcap_read reads
// real recordings with the MCAP project's own reader.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "heli/report/mcap_writer.hpp"

namespace heli::report {
namespace {

namespace fs = std::filesystem;

const std::string kMagic("\x89MCAP0\r\n", 8);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint64_t le(const std::string& b, std::size_t at, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v |= std::uint64_t{static_cast<unsigned char>(b.at(at + i))} << (8U * i);
  }
  return v;
}

struct Record {
  std::uint8_t op;
  std::size_t at;  ///< offset of the opcode
  std::string content;
};

/// The records from `at` up to `end`: opcode, u64 length, content.
std::vector<Record> records(const std::string& b, std::size_t at, std::size_t end) {
  std::vector<Record> out;
  while (at < end) {
    const auto op = static_cast<std::uint8_t>(b.at(at));
    const std::uint64_t n = le(b, at + 1, 8);
    out.push_back({op, at, b.substr(at + 9, n)});
    at += 9 + n;
  }
  return out;
}

fs::path temp(const std::string& name) {
  return fs::path(testing::TempDir()) / ("mcap_writer_" + name + ".mcap");
}

McapWriter::Options uncompressed(std::size_t chunk_bytes) {
  McapWriter::Options o;
  o.compression = McapCompression::kNone;
  o.chunk_bytes = chunk_bytes;
  return o;
}

TEST(McapWriter, GivenTheCheckInput_WhenSummed_ThenTheZlibCheckValue) {
  // GIVEN the standard check input WHEN summed THEN the ISO-HDLC check value, in one call or two
  const char* s = "123456789";
  EXPECT_EQ(crc32(s, 9), 0xCBF43926U);
  EXPECT_EQ(crc32(s + 4, 5, crc32(s, 4)), 0xCBF43926U);
  EXPECT_EQ(crc32(s, 0), 0U);
}

TEST(McapWriter, GivenMessagesOnTwoChannels_WhenFinished_ThenTheLayoutIsTheSpecs) {
  // GIVEN a writer with one schema, two channels and 3 messages, each closing its chunk
  const fs::path p = temp("layout");
  {
    McapWriter w(p.string(), uncompressed(30));
    const std::uint16_t s = w.add_schema("heli.X", "jsonschema", "{}");
    const std::uint16_t a = w.add_channel(s, "heli/a", "json", {{"k", "v"}});
    const std::uint16_t b = w.add_channel(s, "heli/b", "json");
    w.add_metadata("run", {{"scenario", "paper"}});
    w.write(a, 1000, 1000, "{\"x\":1}", 7);
    w.write(b, 2000, 2000, "{\"x\":22}", 8);
    w.write(a, 3000, 3000, "{\"x\":333}", 9);
    // WHEN finished
    w.finish();
    EXPECT_EQ(w.message_count(), 3U);
  }
  const std::string f = slurp(p);

  // THEN magic at both ends, the footer last, pointing at the summary and its offsets
  ASSERT_GT(f.size(), 2 * kMagic.size() + 29);
  EXPECT_EQ(f.substr(0, 8), kMagic);
  EXPECT_EQ(f.substr(f.size() - 8), kMagic);
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(static_cast<std::uint8_t>(f[footer]), 0x02);
  EXPECT_EQ(le(f, footer + 1, 8), 20U);
  const std::uint64_t summary_start = le(f, footer + 9, 8);
  const std::uint64_t offsets_start = le(f, footer + 17, 8);
  const std::uint32_t summary_crc = static_cast<std::uint32_t>(le(f, footer + 25, 4));
  // AND the summary CRC covers the summary up to the footer's own CRC field
  EXPECT_EQ(summary_crc, crc32(f.data() + summary_start, footer + 25 - summary_start));

  // AND the data section: header, schema, 2 channels, metadata, then per chunk its message
  // indexes, then the data end just before the summary
  const std::vector<Record> data = records(f, 8, summary_start);
  ASSERT_GE(data.size(), 6U);
  EXPECT_EQ(data[0].op, 0x01);
  EXPECT_EQ(data[1].op, 0x03);
  EXPECT_EQ(data[2].op, 0x04);
  EXPECT_EQ(data[3].op, 0x04);
  EXPECT_EQ(data[4].op, 0x0C);
  EXPECT_EQ(data.back().op, 0x0F);
  std::vector<const Record*> chunks;
  for (const Record& r : data) {
    if (r.op == 0x06) chunks.push_back(&r);
  }
  ASSERT_EQ(chunks.size(), 3U);  // each message record (38-40 bytes) fills a 30-byte chunk

  // AND each chunk: times, sizes, CRC of its records, and one message record inside
  const std::uint64_t times[] = {1000, 2000, 3000};
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const std::string& c = chunks[i]->content;
    EXPECT_EQ(le(c, 0, 8), times[i]);
    EXPECT_EQ(le(c, 8, 8), times[i]);
    const std::uint64_t size = le(c, 16, 8);
    const auto crc = static_cast<std::uint32_t>(le(c, 24, 4));
    ASSERT_EQ(le(c, 28, 4), 0U);  // compression "": none
    ASSERT_EQ(le(c, 32, 8), size);
    const std::string inner = c.substr(40, size);
    EXPECT_EQ(crc, crc32(inner.data(), inner.size()));
    const std::vector<Record> msgs = records(inner, 0, inner.size());
    ASSERT_EQ(msgs.size(), 1U);
    EXPECT_EQ(msgs[0].op, 0x05);
    EXPECT_EQ(le(msgs[0].content, 2, 4), i == 2 ? 1U : 0U) << "per-channel sequence";
    EXPECT_EQ(le(msgs[0].content, 6, 8), times[i]);
  }

  // AND the summary: schema, channels, 3 chunk indexes, 1 metadata index, statistics; then a
  // summary offset per group, each pointing at its group
  const std::vector<Record> summary = records(f, summary_start, offsets_start);
  std::vector<std::uint8_t> ops;
  for (const Record& r : summary) ops.push_back(r.op);
  EXPECT_EQ(ops, (std::vector<std::uint8_t>{0x03, 0x04, 0x04, 0x08, 0x08, 0x08, 0x0D, 0x0B}));
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string& ci = summary[3 + i].content;
    EXPECT_EQ(le(ci, 16, 8), chunks[i]->at) << "chunk_start_offset";
    EXPECT_EQ(le(ci, 24, 8), 9 + chunks[i]->content.size()) << "chunk_length";
    // the one message index offset of the chunk points at a message index record of that
    // channel, right after the chunk
    ASSERT_EQ(le(ci, 32, 4), 10U);
    const std::uint64_t index_at = le(ci, 38, 8);
    EXPECT_EQ(index_at, chunks[i]->at + 9 + chunks[i]->content.size());
    EXPECT_EQ(static_cast<std::uint8_t>(f.at(index_at)), 0x07);
    EXPECT_EQ(le(f, index_at + 9, 2), le(ci, 36, 2)) << "the index is of the channel it says";
  }
  const std::string& stats = summary.back().content;
  EXPECT_EQ(le(stats, 0, 8), 3U);   // messages
  EXPECT_EQ(le(stats, 8, 2), 1U);   // schemas
  EXPECT_EQ(le(stats, 10, 4), 2U);  // channels
  EXPECT_EQ(le(stats, 18, 4), 1U);  // metadata
  EXPECT_EQ(le(stats, 22, 4), 3U);  // chunks
  EXPECT_EQ(le(stats, 26, 8), 1000U);
  EXPECT_EQ(le(stats, 34, 8), 3000U);
  const std::vector<Record> offsets = records(f, offsets_start, footer);
  ASSERT_EQ(offsets.size(), 5U);
  for (const Record& o : offsets) {
    const auto group = static_cast<std::uint8_t>(o.content[0]);
    const std::uint64_t start = le(o.content, 1, 8);
    EXPECT_EQ(static_cast<std::uint8_t>(f.at(start)), group);
  }
}

TEST(McapWriter, GivenZstd_WhenFinished_ThenChunksAreSmallerAndSaySo) {
  // GIVEN the same 2000 alike messages written uncompressed and with zstd
  const auto write = [](const fs::path& p, McapCompression c) {
    McapWriter::Options o;
    o.compression = c;
    McapWriter w(p.string(), o);
    const std::uint16_t ch = w.add_channel(0, "heli/a", "json");
    const std::string m = "{\"angle_rad\":{\"roll\":0.001,\"pitch\":0.002,\"yaw\":0.003}}";
    for (std::uint64_t i = 0; i < 2000; ++i) w.write(ch, i, i, m.data(), m.size());
    w.finish();
    return slurp(p);
  };
  const std::string plain = write(temp("plain"), McapCompression::kNone);
  const std::string packed = write(temp("zstd"), McapCompression::kZstd);
  // THEN the zstd file names its compression and is less than half the size (the message
  // indexes, 16 bytes a message, stay uncompressed as the spec has them)
  EXPECT_NE(packed.find("zstd"), std::string::npos);
  EXPECT_EQ(plain.find("zstd"), std::string::npos);
  EXPECT_LT(packed.size(), plain.size() / 2) << packed.size() << " vs " << plain.size();
}

TEST(McapWriter, GivenMessagesOutOfOrderInOneChunk_WhenFinished_ThenTheIndexesFindEach) {
  // GIVEN 6 messages on 2 channels in one chunk, log times not in order
  const fs::path p = temp("index");
  const std::uint64_t times[] = {500, 100, 400, 300, 200, 600};
  {
    McapWriter w(p.string(), uncompressed(1U << 20U));
    const std::uint16_t a = w.add_channel(0, "heli/a", "json");
    const std::uint16_t b = w.add_channel(0, "heli/b", "json");
    for (std::size_t i = 0; i < 6; ++i) {
      const std::string m = std::to_string(times[i]);
      w.write(i % 2 == 0 ? a : b, times[i], times[i], m.data(), m.size());
    }
    // WHEN finished
    w.finish();
  }
  const std::string f = slurp(p);
  const std::uint64_t summary_start = le(f, f.size() - 8 - 29 + 9, 8);
  const std::vector<Record> data = records(f, 8, summary_start);
  const Record* chunk = nullptr;
  std::vector<const Record*> indexes;
  for (const Record& r : data) {
    if (r.op == 0x06) chunk = &r;
    if (r.op == 0x07) indexes.push_back(&r);
  }
  ASSERT_NE(chunk, nullptr);
  // THEN the chunk spans the earliest to the latest log time
  EXPECT_EQ(le(chunk->content, 0, 8), 100U);
  EXPECT_EQ(le(chunk->content, 8, 8), 600U);
  const std::string inner = chunk->content.substr(40, le(chunk->content, 16, 8));
  // AND each channel's index lists its 3 messages in time order, each offset at a message
  // record of that channel and that time
  ASSERT_EQ(indexes.size(), 2U);
  for (const Record* ix : indexes) {
    const std::uint64_t channel = le(ix->content, 0, 2);
    ASSERT_EQ(le(ix->content, 2, 4), 3U * 16U);
    std::uint64_t last = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint64_t t = le(ix->content, 6 + 16 * k, 8);
      const std::uint64_t at = le(ix->content, 14 + 16 * k, 8);
      EXPECT_GE(t, last);
      last = t;
      ASSERT_LT(at, inner.size());
      EXPECT_EQ(static_cast<std::uint8_t>(inner[at]), 0x05);
      EXPECT_EQ(le(inner, at + 9, 2), channel);
      EXPECT_EQ(le(inner, at + 15, 8), t);
      EXPECT_EQ(inner.substr(at + 31, std::to_string(t).size()), std::to_string(t));
    }
  }
  // AND the statistics count 3 messages per channel
  const std::uint64_t offsets_start = le(f, f.size() - 8 - 29 + 17, 8);
  const std::vector<Record> summary = records(f, summary_start, offsets_start);
  const std::string& stats = summary.back().content;
  ASSERT_EQ(summary.back().op, 0x0B);
  ASSERT_EQ(le(stats, 42, 4), 2U * 10U);
  EXPECT_EQ(le(stats, 46, 2), 0U);
  EXPECT_EQ(le(stats, 48, 8), 3U);
  EXPECT_EQ(le(stats, 56, 2), 1U);
  EXPECT_EQ(le(stats, 58, 8), 3U);
}

TEST(McapWriter, GivenBadUse_WhenWritten_ThenRefusedByName) {
  const fs::path p = temp("bad");
  McapWriter w(p.string(), uncompressed(1024));
  const std::uint16_t c = w.add_channel(0, "heli/a", "json");
  // GIVEN no channel 3 THEN a message on it is refused; a schema that does not exist too
  EXPECT_THROW(w.write(3, 0, 0, "x", 1), std::invalid_argument);
  EXPECT_THROW(w.add_channel(7, "heli/a", "json"), std::invalid_argument);
  // AND nothing may follow finish(), on a channel that exists either
  w.finish();
  try {
    w.write(c, 0, 0, "x", 1);
    FAIL() << "a write after finish() was taken";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("after finish()"), std::string::npos) << e.what();
  }
}

TEST(McapWriter, GivenAFullDisk_WhenCreated_ThenTheErrorNamesTheFile) {
  // GIVEN /dev/full as the file (every write fails with ENOSPC)
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    McapWriter w("/dev/full", uncompressed(1024));
    FAIL() << "the header's write did not fail";
  } catch (const std::runtime_error& e) {
    // THEN the error names the file and why
    EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos) << e.what();
  }
}

TEST(McapWriter, GivenAFolderThatCannotBeWritten_WhenCreated_ThenTheErrorNamesTheFile) {
  // GIVEN a path under a file WHEN created THEN the error names it
  const fs::path f = temp("not_a_folder");
  std::ofstream(f) << "x";
  try {
    McapWriter w((f / "recording.mcap").string(), uncompressed(1024));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("recording.mcap: cannot create"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace heli::report
