// The MAVLink 2 codec (flyaware/mavlink/mavlink.h) against the MAVLink specification: CRC_EXTRA
// per message as the published C headers of the definitions list them, the X.25 check value,
// wire order and payload truncation, and the parser's handling of bad input.
#include "flyaware/mavlink/mavlink.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

namespace flyaware::mavlink {
namespace {

TEST(MavlinkTest, CrcExtraOfEveryMessageIsThePublishedOne) {
  // MAVLINK_MSG_ID_<NAME>_CRC of the C library generated from minimal.xml and common.xml.
  const std::map<std::string, int> published = {{"HEARTBEAT", 50},
                                                {"PARAM_REQUEST_READ", 214},
                                                {"PARAM_VALUE", 220},
                                                {"PARAM_SET", 168},
                                                {"ATTITUDE_QUATERNION", 246},
                                                {"COMMAND_LONG", 152},
                                                {"COMMAND_ACK", 143},
                                                {"SET_ATTITUDE_TARGET", 49},
                                                {"HIGHRES_IMU", 93},
                                                {"ESC_STATUS", 10},
                                                {"ODOMETRY", 91}};
  ASSERT_EQ(messages().size(), published.size());
  for (const MessageDef& d : messages())
    EXPECT_EQ(crcExtra(d), published.at(d.name)) << d.name;
}

TEST(MavlinkTest, X25CheckValue) {
  const std::string s = "123456789";  // CRC-16/MCRF4XX check value 0x6F91
  EXPECT_EQ(crcAccumulate(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0x6F91);
}

TEST(MavlinkTest, WireOrderAndLengthsFollowTheSpecification) {
  const MessageDef* sat = find("SET_ATTITUDE_TARGET");
  ASSERT_NE(sat, nullptr);
  EXPECT_EQ(payloadLength(*sat, false), 39);  // MAVLINK_MSG_ID_82_MIN_LEN
  EXPECT_EQ(payloadLength(*sat), 51);         // with thrust_body[3]
  const std::vector<FieldDef> w = wireOrder(*sat);
  EXPECT_EQ(w.front().name, "time_boot_ms");
  EXPECT_EQ(w[1].name, "q");
  EXPECT_EQ(w[6].name, "target_system");
  EXPECT_EQ(w.back().name, "thrust_body");
  EXPECT_EQ(payloadLength(*find("ODOMETRY"), false), 230);
  EXPECT_EQ(payloadLength(*find("HIGHRES_IMU"), false), 62);
  EXPECT_EQ(payloadLength(*find("ESC_STATUS"), false), 57);
  EXPECT_EQ(payloadLength(*find("HEARTBEAT"), false), 9);
}

TEST(MavlinkTest, FramesRoundTripWithTruncatedPayloads) {
  const MessageDef& def = *find("PARAM_SET");
  Fields in;
  in.numbers["target_system"] = {1};
  in.numbers["target_component"] = {1};
  in.text["param_id"] = "MC_ROLLRATE_K";
  in.numbers["param_value"] = {1.25};
  in.numbers["param_type"] = {9};  // MAV_PARAM_TYPE_REAL32
  const std::vector<std::uint8_t> frame = encodeFrame(def, in, 7, 255, 190);
  EXPECT_EQ(frame[0], 0xFD);
  EXPECT_EQ(frame[1], 23u);  // the whole payload: its last byte (param_type) is not zero
  FrameParser parser;
  const std::vector<Frame> out = parser.feed(frame);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].seq, 7);
  EXPECT_EQ(out[0].sysid, 255);
  EXPECT_EQ(out[0].compid, 190);
  const Fields f = decodePayload(def, out[0].payload);
  EXPECT_EQ(f.text.at("param_id"), "MC_ROLLRATE_K");
  EXPECT_FLOAT_EQ(f.numbers.at("param_value")[0], 1.25);
  // Trailing zeros are cut and come back as zeros.
  Fields hb;
  hb.numbers["custom_mode"] = {0};
  hb.numbers["type"] = {2};
  const std::vector<std::uint8_t> short_frame = encodeFrame(*find("HEARTBEAT"), hb, 0, 1, 1);
  EXPECT_EQ(short_frame[1], 5u);  // custom_mode (4 zero bytes) and type = 2; the rest zero
  const std::vector<Frame> hbs = parser.feed(short_frame);
  ASSERT_EQ(hbs.size(), 1u);
  const Fields back = decodePayload(*find("HEARTBEAT"), hbs[0].payload);
  EXPECT_EQ(back.numbers.at("type")[0], 2);
  EXPECT_EQ(back.numbers.at("mavlink_version")[0], 0);
}

TEST(MavlinkTest, ParserCountsAndSkipsBadInputAndResynchronizes) {
  const MessageDef& def = *find("ATTITUDE_QUATERNION");
  Fields a;
  a.numbers["q1"] = {1.0};
  a.numbers["rollspeed"] = {0.5};
  std::vector<std::uint8_t> good = encodeFrame(def, a, 1, 1, 1);
  std::vector<std::uint8_t> bad_crc = good;
  bad_crc[12] ^= 0x40;
  std::vector<std::uint8_t> unknown = good;
  unknown[7] = 0x99;  // message id 0x99 is not one of the bridge's
  std::vector<std::uint8_t> v1 = {0xFE, 2, 0, 1, 1, 0, 0xAA, 0xBB, 0x12, 0x34};
  std::vector<std::uint8_t> stream = {0x00, 0x13, 0x37};
  for (const auto* part : {&bad_crc, &unknown, &v1, &good})
    stream.insert(stream.end(), part->begin(), part->end());
  FrameParser p;
  // Fed one byte at a time: a frame split across reads is kept until complete.
  std::vector<Frame> frames;
  for (std::uint8_t b : stream)
    for (Frame& fr : p.feed(&b, 1))
      frames.push_back(fr);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FLOAT_EQ(decodePayload(def, frames[0].payload).numbers.at("rollspeed")[0], 0.5f);
  EXPECT_EQ(p.counters().crc_errors, 1u);
  EXPECT_GE(p.counters().unknown_ids, 1u);
  EXPECT_EQ(p.counters().mavlink1, 1u);
  EXPECT_GE(p.counters().skipped_bytes, 3u);
  // A signed frame (incompat flag 1, 13 signature bytes) is taken; an unknown flag is not.
  std::vector<std::uint8_t> hb = encodeFrame(*find("HEARTBEAT"), Fields{}, 2, 1, 1);
  std::vector<std::uint8_t> signed_frame = hb;
  signed_frame[2] = 0x01;
  // The CRC covers the incompatibility byte: recompute it for the signed variant.
  std::uint16_t crc = crcAccumulate(signed_frame.data() + 1, signed_frame.size() - 3);
  const std::uint8_t extra = crcExtra(*find("HEARTBEAT"));
  crc = crcAccumulate(&extra, 1, crc);
  signed_frame[signed_frame.size() - 2] = static_cast<std::uint8_t>(crc & 0xFF);
  signed_frame[signed_frame.size() - 1] = static_cast<std::uint8_t>(crc >> 8);
  signed_frame.insert(signed_frame.end(), 13, 0xA5);
  FrameParser q;
  EXPECT_EQ(q.feed(signed_frame).size(), 1u);
  std::vector<std::uint8_t> odd = hb;
  odd[2] = 0x02;
  EXPECT_TRUE(q.feed(odd).empty());
  EXPECT_EQ(q.counters().malformed, 1u);
}

TEST(MavlinkTest, OutOfRangeAndNonFiniteIntegersSaturate) {
  const MessageDef& def = *find("COMMAND_LONG");
  Fields in;
  in.numbers["command"] = {1e9};
  in.numbers["confirmation"] = {-5};
  in.numbers["target_system"] = {std::nan("")};
  const Fields out = decodePayload(def, encodePayload(def, in));
  EXPECT_EQ(out.numbers.at("command")[0], 65535);
  EXPECT_EQ(out.numbers.at("confirmation")[0], 0);
  EXPECT_EQ(out.numbers.at("target_system")[0], 0);
}

}  // namespace
}  // namespace flyaware::mavlink
