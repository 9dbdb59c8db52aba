#include <gtest/gtest.h>

#include <QByteArray>
#include <cstdint>
#include <cstring>
#include <limits>

#include "qt_print.h"
#include "rinscal/db/history_blob.h"

using rinscal::db::decodeHistory;
using rinscal::db::encodeHistory;
using rinscal::db::History;

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

double fromBits(std::uint64_t b) {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

QByteArray bytes(std::initializer_list<unsigned char> list) {
  QByteArray out;
  for (unsigned char c : list) out.append(static_cast<char>(c));
  return out;
}

// The uncompressed layout of docs/formats.md, written out by hand: magic,
// rows, columns, each name's length and UTF-8, the doubles row by row.
QByteArray documentedLayout() {
  return QByteArray("RCH1") + bytes({2, 0, 0, 0}) + bytes({2, 0, 0, 0}) + bytes({1, 0}) + QByteArray("t") +
         bytes({2, 0, 0xcf, 0x83}) /* σ */ + bytes({0, 0, 0, 0, 0, 0, 0xf0, 0x3f}) /* 1.0 */ +
         bytes({0, 0, 0, 0, 0, 0, 0, 0x80}) /* -0.0 */ + bytes({0, 0, 0, 0, 0, 0, 0x04, 0x40}) /* 2.5 */ +
         bytes({0, 0, 0, 0, 0, 0, 0xf0, 0x7f}) /* +inf */;
}

}  // namespace

TEST(HistoryBlob, IsQCompressOfTheDocumentedLayout) {
  const History h{{QStringLiteral("t"), QStringLiteral("σ")},
                  {1.0, -0.0, 2.5, std::numeric_limits<double>::infinity()}};
  const QByteArray blob = encodeHistory(h);
  const QByteArray plain = documentedLayout();
  EXPECT_EQ(qUncompress(blob), plain);
  // qCompress starts with the uncompressed length, 4 bytes big-endian.
  EXPECT_EQ(blob.left(4), bytes({0, 0, 0, static_cast<unsigned char>(plain.size())}));
  const std::optional<History> back = decodeHistory(qCompress(plain));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->columns, h.columns);
  ASSERT_EQ(back->values.size(), 4u);
  EXPECT_EQ(bits(back->values[1]), bits(-0.0));
}

TEST(HistoryBlob, RoundTripsEveryDoubleBitForBit) {
  History h;
  h.columns =
      QStringList{QStringLiteral("t_s"), QStringLiteral("x.gyro.bias.x"), QStringLiteral("σ 陀螺零偏")};
  const double specials[] = {0.0,
                             -0.0,
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest(),
                             std::numeric_limits<double>::epsilon(),
                             -std::numeric_limits<double>::infinity(),
                             fromBits(0x7ff8000000000123),  // a quiet NaN with a payload
                             fromBits(0xfff0000000000001),  // a negative signalling NaN
                             1.0 / 3.0,
                             -1e-300,
                             12345.678};
  for (double x : specials) h.values.push_back(x);
  const std::optional<History> back = decodeHistory(encodeHistory(h));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->columns, h.columns);
  EXPECT_EQ(back->rows(), 4);
  ASSERT_EQ(back->values.size(), h.values.size());
  for (std::size_t i = 0; i < h.values.size(); ++i) EXPECT_EQ(bits(back->values[i]), bits(h.values[i])) << i;
}

TEST(HistoryBlob, AnEmptyTableRoundTrips) {
  const std::optional<History> none = decodeHistory(encodeHistory(History{}));
  ASSERT_TRUE(none);
  EXPECT_EQ(*none, History{});
  const History noRows{{QStringLiteral("t_s"), QStringLiteral("x")}, {}};
  const std::optional<History> back = decodeHistory(encodeHistory(noRows));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, noRows);
  EXPECT_EQ(back->rows(), 0);
}

TEST(HistoryBlob, WhatIsNotThatLayoutIsRefused) {
  const QByteArray plain = documentedLayout();
  EXPECT_FALSE(decodeHistory(QByteArray()));
  EXPECT_FALSE(decodeHistory(plain)) << "not compressed";
  EXPECT_FALSE(decodeHistory(qCompress(QByteArray("RCH2") + plain.mid(4)))) << "another magic";
  EXPECT_FALSE(decodeHistory(qCompress(plain.left(11)))) << "header cut short";
  EXPECT_FALSE(decodeHistory(qCompress(plain.left(13)))) << "a name's length cut short";
  EXPECT_FALSE(decodeHistory(qCompress(plain.left(16)))) << "a name cut short";
  EXPECT_FALSE(decodeHistory(qCompress(plain.left(plain.size() - 1)))) << "a value cut short";
  EXPECT_FALSE(decodeHistory(qCompress(plain + bytes({0})))) << "a byte left over";
  QByteArray moreRows = plain;
  moreRows[4] = 3;
  EXPECT_FALSE(decodeHistory(qCompress(moreRows))) << "fewer values than the header's rows";
  EXPECT_TRUE(decodeHistory(qCompress(plain)));
}
