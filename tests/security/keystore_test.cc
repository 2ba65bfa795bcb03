// umbra::security: identity names, the per-role grants, and CheckIdentity
// finding each way an identity can be broken.
#include "umbra/security/keystore.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "umbra/security/documents.h"

namespace umbra::security {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const IdentityName kRobot3{Role::kRobot, 3};

TEST(IdentityName, RoundTripsAndRejectsOtherNames) {
  for (const char* text : {"robot-3", "supervisor", "bridge", "monitor"})
    EXPECT_EQ(IdentityName::Parse(text).ToString(), text);
  for (const char* text : {"robot-0", "robot-", "robot-x", "Robot-3", "admin", ""}) {
    EXPECT_THROW(IdentityName::Parse(text), std::invalid_argument) << text;
  }
  EXPECT_EQ(kRobot3.Subject(), "CN=robot-3,O=Umbra");
}

TEST(IdentityPartition, NamesItsRobotAndNothingElse) {
  EXPECT_EQ(RobotOfIdentityPartition(IdentityPartition(3)), 3);
  EXPECT_EQ(RobotOfIdentityPartition(IdentityPartition(4095)), 4095);
  for (const char* name :
       {"", "*", "umbra_identity_robot-", "umbra_identity_robot-0", "umbra_identity_robot-3x",
        "umbra_identity_supervisor", "umbra_tile_1_1", "robot-3"}) {
    EXPECT_EQ(RobotOfIdentityPartition(name), std::nullopt) << name;
  }
}

TEST(KeystoreOptions, ALifetimeUnderADayIsRefusedWithItsValue) {
  InitOptions init;
  init.days = 0;
  try {
    init.Validate();
    ADD_FAILURE() << "days = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "days must be >= 1, got 0");
  }
  IssueOptions issue;
  issue.days = -3;
  EXPECT_THROW(issue.Validate(), std::invalid_argument);
  issue.days = 1;
  EXPECT_NO_THROW(issue.Validate());
}

TEST(Documents, GrantsFollowTheRole) {
  const std::string robot = PermissionsXml(kRobot3, "2026-01-01T00:00:00Z", "2027-01-01T00:00:00Z");
  const std::string publish =
      robot.substr(robot.find("<publish>"), robot.find("</publish>") - robot.find("<publish>"));
  EXPECT_THAT(publish, HasSubstr("umbra_agent_state"));
  EXPECT_THAT(publish, Not(HasSubstr("umbra_mission")));
  EXPECT_THAT(publish, Not(HasSubstr("umbra_pose")));
  // It publishes in its own identity partition and in tiles, in no other
  // robot's and not everywhere.
  EXPECT_THAT(publish, HasSubstr("<partition>" + IdentityPartition(3) + "</partition>"));
  EXPECT_THAT(publish, Not(HasSubstr("<partition>*</partition>")));
  EXPECT_EQ(publish.find("umbra_identity"), publish.rfind("umbra_identity"));
  EXPECT_THAT(robot, HasSubstr("<default>DENY</default>"));
  EXPECT_THAT(PermissionsXml({Role::kMonitor, 0}, "a", "b"), Not(HasSubstr("<publish>")));
  EXPECT_THAT(GovernanceXml(), HasSubstr("<allow_unauthenticated_participants>false"));
}

std::string Slurp(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class Keystore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("umbra-keystore-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    InitKeystore(dir_, {});
    IssueIdentity(dir_, kRobot3, {30, std::nullopt});
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Problems(double valid_for_s = 0.0) const {
    std::string all;
    for (const CheckProblem& p : CheckIdentity(dir_, kRobot3, valid_for_s))
      all += p.file.filename().string() + ": " + p.what + "\n";
    return all;
  }
  fs::path dir_;
};

TEST_F(Keystore, AFreshIdentityChecksAndListsAndInitRefusesToOverwrite) {
  EXPECT_EQ(Problems(), "");
  EXPECT_EQ(ListIdentities(dir_), std::vector<IdentityName>{kRobot3});
  EXPECT_THROW(InitKeystore(dir_, {}), std::runtime_error);
  EXPECT_THROW(IssueIdentity(dir_, kRobot3, {0, std::nullopt}), std::invalid_argument);
}

TEST_F(Keystore, ValidityIsCheckedAgainstTheTimeNeeded) {
  EXPECT_EQ(Problems(29 * 86400.0), "");
  EXPECT_THAT(Problems(31 * 86400.0), HasSubstr("cert.pem: expires"));
}

TEST_F(Keystore, ValidFromSetsTheWindowAndExpiredOrFutureIdentitiesAreFound) {
  IssueIdentity(dir_, kRobot3, {1, ParseUtcDate("2020-01-01")});
  EXPECT_THAT(Problems(),
              HasSubstr("cert.pem: does not verify against the CA: certificate has expired"));
  EXPECT_THAT(Slurp(dir_ / "identities/robot-3/permissions.xml"),
              HasSubstr("<not_before>2020-01-01T00:00:00Z</"
                        "not_before><not_after>2020-01-02T00:00:00Z</not_after>"));
  // Ahead of a window that starts in 30 days.
  const std::chrono::year_month_day ahead{
      std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now()) +
      std::chrono::days(30)};
  char date[16];
  std::snprintf(date, sizeof date, "%04d-%02u-%02u", static_cast<int>(ahead.year()),
                static_cast<unsigned>(ahead.month()), static_cast<unsigned>(ahead.day()));
  IssueIdentity(dir_, kRobot3, {1, ParseUtcDate(date)});
  EXPECT_THAT(Problems(), HasSubstr("certificate is not yet valid"));
  // Past the CA's own end (ten years): refused.
  EXPECT_THROW(IssueIdentity(dir_, kRobot3, {1, ParseUtcDate("2999-01-01")}), std::runtime_error);
}

TEST(ParseUtcDate, ReadsDaysSinceTheEpochAndNamesBadText) {
  EXPECT_EQ(ParseUtcDate("1970-01-02"), 86400);
  EXPECT_EQ(ParseUtcDate("2026-12-16"), 1797379200);
  for (const char* bad :
       {"2026-02-30", "2026-13-01", "16.12.2026", "2026-12-16x", "1969-12-31", ""}) {
    try {
      ParseUtcDate(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(std::string("'") + bad + "'"));
    }
  }
}

TEST_F(Keystore, AKeyOfAnotherIdentityIsFound) {
  IssueIdentity(dir_, {Role::kBridge, 0}, {});
  fs::copy_file(dir_ / "identities/bridge/key.pem", dir_ / "identities/robot-3/key.pem",
                fs::copy_options::overwrite_existing);
  EXPECT_THAT(Problems(), HasSubstr("key.pem: does not match"));
}

TEST_F(Keystore, AGrantForAnotherSubjectIsFound) {
  IssueIdentity(dir_, {Role::kRobot, 5}, {});
  fs::copy_file(dir_ / "identities/robot-5/permissions.p7s",
                dir_ / "identities/robot-3/permissions.p7s", fs::copy_options::overwrite_existing);
  EXPECT_THAT(Problems(), HasSubstr("permissions.p7s: grant for 'CN=robot-5,O=Umbra'"));
}

TEST_F(Keystore, ReissuingRevokesTheEarlierCertificate) {
  const fs::path old_bundle = dir_ / "old";
  ExportIdentity(dir_, kRobot3, old_bundle);
  IssueIdentity(dir_, kRobot3, {30, std::nullopt});
  EXPECT_EQ(Problems(), "") << "the new certificate is valid";
  // The old bundle's certificate against the keystore's new CRL.
  fs::copy_file(dir_ / "public/crl.pem", old_bundle / "public/crl.pem",
                fs::copy_options::overwrite_existing);
  std::string problems;
  for (const CheckProblem& p : CheckIdentity(old_bundle, kRobot3)) problems += p.what + "\n";
  EXPECT_THAT(problems, HasSubstr("certificate revoked"));
}

TEST_F(Keystore, RevocationReachesTheCrlAndExportLeavesTheCaKeyBehind) {
  RevokeIdentity(dir_, kRobot3);
  EXPECT_THAT(Problems(), HasSubstr("certificate revoked"));
  IssueIdentity(dir_, kRobot3, {});  // re-issued: a new serial, not on the CRL
  EXPECT_EQ(Problems(), "");
  const fs::path out = dir_ / "bundle";
  ExportIdentity(dir_, kRobot3, out);
  EXPECT_FALSE(fs::exists(out / "private"));
  EXPECT_TRUE(CheckIdentity(out, kRobot3).empty());
}

// Split CAs: the identity CA signs certificates and the CRL, the permissions
// CA governance and grants. Each signature checks only against its own CA.
TEST(SplitKeystore, EachCaSignsOnlyItsOwnDocumentsAndABundleCarriesBoth) {
  const fs::path dir =
      fs::temp_directory_path() / ("umbra-split-keystore-test-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  InitKeystore(dir, {30, true});
  IssueIdentity(dir, kRobot3, {10, std::nullopt});
  const IdentityFiles files = IdentityFiles::In(dir, kRobot3);
  EXPECT_EQ(files.permissions_ca_certificate, dir / "public/permissions-ca.cert.pem");
  EXPECT_NE(Slurp(files.permissions_ca_certificate), Slurp(files.ca_certificate));
  EXPECT_TRUE(fs::exists(dir / "private/permissions-ca.key.pem"));
  EXPECT_TRUE(CheckIdentity(dir, kRobot3).empty());
  // A grant signed by the identity CA (as an unsplit keystore would) is found.
  const fs::path single = dir.string() + "-single";
  fs::remove_all(single);
  InitKeystore(single, {30, false});
  IssueIdentity(single, kRobot3, {10, std::nullopt});
  EXPECT_EQ(IdentityFiles::In(single, kRobot3).permissions_ca_certificate,
            single / "public/ca.cert.pem");
  fs::copy_file(single / "identities/robot-3/permissions.p7s", files.permissions,
                fs::copy_options::overwrite_existing);
  std::string problems;
  for (const CheckProblem& p : CheckIdentity(dir, kRobot3))
    problems += p.file.filename().string() + ": " + p.what + "\n";
  EXPECT_THAT(problems, HasSubstr("permissions.p7s"));
  IssueIdentity(dir, kRobot3, {10, std::nullopt});
  const fs::path bundle = dir / "bundle";
  ExportIdentity(dir, kRobot3, bundle);
  EXPECT_TRUE(fs::exists(bundle / "public/permissions-ca.cert.pem"));
  EXPECT_FALSE(fs::exists(bundle / "private"));
  EXPECT_TRUE(CheckIdentity(bundle, kRobot3).empty());
  fs::remove_all(dir);
  fs::remove_all(single);
}

}  // namespace
}  // namespace umbra::security
