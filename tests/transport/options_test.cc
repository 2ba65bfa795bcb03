#include "umbra/transport/options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "umbra/core/check.h"

namespace umbra::transport {
namespace {

using ::testing::HasSubstr;

template <class F>
std::string InvalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument>";
}

TEST(ResolveDomainId, PrefersTheFlagOverTheEnvironment) {
  EXPECT_EQ(ResolveDomainId(7, "3"), 7);
  EXPECT_EQ(ResolveDomainId(std::nullopt, "3"), 3);
  EXPECT_EQ(ResolveDomainId(std::nullopt, nullptr), 0);
  EXPECT_EQ(ResolveDomainId(std::nullopt, ""), 0);
  EXPECT_EQ(ResolveDomainId(std::nullopt, "232"), 232);
}

TEST(ResolveDomainId, RejectsValuesOutsideTheDomainRange) {
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveDomainId(233, nullptr); }),
              HasSubstr("domain id: 233 is not in [0, 232]"));
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveDomainId(-1, nullptr); }), HasSubstr("-1"));
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveDomainId(std::nullopt, "500"); }),
              HasSubstr("UMBRA_DOMAIN: 500"));
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveDomainId(std::nullopt, "4x"); }),
              HasSubstr("UMBRA_DOMAIN: '4x' is not an integer"));
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveDomainId(std::nullopt, " 4"); }),
              HasSubstr("UMBRA_DOMAIN: ' 4'"));
}

TEST(ResolveDomainId, ReadsUmbraDomainFromTheEnvironment) {
  ASSERT_EQ(setenv("UMBRA_DOMAIN", "12", 1), 0);
  EXPECT_EQ(ResolveDomainId(std::nullopt), 12);
  EXPECT_EQ(ResolveDomainId(5), 5);
  ASSERT_EQ(unsetenv("UMBRA_DOMAIN"), 0);
  EXPECT_EQ(ResolveDomainId(std::nullopt), 0);
}

TEST(ResolveProfile, MapsTransportNamesToProfiles) {
  EXPECT_EQ(ResolveProfile(std::nullopt, nullptr), kLocalProfile);
  EXPECT_EQ(ResolveProfile(std::nullopt, "local"), kLocalProfile);
  EXPECT_EQ(ResolveProfile(std::nullopt, "network"), kNetworkProfile);
  EXPECT_EQ(ResolveProfile("network", "local"), kNetworkProfile);
  EXPECT_EQ(ResolveProfile("local", "network"), kLocalProfile);
  EXPECT_EQ(ResolveProfile("my_profile", "network"), "my_profile");
}

TEST(ResolveProfile, RejectsAnUnknownTransport) {
  EXPECT_THAT(InvalidArgumentMessage([] { ResolveProfile(std::nullopt, "tcp"); }),
              HasSubstr("UMBRA_TRANSPORT: 'tcp'"));
}

TEST(ResolveProfilesFile, FindsTheShippedFileByDefault) {
  ASSERT_EQ(unsetenv("UMBRA_PROFILES"), 0);
  const std::filesystem::path file = ResolveProfilesFile(std::nullopt);
  EXPECT_EQ(file.filename(), "umbra_profiles.xml");
  EXPECT_TRUE(std::filesystem::is_regular_file(file));
}

TEST(ResolveProfilesFile, HonoursTheFlagAndTheEnvironment) {
  const std::filesystem::path shipped = ResolveProfilesFile(std::nullopt);
  EXPECT_EQ(ResolveProfilesFile(shipped.string()), shipped);
  ASSERT_EQ(setenv("UMBRA_PROFILES", "/nonexistent/umbra.xml", 1), 0);
  try {
    ResolveProfilesFile(std::nullopt);
    ADD_FAILURE() << "a missing UMBRA_PROFILES file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/umbra.xml"));
  }
  EXPECT_EQ(ResolveProfilesFile(shipped.string()), shipped);
  ASSERT_EQ(unsetenv("UMBRA_PROFILES"), 0);
}

TEST(ParticipantOptions, DefaultsAreValid) { EXPECT_NO_THROW(ParticipantOptions().Validate()); }

TEST(ParticipantOptions, ValidateNamesTheField) {
  ParticipantOptions options;
  options.domain_id = 300;
  EXPECT_THAT(InvalidArgumentMessage([&] { options.Validate(); }),
              HasSubstr("ParticipantOptions.domain_id must be in [0, 232], got 300"));
  options = ParticipantOptions();
  options.name = "";
  EXPECT_THAT(InvalidArgumentMessage([&] { options.Validate(); }), HasSubstr("name"));
  for (double lease : {0.0, -1.0, 1e9, std::nan("")}) {
    options = ParticipantOptions();
    options.liveliness_lease_s = lease;
    EXPECT_THAT(InvalidArgumentMessage([&] { options.Validate(); }),
                HasSubstr("ParticipantOptions.liveliness_lease_s must be in (0, 3600], got " +
                          FormatValue(lease)))
        << lease;
  }
}

}  // namespace
}  // namespace umbra::transport
