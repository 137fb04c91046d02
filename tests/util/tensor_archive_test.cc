// The obspace archive: round trips of every type, and every way a file can
// be broken is an ArchiveError naming it (never a crash).
#include "obspace/util/tensor_archive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace obspace {
namespace {

TensorArchive Sample() {
  TensorArchive ar("checkpoint");
  ar.PutF32("a/f32", std::vector<float>{1.5f, -0.0f, std::numeric_limits<float>::denorm_min(), 3e38f});
  ar.PutF64("f64", std::vector<double>{0.1 + 0.2, -1e300});
  ar.PutI64("i64", std::vector<int64_t>{-1, std::numeric_limits<int64_t>::max()});
  ar.PutBytes("bytes", std::string("\0\1\2\xff", 4));
  ar.PutF32("empty", std::vector<float>{});
  ar.PutText("config", "task: hopper\nsac:\n  tau: 0.005\n\"quoted\" \\ back\ttab\x01");
  return ar;
}

std::string ErrorOf(const std::string& bytes) {
  try {
    TensorArchive::Parse(bytes, "/x/ck");
  } catch (const ArchiveError& e) {
    return e.what();
  }
  return "";
}

TEST(TensorArchive, RoundTripsEveryTypeExactly) {
  const TensorArchive back = TensorArchive::Parse(Sample().Serialize(), "mem");
  const TensorArchive a = Sample();
  EXPECT_EQ(back.kind(), "checkpoint");
  EXPECT_EQ(back.F32("a/f32"), a.F32("a/f32"));
  EXPECT_TRUE(std::signbit(back.F32("a/f32")[1]));
  EXPECT_EQ(back.F64("f64"), a.F64("f64"));
  EXPECT_EQ(back.I64("i64"), a.I64("i64"));
  EXPECT_EQ(back.Bytes("bytes"), std::string("\0\1\2\xff", 4));
  EXPECT_TRUE(back.F32("empty").empty());
  EXPECT_EQ(back.Text("config"), a.Text("config"));
  EXPECT_EQ(back.Serialize(), a.Serialize());
}

TEST(TensorArchive, MissingOrMistypedEntriesAreNamed) {
  const TensorArchive a = Sample();
  try {
    a.F32("nope");
    ADD_FAILURE();
  } catch (const ArchiveError& e) {
    EXPECT_STREQ(e.what(), "the checkpoint has no array 'nope'");
  }
  try {
    a.I64("f64");
    ADD_FAILURE();
  } catch (const ArchiveError& e) {
    EXPECT_STREQ(e.what(), "the checkpoint's array 'f64' is f64, not i64");
  }
}

TEST(TensorArchive, BrokenFilesAreRefusedNamingTheFile) {
  const std::string good = Sample().Serialize();
  // Torn at every length: never accepted, never a crash.
  for (size_t n = 0; n < good.size(); n += 7) {
    const std::string msg = ErrorOf(good.substr(0, n));
    EXPECT_EQ(msg.rfind("'/x/ck' is not a readable obspace archive (", 0), 0u) << n << ": " << msg;
  }
  std::string flipped = good;
  flipped.back() ^= 0x40;
  EXPECT_NE(ErrorOf(flipped).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(ErrorOf(good + "x").find("truncated or padded"), std::string::npos);
  EXPECT_NE(ErrorOf("PK\3\4 a zip file of LibTorch's").find("a LibTorch file of an older obspace"), std::string::npos);
  EXPECT_NE(ErrorOf("just some text that is long enough").find("no obspace magic"), std::string::npos);
}

TEST(TensorArchive, LayoutIsTheDocumentedOne) {
  // magic, little-endian header length, JSON header, 8-byte aligned data.
  const std::string b = Sample().Serialize();
  EXPECT_EQ(b.substr(0, 8), "OBSARCH1");
  uint64_t h = 0;
  std::memcpy(&h, b.data() + 8, 8);
  const std::string header = b.substr(16, h);
  EXPECT_EQ(header.rfind("{\"format\": \"obspace-archive\", \"version\": 1, \"kind\": \"checkpoint\"", 0), 0u) << header;
  EXPECT_NE(header.find("\"a/f32\": {\"dtype\": \"f32\", \"count\": 4, \"offset\": 0}"), std::string::npos) << header;
  float first = 0;
  std::memcpy(&first, b.data() + 16 + h, 4);
  EXPECT_EQ(first, 1.5f);
}

TEST(Crc32, MatchesTheStandardCheckValue) { EXPECT_EQ(Crc32("123456789"), 0xCBF43926u); }

}  // namespace
}  // namespace obspace
