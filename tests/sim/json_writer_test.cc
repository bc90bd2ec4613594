#include "sim/json_writer.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace wiresim {
namespace {

TEST(JsonWriter, WritesWhatAJsonParserReadsBackExactly) {
  const double third = 1.0 / 3.0;
  const double tiny = 4.9e-324;  // the smallest subnormal
  JsonWriter w;
  w.begin_object().key("a").value(third).key("b").begin_array().value(1).value(-2).end_array();
  w.key("c").begin_object().key("t").value(true).key("f").value(false).key("n").null().end_object();
  w.key("v").value(Eigen::Vector3d(1e300, -0.0, tiny));
  w.key("inf").value(std::numeric_limits<double>::infinity());
  w.key("nan").value(std::nan(""));
  w.key("text").value("quote \" backslash \\ tab \t newline \n ü");
  w.key("empty").begin_array().end_array();
  w.line_break().key("list").value(std::vector<double>{0.1, 0.2}).end_object();
  const std::string text = w.take();
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j["a"].get<double>(), third);
  EXPECT_EQ(j["b"], nlohmann::json::array({1, -2}));
  EXPECT_TRUE(j["c"]["t"].get<bool>());
  EXPECT_FALSE(j["c"]["f"].get<bool>());
  EXPECT_TRUE(j["c"]["n"].is_null());
  EXPECT_EQ(j["v"][0].get<double>(), 1e300);
  EXPECT_EQ(j["v"][1].get<double>(), 0.0);
  EXPECT_EQ(j["v"][2].get<double>(), tiny);
  EXPECT_TRUE(j["inf"].is_null());  // JSON has no infinity
  EXPECT_TRUE(j["nan"].is_null());
  EXPECT_EQ(j["text"].get<std::string>(), "quote \" backslash \\ tab \t newline \n ü");
  EXPECT_TRUE(j["empty"].empty());
  EXPECT_EQ(j["list"][1].get<double>(), 0.2);
  EXPECT_NE(text.find("\n\"list\""), std::string::npos);  // the requested line break
}

TEST(JsonWriter, ShortestRoundTripNumbers) {
  JsonWriter w;
  w.begin_array().value(0.1).value(100.0).value(1.5e-7).end_array();
  EXPECT_EQ(w.take(), "[0.1,100,1.5e-07]");
}

}  // namespace
}  // namespace wiresim
