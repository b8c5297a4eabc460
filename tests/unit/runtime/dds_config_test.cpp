#include "conbe/runtime/dds_config.hpp"
#include "conbe/runtime/config.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

using conbe::rt::DdsConfig;
using conbe::rt::Discovery;

TEST(DdsConfig, DefaultsToMulticastOnTheEnvironmentDomain) {
  setenv("ROS_DOMAIN_ID", "17", 1);
  unsetenv("ROS_DISCOVERY_SERVER");
  unsetenv("CONBE_DDS_CONFIG");
  const DdsConfig c = DdsConfig::load("");
  EXPECT_EQ(c.domain_id, 17);
  EXPECT_EQ(c.discovery, Discovery::Multicast);
}

TEST(DdsConfig, ReadsPeersAndServerFromAFile) {
  unsetenv("ROS_DISCOVERY_SERVER");
  conbe::testing::TempDir dir;
  const DdsConfig peers = DdsConfig::load(dir.write("a.yaml", "discovery: peers\npeers: [10.0.0.2, 10.0.0.3]\n"));
  EXPECT_EQ(peers.discovery, Discovery::Peers);
  EXPECT_EQ(peers.peers.size(), 2u);
  const DdsConfig server = DdsConfig::load(dir.write("b.yaml", "server: 10.0.0.1:11888\nshared_memory: false\n"));
  EXPECT_EQ(server.discovery, Discovery::Server);
  EXPECT_EQ(server.server_address, "10.0.0.1");
  EXPECT_EQ(server.server_port, 11888);
  EXPECT_FALSE(server.shared_memory);
}

TEST(DdsConfig, RejectsBadAddressesWithFileLineAndKey) {
  conbe::testing::TempDir dir;
  try {
    static_cast<void>(DdsConfig::load(dir.write("c.yaml", "discovery: peers\npeers:\n  - robot.local\n")));
    FAIL();
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("c.yaml:3: key 'peers[0]': expected an IPv4 address"));
  }
  EXPECT_THROW(static_cast<void>(DdsConfig::load(dir.write("d.yaml", "discovery: carrier-pigeon\n"))),
               conbe::rt::ConfigError);
  EXPECT_THROW(static_cast<void>(DdsConfig::load(dir.write("e.yaml", "discovery: peers\n"))), conbe::rt::ConfigError);
}

TEST(DdsConfig, LocalhostOnlyFromTheFileOrTheEnvironment) {
  unsetenv("ROS_DISCOVERY_SERVER");
  unsetenv("CONBE_DDS_CONFIG");
  conbe::testing::TempDir dir;
  setenv("ROS_LOCALHOST_ONLY", "0", 1);
  EXPECT_FALSE(DdsConfig::load("").localhost_only);
  EXPECT_TRUE(DdsConfig::load(dir.write("a.yaml", "localhost_only: true\n")).localhost_only);
  setenv("ROS_LOCALHOST_ONLY", "1", 1);
  EXPECT_TRUE(DdsConfig::load("").localhost_only);
  EXPECT_FALSE(DdsConfig::load(dir.write("b.yaml", "localhost_only: false\n")).localhost_only);
  setenv("ROS_LOCALHOST_ONLY", "yes", 1);
  EXPECT_THROW(static_cast<void>(DdsConfig::load("")), conbe::rt::ConfigError);
  setenv("ROS_LOCALHOST_ONLY", "1", 1);
  try {
    static_cast<void>(DdsConfig::load(dir.write("c.yaml", "interfaces: [10.0.0.2]\n")));
    FAIL() << "no error";
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("c.yaml:1: key 'interfaces': interfaces and localhost_only exclude each other"));
  }
}
