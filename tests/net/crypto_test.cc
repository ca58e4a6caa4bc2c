#include "net/crypto.h"

#include <gtest/gtest.h>

namespace classmate::net {
namespace {

TEST(HmacSha256, MatchesRfc4231TestCase2) {
  EXPECT_EQ(ToHex(HmacSha256("Jefe", "what do ya want for nothing?")),
            "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(RandomBytes, GivesDistinctNonces) {
  const std::string a = RandomBytes(kNonceBytes), b = RandomBytes(kNonceBytes);
  EXPECT_EQ(a.size(), kNonceBytes);
  EXPECT_NE(a, b);
}

TEST(RecordCipher, OpensWhatTheOtherSideSealed) {
  const std::string key(32, 'k');
  RecordCipher tx(key, RecordCipher::kClientToServer), rx(key, RecordCipher::kClientToServer);
  for (const std::string msg : {"", "velocity", "another record"}) {
    const std::string record = tx.Seal(msg);
    EXPECT_EQ(record.size(), msg.size() + kTagBytes);
    const auto opened = rx.Open(record);
    ASSERT_TRUE(opened);
    EXPECT_EQ(*opened, msg);
  }
}

TEST(RecordCipher, RejectsTamperedRecord) {
  const std::string key(32, 'k');
  RecordCipher tx(key, RecordCipher::kClientToServer), rx(key, RecordCipher::kClientToServer);
  std::string record = tx.Seal("drive forward");
  record[3] ^= 1;
  EXPECT_FALSE(rx.Open(record));
  // The stream is broken for good: a later genuine record does not open either.
  EXPECT_FALSE(rx.Open(tx.Seal("x")));
}

TEST(RecordCipher, RejectsReplayedAndReorderedRecords) {
  const std::string key(32, 'k');
  RecordCipher tx(key, RecordCipher::kClientToServer);
  const std::string first = tx.Seal("one"), second = tx.Seal("two");
  RecordCipher replay(key, RecordCipher::kClientToServer);
  ASSERT_TRUE(replay.Open(first));
  EXPECT_FALSE(replay.Open(first));
  RecordCipher reorder(key, RecordCipher::kClientToServer);
  EXPECT_FALSE(reorder.Open(second));
}

TEST(RecordCipher, DirectionsDoNotMix) {
  const std::string key(32, 'k');
  RecordCipher c2s(key, RecordCipher::kClientToServer), s2c(key, RecordCipher::kServerToClient);
  EXPECT_FALSE(s2c.Open(c2s.Seal("reflected")));
}

}  // namespace
}  // namespace classmate::net
