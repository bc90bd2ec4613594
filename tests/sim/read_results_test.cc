// read_results on documents that are not results: each must be a std::runtime_error naming the
// file (wiresim render's exit 2), never json's own exceptions or a silently wrong value.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sim/results_json.h"

namespace wiresim {
namespace {

// A results.json without steps whose summary.steps is written as `steps`.
std::string summary_with_steps(const std::string& steps) {
  return R"({"schema":"wiresim.results/1","summary":{"status":"ok","steps":)" + steps +
         R"(,"motion_steps":0,"newton_iterations":0,"motion_newton_iterations":0,"cutbacks":0,)"
         R"("solve_seconds":0},"steps":[]})";
}

class ReadResults : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_;
  }
  // The message of the runtime_error read_results throws for text, "" if it throws none.
  std::string error_for(const std::string& text) {
    try {
      (void)read_results(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  void TearDown() override { std::filesystem::remove(path_); }

  std::filesystem::path path_ = std::filesystem::temp_directory_path() /
                                ("wiresim-read-results-" + std::to_string(::getpid()) + ".json");
};

TEST_F(ReadResults, IntegersAreReadInRange) {
  EXPECT_EQ(read_results(write(summary_with_steps("2147483647"))).summary.steps, 2147483647);
  // An integral double is the same integer.
  EXPECT_EQ(read_results(write(summary_with_steps("5.0"))).summary.steps, 5);
}

TEST_F(ReadResults, AnIntegerOutOfRangeIsAnErrorNotAWrappedValue) {
  const std::string wrapped = error_for(summary_with_steps("4294967296"));  // was read as 0
  EXPECT_EQ(wrapped.rfind(path_.string() + ": ", 0), 0u) << wrapped;
  EXPECT_NE(wrapped.find("found 4294967296"), std::string::npos) << wrapped;
  // A double out of int range was undefined behaviour in the cast.
  EXPECT_NE(error_for(summary_with_steps("1e300")).find("found 1e+300"), std::string::npos);
  EXPECT_NE(error_for(summary_with_steps("2.5")).find("found 2.5"), std::string::npos);
  EXPECT_NE(error_for(summary_with_steps("\"3\"")).find("found a string"), std::string::npos);
}

TEST_F(ReadResults, ADocumentThatIsNotAnObjectIsNotResults) {
  const std::string expected = path_.string() + ": not a wiresim.results/1 file";
  EXPECT_EQ(error_for("[1, 2, 3]"), expected);
  EXPECT_EQ(error_for(R"({"schema": 1})"), expected);
  EXPECT_EQ(error_for(R"({"schema": "wiresim.results/2"})"), expected);
}

}  // namespace
}  // namespace wiresim
