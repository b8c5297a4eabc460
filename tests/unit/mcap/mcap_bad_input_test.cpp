// Bad input: every broken file gives an McapError naming the offset and the record, never a crash.
#include "conbe/mcap/reader.hpp"
#include "mcap_test_file.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace conbe::mcap;
using namespace conbe::mcap::test;

namespace {

Reader from(std::vector<uint8_t> bytes) { return Reader(memory_source(std::move(bytes))); }

McapError scan_error(std::vector<uint8_t> bytes) {
  try {
    from(std::move(bytes)).scan(nullptr);
  } catch (const McapError& e) {
    return e;
  }
  ADD_FAILURE() << "the scan accepted the file";
  return McapError(0, "", "");
}

struct Fixture {
  std::vector<uint8_t> bytes;
  Summary summary;
};

Fixture valid_file(Compression c) {
  const auto path = temp_path(std::string("bad_input_") + compression_name(c) + ".mcap").string();
  write_test_file(path, c, 60);
  Fixture f{file_bytes(path), *Reader::open(path).read_summary()};
  return f;
}

}  // namespace

TEST(McapBadInput, BadMagicNamesOffsetZero) {
  auto f = valid_file(Compression::Zstd);
  f.bytes[1] = 'X';
  const McapError e = scan_error(f.bytes);
  EXPECT_EQ(e.offset(), 0u);
  EXPECT_EQ(e.record(), "Magic");
  EXPECT_NE(std::string(e.what()).find("not an MCAP file"), std::string::npos) << e.what();
  EXPECT_THROW((void)from(f.bytes).read_summary(), McapError);
}

TEST(McapBadInput, EveryTruncationIsAnErrorNamingWhere) {
  const auto f = valid_file(Compression::Zstd);
  for (size_t n = 0; n < f.bytes.size(); ++n) {
    const std::vector<uint8_t> cut(f.bytes.begin(), f.bytes.begin() + static_cast<long>(n));
    try {
      from(cut).scan(nullptr);
      ADD_FAILURE() << "a file cut at " << n << " of " << f.bytes.size() << " bytes was accepted";
    } catch (const McapError& e) {
      EXPECT_LE(e.offset(), n) << e.what();
    }
    EXPECT_THROW((void)from(cut).read_summary(), McapError) << n;
    const ScanResult salvaged = from(cut).scan(nullptr, ScanMode::Salvage);  // never throws
    EXPECT_TRUE(salvaged.error) << n;
  }
}

TEST(McapBadInput, TruncationInTheMiddleOfAChunkSaysTruncated) {
  const auto f = valid_file(Compression::Zstd);
  const auto& chunk = f.summary.chunk_indexes.at(2);
  const std::vector<uint8_t> cut(f.bytes.begin(), f.bytes.begin() + static_cast<long>(chunk.chunk_start_offset + 30));
  const McapError e = scan_error(cut);
  EXPECT_EQ(e.offset(), chunk.chunk_start_offset);
  EXPECT_EQ(e.record(), "Chunk");
  EXPECT_NE(e.problem().find("truncated"), std::string::npos) << e.what();
}

TEST(McapBadInput, AChunkWithAWrongCrcIsNamedByItsOffset) {
  auto f = valid_file(Compression::None);
  const auto& chunk = f.summary.chunk_indexes.at(1);
  // The records of an uncompressed chunk start after opcode, length and 8+8+8+4+4+0+8 bytes of fields.
  f.bytes.at(chunk.chunk_start_offset + 9 + 40 + 25) ^= 0x40;
  const McapError e = scan_error(f.bytes);
  EXPECT_EQ(e.offset(), chunk.chunk_start_offset);
  EXPECT_EQ(e.record(), "Chunk");
  EXPECT_NE(e.problem().find("uncompressed CRC"), std::string::npos) << e.what();
}

