// CSV waypoint reader: accepted layouts and error positions.
#include "robot/csv_waypoints.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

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

// A hostile file's field is quoted in at most 40 characters, never whole (5 MB used to be
// echoed), and a number beyond the range of a double is named so.
TEST(CsvWaypoints, MessagesQuoteShortExcerpts) {
  const std::string huge(5'000'000, '7');
  const std::string message = error_of("time,J1\n0,0\n1," + huge + "x\n");
  EXPECT_EQ(message, "job.csv:3:3: bad number '" + std::string(40, '7') + "...' in column 2 (J1)");
  EXPECT_EQ(error_of("0,1\n1,1e400\n"),
            "job.csv:2:3: bad number '1e400' in column 2 (joint 1): beyond the range of a double");
  EXPECT_EQ(error_of(std::string("0,1\n1,2\0\n", 9)),
            "job.csv:2:3: bad number '2\\0' in column 2 (joint 1)");
  EXPECT_EQ(error_of("time,A\x01\n0,1\n"),
            "job.csv:1:6: joint name 'A\\x01' is not printable UTF-8 text (control characters "
            "or invalid bytes)");
}

TEST(CsvWaypoints, RowAndColumnLimits) {
  CsvLimits limits;
  limits.max_rows = 2;
  try {
    (void)parse_waypoints_csv("0,1\n1,2\n2,3\n", "job.csv", limits);
    ADD_FAILURE() << "more rows than the limit were read";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "job.csv:3:1: more than 2 waypoint rows, the most a waypoint file may have");
  }
  limits = CsvLimits{};
  limits.max_columns = 3;
  try {
    (void)parse_waypoints_csv("0,1,2,3\n", "job.csv", limits);
    ADD_FAILURE() << "more columns than the limit were read";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "job.csv:1:7: more than 3 columns (time and the joints), the most a waypoint file "
                 "may have");
  }
  // A million commas do not become a million fields.
  EXPECT_EQ(error_of("0,1\n1" + std::string(1'000'000, ',') + "\n"),
            "job.csv:2:1: expected 2 fields (time and 1 joints), found more");
}

TEST(CsvWaypoints, PositionsOfEveryValue) {
  const WaypointTable table = parse_waypoints_csv("time,A1,A2\n# c\n0, 1,  2\n\n 1.5,3,4\n", "j");
  ASSERT_EQ(table.lines, (std::vector<int>{3, 5}));
  EXPECT_EQ(table.column_of(0, 0), 1);
  EXPECT_EQ(table.column_of(0, 1), 4);
  EXPECT_EQ(table.column_of(0, 2), 8);
  EXPECT_EQ(table.column_of(1, 0), 2);
  EXPECT_EQ(table.column_of(1, 2), 8);
}

// A FIFO without a writer would block the read forever; it is refused at once.
TEST(CsvWaypoints, OnlyRegularFilesAreRead) {
  const std::filesystem::path fifo =
      std::filesystem::temp_directory_path() /
      ("wiresim_robot_csv_fifo_" + std::to_string(::getpid()) + ".csv");
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    (void)read_waypoints_csv(fifo);
    ADD_FAILURE() << "a FIFO was read";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "waypoint file '" + fifo.string() +
                                         "': it is a FIFO (named pipe), not a regular file");
  }
  std::filesystem::remove(fifo);
  CsvLimits limits;
  limits.max_bytes = 4;
  const std::filesystem::path big =
      std::filesystem::temp_directory_path() /
      ("wiresim_robot_csv_big_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(big) << "0,1\n1,2\n";
  EXPECT_THROW((void)read_waypoints_csv(big, limits), std::runtime_error);
  EXPECT_EQ(read_waypoints_csv(big).waypoints.size(), 2u);
  std::filesystem::remove(big);
}

}  // namespace
}  // namespace wiresim
