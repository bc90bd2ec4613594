// CSV waypoint reader: accepted layouts and error positions.
#include "robot/csv_waypoints.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace wiresim {
namespace {

std::string error_of(std::string_view text) {
  try {
    (void)parse_waypoints_csv(text, "job.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CsvWaypoints, ReadsHeaderCommentsAndCrlfFromAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "wiresim_robot_csv_waypoints_test.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "# KR 120 job, degrees\r\n"
           "time, A1, A2\r\n"
           "\r\n"
           "0.0, 0, -120   # start\r\n"
           "2.886,-75.3,+1e1\r\n";
  }
  const WaypointTable table = read_waypoints_csv(path);
  std::filesystem::remove(path);
  EXPECT_EQ(table.joint_names, (std::vector<std::string>{"A1", "A2"}));
  ASSERT_EQ(table.waypoints.size(), 2u);
  EXPECT_EQ(table.waypoints[0].time, 0.0);
  EXPECT_EQ(table.waypoints[0].q, Eigen::Vector2d(0, -120));
  EXPECT_EQ(table.waypoints[1].time, 2.886);
  EXPECT_EQ(table.waypoints[1].q, Eigen::Vector2d(-75.3, 10));
}

TEST(CsvWaypoints, HeaderIsOptional) {
  const WaypointTable table = parse_waypoints_csv("0,1,2,3\n1,4,5,6", "job.csv");
  EXPECT_TRUE(table.joint_names.empty());
  ASSERT_EQ(table.waypoints.size(), 2u);
  EXPECT_EQ(table.waypoints[1].q, Eigen::Vector3d(4, 5, 6));
}

TEST(CsvWaypoints, BadNumberNamesLineAndColumn) {
  // Line 4, third field starts at character 11.
  EXPECT_EQ(error_of("time,A1,A2\n# comment\n0, 1, 2\n1.0, 2.0, abc\n"),
            "job.csv:4:11: bad number 'abc' in column 3 (A2)");
  EXPECT_EQ(error_of("0,1\n1,2x\n"), "job.csv:2:3: bad number '2x' in column 2 (joint 1)");
  EXPECT_EQ(error_of("0,1\n1,\n"), "job.csv:2:3: bad number '' in column 2 (joint 1)");
  EXPECT_EQ(error_of("0,nan\n"), "job.csv:1:3: bad number 'nan' in column 2 (joint 1)");
}

TEST(CsvWaypoints, WrongColumnCount) {
  EXPECT_EQ(error_of("time,A1,A2\n0,1,2\n1,2\n"),
            "job.csv:3:1: expected 3 fields (time and 2 joints), found 2");
  EXPECT_EQ(error_of("time,A1\n0,1,2\n"),
            "job.csv:2:1: expected 2 fields (time and 1 joints), found 3");
}

TEST(CsvWaypoints, OtherErrors) {
  EXPECT_EQ(error_of("t,A1\n0,1\n"), "job.csv:1:1: header must start with 'time', found 't'");
  EXPECT_EQ(error_of("time,A1\n# nothing\n"), "job.csv:3:1: no waypoint rows");
  EXPECT_EQ(error_of("0,1\n"
                     "  0,2\n"),
            "job.csv:2:3: time 0 is not after the previous row's 0 (times must increase strictly)");
  EXPECT_EQ(error_of("0\n"),
            "job.csv:1:1: expected a time column and at least one joint column, found 1 field");
  EXPECT_THROW((void)read_waypoints_csv("/nonexistent/wiresim.csv"), std::runtime_error);
}

}  // namespace
}  // namespace wiresim