TEST(McapBadInput, AnUnknownCompressionIsNamed) {
  auto f = valid_file(Compression::Zstd);
  const auto& chunk = f.summary.chunk_indexes.at(0);
  const size_t name_at = chunk.chunk_start_offset + 9 + 28 + 4;  // after the fields and the string's length
  ASSERT_EQ(std::string(f.bytes.begin() + static_cast<long>(name_at), f.bytes.begin() + static_cast<long>(name_at) + 4), "zstd");
  f.bytes[name_at + 1] = 'Z';
  const McapError e = scan_error(f.bytes);
  EXPECT_EQ(e.offset(), chunk.chunk_start_offset);
  EXPECT_EQ(e.record(), "Chunk");
  EXPECT_NE(e.problem().find("unknown compression 'zZtd'"), std::string::npos) << e.what();
}

TEST(McapBadInput, CorruptZstdDataIsAnErrorNotACrash) {
  auto f = valid_file(Compression::Zstd);
  const auto& chunk = f.summary.chunk_indexes.at(1);
  for (size_t i = 0; i < 16; ++i) f.bytes.at(chunk.chunk_start_offset + 9 + 28 + 8 + 8 + 6 + i) = 0xFF;
  const McapError e = scan_error(f.bytes);
  EXPECT_EQ(e.offset(), chunk.chunk_start_offset);
  EXPECT_EQ(e.record(), "Chunk");
}

TEST(McapBadInput, ASchemaThatDoesNotParseIsNamedWithItsLine) {
  const auto path = temp_path("bad_schema.mcap").string();
  {
    Writer w(path, {});
    const uint16_t s = w.add_schema("pkg/msg/Bad", "ros2msg", "float64 x\nthis_is not valid here\nnot_a_type/Foo y\n");
    w.add_channel(s, "/bad", "cdr", {});
  }
  const McapError e = scan_error(file_bytes(path));
  EXPECT_EQ(e.record(), "Chunk");
  EXPECT_NE(std::string(e.what()).find("schema 'pkg/msg/Bad' (id 1) does not parse: line 2: 'this_is' is no primitive and no package/Name"), std::string::npos) << e.what();
  // The summary's copy is checked as well.
  try {
    (void)Reader::open(path).read_summary();
    ADD_FAILURE() << "the summary's schema was accepted";
  } catch (const McapError& s) {
    EXPECT_EQ(s.record(), "Schema");
  }
}

TEST(McapBadInput, ADamagedSummaryFailsItsCrc) {
  auto f = valid_file(Compression::Zstd);
  const uint64_t summary_start = f.summary.summary_offsets.front().group_start;
  f.bytes.at(summary_start + 20) ^= 1;
  try {
    (void)from(f.bytes).read_summary();
    ADD_FAILURE() << "accepted";
  } catch (const McapError& e) {
    EXPECT_EQ(e.record(), "Footer");
    EXPECT_NE(e.problem().find("summary CRC"), std::string::npos) << e.what();
  }
}

TEST(McapBadInput, ADamagedDataSectionFailsTheDataEndCrc) {
  auto f = valid_file(Compression::Zstd);
  f.bytes.at(8 + 9 + 4 + 1) ^= 1;  // the header's profile: "ros2" -> "rps2"
  const McapError e = scan_error(f.bytes);
  EXPECT_EQ(e.record(), "DataEnd");
  EXPECT_NE(e.problem().find("data section CRC"), std::string::npos) << e.what();
}

TEST(McapBadInput, RandomDamageNeverCrashes) {
  for (const Compression c : {Compression::None, Compression::Zstd, Compression::Lz4}) {
    const auto f = valid_file(c);
    std::mt19937 rng(7);
    for (int i = 0; i < 1500; ++i) {
      auto bytes = f.bytes;
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) bytes[rng() % bytes.size()] = static_cast<uint8_t>(rng());
      try {
        from(bytes).scan(nullptr);
      } catch (const McapError&) {
      }
      try {
        (void)from(bytes).read_summary();
      } catch (const McapError&) {
      }
    }
  }
}
