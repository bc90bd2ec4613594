// The `wiresim verify` command as users and other programs see it: exit codes and JSON.
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"

namespace {

using wiresim::test_support::CommandRun;

// stdout only: the JSON lines must parse without the progress and error text.
CommandRun run(const std::string& args) {
  return wiresim::test_support::run_command(std::string(WIRESIM_EXE) + " " + args + " 2>/dev/null");
}

TEST(VerifyCommand, JsonHasTheDocumentedShape) {
  const CommandRun r = run("verify all --json");
  EXPECT_EQ(r.exit_code, 0);
  std::istringstream lines(r.out);
  std::string line;
  int cases = 0;
  int t3_cases = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("case"));
    ASSERT_TRUE(j["rows"].is_array());
    EXPECT_TRUE(j["passed"].get<bool>());
    const std::string name = j["case"];
    const auto& row = j["rows"][0];
    if (name == "b1") {
      EXPECT_TRUE(row.contains("slenderness") && row.contains("elements") &&
                  row.contains("l2_error"));
      EXPECT_TRUE(j.contains("order_slenderness_10"));
    } else if (name == "b2") {
      EXPECT_TRUE(row.contains("steps") && row.contains("newton_iterations"));
      EXPECT_EQ(row["midpoint"].size(), 3u);
    } else if (name == "cantilever") {
      EXPECT_EQ(row["tip"].size(), 3u);
      EXPECT_EQ(row["reference_tip"].size(), 3u);
      EXPECT_TRUE(row.contains("load"));
    } else if (name == "t1") {
      EXPECT_TRUE(row.contains("phi") && row.contains("torque_far") && row.contains("twist"));
    } else if (name == "t2") {
      EXPECT_TRUE(row.contains("elements") && row.contains("tip_error"));
      EXPECT_TRUE(j.contains("order"));
    } else if (name == "t3") {
      EXPECT_TRUE(row.contains("elements") && row.contains("tip_error") &&
                  row.contains("frame_error") && row.contains("fixed_point_residual"));
      EXPECT_EQ(row["tip"].size(), 3u);
      EXPECT_EQ(row["reference_tip"].size(), 3u);
      EXPECT_EQ(row["moment"].size(), 3u);
      EXPECT_TRUE(j.contains("order"));
      ++t3_cases;
    } else if (name == "t4") {
      EXPECT_TRUE(row.contains("elements") && row.contains("phi_critical"));
      EXPECT_EQ(j["buckled"]["negative_eigenvalues"].get<int>(), 0);
    } else if (name == "e1") {
      EXPECT_TRUE(row.contains("factor") && row.contains("first_indefinite_step") &&
                  j.contains("euler_load"));
      EXPECT_EQ(row["bifurcation_load"].size(), 2u);
      EXPECT_EQ(row["tip"].size(), 2u);
    } else if (name == "s1") {
      EXPECT_TRUE(row.contains("carriage_force_error") && row.contains("shape_error") &&
                  j.contains("order"));
    } else if (name == "s2") {
      EXPECT_TRUE(row.contains("normal_error") && row.contains("tension_jump") &&
                  j.contains("jump_tolerance"));
    } else if (name == "s3") {
      EXPECT_TRUE(row.contains("stop_force") && row.contains("slip") && j.contains("tolerance"));
    }
    ++cases;
  }
  EXPECT_GE(cases, 14);
  EXPECT_EQ(t3_cases, 1);
}

TEST(VerifyCommand, UnknownCaseIsBadInput) {
  EXPECT_EQ(run("verify nonsense").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
}

TEST(VerifyCommand, TextTableAndVersion) {
  const CommandRun r = run("verify cantilever");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("cantilever: PASS"), std::string::npos);
  EXPECT_NE(run("--version").out.find("0."), std::string::npos);
}

}  // namespace
