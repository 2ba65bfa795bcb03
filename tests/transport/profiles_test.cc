// The shipped profiles file, read the way Participant reads it, without
// creating a participant (so nothing touches the network).
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <memory>
#include <sstream>

#include "umbra/transport/options.h"

namespace umbra::transport {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
using eprosima::fastrtps::types::ReturnCode_t;
using ::testing::ElementsAre;

class Profiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("SKIP_DEFAULT_XML_FILE", "1", 0);
    const std::string file = ResolveProfilesFile(std::nullopt).string();
    ASSERT_EQ(dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file),
              ReturnCode_t::RETCODE_OK)
        << file;
  }

  static dds::DomainParticipantQos Load(const std::string& profile) {
    dds::DomainParticipantQos qos;
    EXPECT_EQ(dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                  profile, qos),
              ReturnCode_t::RETCODE_OK)
        << profile;
    return qos;
  }

  static std::string Text(const eprosima::fastrtps::rtps::Locator_t& locator) {
    std::ostringstream out;
    out << locator;
    return out.str();
  }
};

// No shared memory: SHM ports of SIGKILLed processes broke restarted ones (transport/README.md).
TEST_F(Profiles, LocalUsesOnlyLoopbackUdp) {
  const dds::DomainParticipantQos qos = Load(kLocalProfile);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto udp =
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(qos.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr);
  EXPECT_THAT(udp->interfaceWhiteList, ElementsAre("127.0.0.1"));
  EXPECT_GE(udp->maxInitialPeersRange, 60u);
}

TEST_F(Profiles, LocalDiscoversByUnicastOnLoopbackOnly) {
  const dds::DomainParticipantQos qos = Load(kLocalProfile);
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  ASSERT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_THAT(Text(*builtin.metatrafficUnicastLocatorList.begin()),
              ::testing::HasSubstr("127.0.0.1"));
  ASSERT_EQ(builtin.initialPeersList.size(), 1u);
  EXPECT_THAT(Text(*builtin.initialPeersList.begin()), ::testing::HasSubstr("127.0.0.1"));
}

TEST_F(Profiles, NetworkUsesUdpOnEveryInterface) {
  const dds::DomainParticipantQos qos = Load(kNetworkProfile);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto udp =
      std::dynamic_pointer_cast<UDPv4TransportDescriptor>(qos.transport().user_transports[0]);
  ASSERT_NE(udp, nullptr);
  EXPECT_TRUE(udp->interfaceWhiteList.empty());
  EXPECT_TRUE(qos.wire_protocol().builtin.initialPeersList.empty());
}

}  // namespace
}  // namespace umbra::transport
