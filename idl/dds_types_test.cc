// Checks that the fastddsgen-generated types serialise and deserialise losslessly,
// which is what the transport relies on.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "lsnav/dds/weightsPubSubTypes.h"
#include "lsnav/proto/config.pb.h"

namespace {

TEST(DdsTypes, WeightsRoundTripThroughCdr) {
  lsnav::dds::Weights in;
  in.experiment_id("exp");
  in.version(7);
  in.layout_hash(0xdeadbeefcafeULL);
  in.values({1.5f, -2.0f, 3.25f});

  lsnav::dds::WeightsPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(
      type.getSerializedSizeProvider(&in)());
  ASSERT_TRUE(type.serialize(&in, &payload));
  lsnav::dds::Weights out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.experiment_id(), "exp");
  EXPECT_EQ(out.version(), 7u);
  EXPECT_EQ(out.layout_hash(), 0xdeadbeefcafeULL);
  EXPECT_EQ(out.values(), in.values());
}

TEST(ProtoTypes, ConfigSchemaIsLinked) {
  lsnav::proto::ExperimentConfig config;
  config.mutable_env()->mutable_reward()->set_r_lost(-1);
  EXPECT_EQ(config.env().reward().r_lost(), -1);
}

}  // namespace
