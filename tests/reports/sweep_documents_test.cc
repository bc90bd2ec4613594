// The sweep's documents from a result built by hand: the same variants and numbers in
// sweep.json, sweep.csv, junit.xml and index.html, the heat map for two keys of a grid, the curve
// for one, and text escaped wherever it lands.
#include "reports/sweep_documents.h"

#include <string>

#include <gtest/gtest.h>

namespace wiresim::reports {
namespace {

using sweep::CheckResult;
using sweep::SweepResult;
using sweep::VariantResult;
using sweep::Verdict;

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

sweep::Vary vary(const std::string& path, std::vector<std::string> values) {
  sweep::Vary v;
  v.path = path;
  v.indexed_path = path;
  v.type = sweep::ScalarType::kNumber;
  v.job_value = values.front();
  v.values = std::move(values);
  return v;
}

CheckResult check(const std::string& limit, double worst, double margin, const char* status) {
  CheckResult c;
  c.cable = "rope";
  c.limit = limit;
  c.unit = "N";
  c.status = status;
  c.limit_value = 10;
  c.worst_value = worst;
  c.margin = margin;
  c.step = 3;
  c.where = "a & b";
  return c;
}

// A 2 x 2 grid: v000 passes, v001 violates, v002 is invalid, v003 passes.
SweepResult grid() {
  SweepResult r;
  r.job_name = "rope <1>";
  r.job_file = "jobs/rope.yaml";
  r.varies = {vary("cables[0].length", {"1.1", "1.3"}),
              vary("limits.max_clamp_force", {"7", "10"})};
  r.parallel = 2;
  const Verdict verdicts[] = {Verdict::kPassed, Verdict::kLimitViolated, Verdict::kInvalid,
                              Verdict::kPassed};
  for (int k = 0; k < 4; ++k) {
    VariantResult v;
    v.id = "v00" + std::to_string(k);
    v.values = {r.varies[0].values[static_cast<size_t>(k / 2)],
                r.varies[1].values[static_cast<size_t>(k % 2)]};
    v.job_file = "variants/" + v.id + ".yaml";
    v.run_dir = "runs/" + v.id;
    v.process.started = true;
    v.process.exit_code = k == 1 ? 1 : k == 2 ? 2 : 0;
    v.verdict = verdicts[k];
    if (k != 2) {
      v.has_report = true;
      v.report_status = "ok";
      const double margin = k == 1 ? -0.25 : 0.1 * k + 0.05;
      v.checks = {
          check("max_clamp_force", 10 * (1 - margin), margin, k == 1 ? "failed" : "passed")};
      v.worst_margin = margin;
      v.worst_check = "rope max_clamp_force";
    } else {
      v.message = "variants/v002.yaml:7:5: cables[0].elements: must be >= 1";
    }
    r.variants.push_back(v);
  }
  return r;
}

TEST(SweepDocuments, JsonHoldsEveryVariantAndCheck) {
  const nlohmann::json j = sweep_json(grid());
  EXPECT_EQ(j["schema"], "wiresim.sweep/1");
  EXPECT_EQ(j["mode"], "grid");
  EXPECT_EQ(j["varied"][0]["values"][1], 1.3);
  EXPECT_EQ(j["counts"]["passed"], 2);
  EXPECT_EQ(j["counts"]["limit_violated"], 1);
  EXPECT_EQ(j["counts"]["invalid"], 1);
  EXPECT_FALSE(j["passed"]);
  ASSERT_EQ(j["variants"].size(), 4u);
  EXPECT_EQ(j["variants"][1]["values"]["limits.max_clamp_force"], 10.0);
  EXPECT_EQ(j["variants"][1]["verdict"], "limit_violated");
  EXPECT_EQ(j["variants"][1]["checks"][0]["margin"], -0.25);
  EXPECT_EQ(j["variants"][1]["checks"][0]["worst_value"], 12.5);
  EXPECT_EQ(j["variants"][1]["worst_margin"], -0.25);
  EXPECT_TRUE(j["variants"][2]["worst_margin"].is_null());
  EXPECT_TRUE(j["variants"][2]["status"].is_null());
  EXPECT_EQ(j["variants"][2]["exit_code"], 2);
}

TEST(SweepDocuments, CsvHasOneRowPerVariant) {
  const std::string csv = sweep_csv(grid());
  EXPECT_EQ(count(csv, "\n"), 5u);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "id,cables[0].length,limits.max_clamp_force,exit_code,verdict,worst_margin,"
            "worst_check,rope.max_clamp_force.status,rope.max_clamp_force.worst,"
            "rope.max_clamp_force.margin");
  EXPECT_NE(csv.find("\nv001,1.1,10,1,limit_violated,-0.25,rope max_clamp_force,failed,12.5,"
                     "-0.25\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nv002,1.3,7,2,invalid,,,,,\n"), std::string::npos) << csv;
}

TEST(SweepDocuments, JunitHasATestCasePerVariantAndLimit) {
  const std::string xml = sweep_junit_xml(grid());
  EXPECT_EQ(count(xml, "<testcase "), 7u);  // 4 runs, 3 checks
  EXPECT_NE(xml.find("tests=\"7\" failures=\"1\" errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testsuite name=\"rope &lt;1&gt; sweep\""), std::string::npos);
  EXPECT_NE(xml.find("classname=\"v002 cables[0].length=1.3 limits.max_clamp_force=7\" "
                     "name=\"run\"><error message=\"invalid job (exit 2): "
                     "variants/v002.yaml:7:5: cables[0].elements: must be &gt;= 1\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("name=\"rope max_clamp_force\"><failure message=\"worst 12.5 N against the "
                     "limit 10 N, margin -25.0 %"),
            std::string::npos)
      << xml;
}

TEST(SweepDocuments, IndexShowsAHeatMapForTwoKeys) {
  const std::string html = sweep_index_html(grid());
  EXPECT_EQ(count(html, "<svg "), 1u);
  EXPECT_EQ(count(html, "<rect x="), 4u + 11u);  // the cells and the legend
  EXPECT_EQ(count(html, "<tr id=\"v00"), 4u);
  EXPECT_NE(html.find("<title>wiresim sweep: rope &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("FAIL: 4 variants: 2 passed, 1 violated a limit, 1 invalid"),
            std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/v000/report.html\">v000</a>"), std::string::npos);
  EXPECT_EQ(html.find("<a href=\"runs/v002/report.html\">"), std::string::npos);  // none written
  EXPECT_NE(html.find(">-25%</text>"), std::string::npos);                        // v001's cell
  EXPECT_NE(html.find(">invalid job</text>"), std::string::npos);                 // v002's cell
  EXPECT_NE(html.find("(a &amp; b)"), std::string::npos);  // escaped in the titles
  EXPECT_EQ(html.find("a & b"), std::string::npos);
  // Every element opened is closed (the document is well-formed XML as far as tags go).
  EXPECT_EQ(count(html, "<svg"), count(html, "</svg>"));
  EXPECT_EQ(count(html, "<table>"), count(html, "</table>"));
  EXPECT_EQ(count(html, "<tr"), count(html, "</tr>"));
  EXPECT_EQ(count(html, "<a "), count(html, "</a>"));
}

TEST(SweepDocuments, TheHeatMapsColoursSpanTheSweepsMargins) {
  SweepResult r = grid();
  for (VariantResult& v : r.variants) {
    if (v.worst_margin) v.worst_margin = -10.0 * (1.0 + static_cast<double>(v.id.back() - '0'));
  }
  const std::string svg = sweep_margin_svg(r);
  // Only violations: the legend runs from 0 to the worst margin, -4000 % (v003), in 6 steps.
  EXPECT_EQ(count(svg, "<rect x="), 4u + 6u);
  EXPECT_NE(svg.find(">0%</text>"), std::string::npos);
  EXPECT_NE(svg.find(">-4000%</text>"), std::string::npos) << svg;
  EXPECT_EQ(svg.find(">+"), std::string::npos);
  EXPECT_NE(svg.find(">-800%</text>"), std::string::npos);
  // The worst cell has the darkest red and white text; a milder one is lighter.
  EXPECT_NE(svg.find("fill=\"#c82828\""), std::string::npos);
  EXPECT_NE(svg.find("fill=\"#ffffff\">-4000%</text>"), std::string::npos) << svg;
}

TEST(SweepDocuments, OneKeyGivesACurveAndThreeKeysNoPlot) {
  SweepResult r = grid();
  r.varies.pop_back();
  for (VariantResult& v : r.variants) v.values.pop_back();
  const std::string curve = sweep_margin_svg(r);
  EXPECT_NE(curve.find("<polyline"), std::string::npos);
  EXPECT_EQ(count(curve, "<circle"), 3u);  // the invalid variant has no margin
  r = grid();
  r.varies.push_back(vary("cables[0].radius", {"0.005"}));
  for (VariantResult& v : r.variants) v.values.push_back("0.005");
  EXPECT_EQ(sweep_margin_svg(r), "");
  EXPECT_EQ(count(sweep_index_html(r), "<svg"), 0u);
  r = grid();
  r.zip = true;
  EXPECT_NE(sweep_margin_svg(r).find("<polyline"), std::string::npos);
}

}  // namespace
}  // namespace wiresim::reports
