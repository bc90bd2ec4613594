// The `wiresim verify` command as users and other programs see it: exit codes and JSON.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct CommandRun {
  int exit_code;
  std::string out;
};

CommandRun run(const std::string& args) {
  const std::string command = std::string(WIRESIM_EXE) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

TEST(VerifyCommand, JsonHasTheDocumentedShape) {
  const CommandRun r = run("verify all --json");
  EXPECT_EQ(r.exit_code, 0);
  std::istringstream lines(r.out);
  std::string line;
  int cases = 0;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.contains("case"));
    ASSERT_TRUE(j["rows"].is_array());
    EXPECT_TRUE(j["passed"].get<bool>());
    const std::string name = j["case"];
    const auto& row = j["rows"][0];
    if (name == "b1") {
      EXPECT_TRUE(row.contains("slenderness") && row.contains("elements") && row.contains("l2_error"));
      EXPECT_TRUE(j.contains("order_slenderness_10"));
    } else if (name == "b2") {
      EXPECT_TRUE(row.contains("steps") && row.contains("newton_iterations"));
      EXPECT_EQ(row["midpoint"].size(), 3u);
    } else if (name == "cantilever") {
      EXPECT_EQ(row["tip"].size(), 3u);
      EXPECT_EQ(row["reference_tip"].size(), 3u);
      EXPECT_TRUE(row.contains("load"));
    }
    ++cases;
  }
  EXPECT_GE(cases, 3);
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
