// A cable's rod model and torsional stiffness: `model`, and GJ from exactly one of
// torsional_stiffness, shear_modulus (G pi r^4 / 2) or poisson_ratio (EI / (1 + nu), nu = 0.5 by
// default), with their errors at the key that is wrong.
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "job_test_support.h"

namespace wiresim {
namespace {

using test::expect_single_error;
using test::kWorldJob;

constexpr double kPi = std::numbers::pi;
// kWorldJob's cable: r = 0.01 m, E = 1e9 Pa, so EI = E pi r^4 / 4 = 7.853981633974483 N m^2.
constexpr double kEI = 1.0e9 * kPi * 1.0e-8 / 4.0;

// kWorldJob with `keys` (whole lines, each "    key: value\n") after youngs_modulus: the first
// added line is line 6.
std::string with_keys(std::string_view keys) {
  return test::with(kWorldJob, "    youngs_modulus: 1.0e9\n",
                    "    youngs_modulus: 1.0e9\n" + std::string(keys));
}

CableSpec cable_of(const std::string& yaml) {
  const Job job = parse_job(yaml, "good.yaml");
  EXPECT_TRUE(job.warnings.empty()) << format_warning(job.warnings.front());
  return job.cables.at(0);
}

TEST(JobTorsion, DefaultIsTheRodWithTorsionAndGjFromEiWithNuOneHalf) {
  const CableSpec c = cable_of(std::string(kWorldJob));
  EXPECT_EQ(c.model, CableModelKind::kTorsion);
  EXPECT_FALSE(c.torsional_stiffness_Nm2);
  EXPECT_FALSE(c.shear_modulus_Pa);
  EXPECT_EQ(c.poisson_ratio, 0.5);
  EXPECT_NEAR(cable_torsional_stiffness(c), kEI / 1.5, 1e-15 * kEI);
  EXPECT_NEAR(cable_torsional_stiffness(c), 5.235987755982989, 1e-14);
}

TEST(JobTorsion, GivenTorsionalStiffnessIsUsedAsIs) {
  const CableSpec c = cable_of(with_keys("    torsional_stiffness: 3.5\n"));
  EXPECT_EQ(c.torsional_stiffness_Nm2, 3.5);
  EXPECT_EQ(cable_torsional_stiffness(c), 3.5);
}

TEST(JobTorsion, ShearModulusGivesGTimesThePolarMomentOfTheSolidCircle) {
  const CableSpec c = cable_of(with_keys("    shear_modulus: 4.0e8\n"));
  EXPECT_EQ(c.shear_modulus_Pa, 4.0e8);
  // G pi r^4 / 2 = 4e8 * pi * 1e-8 / 2 = 2 pi.
  EXPECT_NEAR(cable_torsional_stiffness(c), 2.0 * kPi, 1e-14);
}

TEST(JobTorsion, ShearModulusIsPascalAndTheRadiusMillimetresInAMmFile) {
  const std::string mm = "units: {length: mm}\n" +
                         test::with(test::with(test::with(with_keys("    shear_modulus: 4.0e8\n"),
                                                          "radius: 0.01", "radius: 10"),
                                               "length: 2", "length: 2000"),
                                    "[1, 0, 0], tangent", "[1000, 0, 0], tangent");
  const CableSpec c = cable_of(mm);
  EXPECT_EQ(c.shear_modulus_Pa, 4.0e8);
  EXPECT_NEAR(cable_torsional_stiffness(c), 2.0 * kPi, 1e-13);
}

TEST(JobTorsion, PoissonRatioGivesEiOverOnePlusNu) {
  const CableSpec c = cable_of(with_keys("    poisson_ratio: 0.3\n"));
  EXPECT_EQ(c.poisson_ratio, 0.3);
  EXPECT_NEAR(cable_torsional_stiffness(c), kEI / 1.3, 1e-15 * kEI);
  EXPECT_NEAR(cable_torsional_stiffness(c), 6.041524333826525, 1e-14);
  // A given EI is the one divided.
  const CableSpec e = cable_of(with_keys("    bending_stiffness: 2.6\n    poisson_ratio: 0.3\n"));
  EXPECT_NEAR(cable_torsional_stiffness(e), 2.0, 1e-15);
}

TEST(JobTorsion, TorsionFreeModel) {
  EXPECT_EQ(cable_of(with_keys("    model: torsion_free\n")).model, CableModelKind::kTorsionFree);
  EXPECT_EQ(cable_of(with_keys("    model: torsion\n")).model, CableModelKind::kTorsion);
}

TEST(JobTorsion, UnknownModelSuggestsTheNearest) {
  expect_single_error(with_keys("    model: torsoin\n"), 6, 12, "cables[0].model",
                      "'torsoin' is not one of 'torsion' or 'torsion_free' (did you mean "
                      "'torsion'?)");
}

TEST(JobTorsion, AtMostOneSourceOfGjReportedAtTheSecondNamingTheFirst) {
  expect_single_error(with_keys("    torsional_stiffness: 3\n    shear_modulus: 4.0e8\n"), 7, 20,
                      "cables[0].shear_modulus",
                      "'shear_modulus' and 'torsional_stiffness' exclude each other");
  // The order written decides which is the second.
  expect_single_error(with_keys("    poisson_ratio: 0.3\n    torsional_stiffness: 3\n"), 7, 26,
                      "cables[0].torsional_stiffness",
                      "'torsional_stiffness' and 'poisson_ratio' exclude each other");
  const auto errors = test::job_errors(
      with_keys("    shear_modulus: 4.0e8\n    poisson_ratio: 0.3\n    torsional_stiffness: 3\n"));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].mark.line, 7);
  EXPECT_EQ(errors[0].message.find("'poisson_ratio' and 'shear_modulus'"), 0u);
  EXPECT_EQ(errors[1].mark.line, 8);
  EXPECT_EQ(errors[1].message.find("'torsional_stiffness' and 'shear_modulus'"), 0u);
}

TEST(JobTorsion, TorsionalStiffnessMustBePositiveAndInBounds) {
  expect_single_error(with_keys("    torsional_stiffness: 0\n"), 6, 26,
                      "cables[0].torsional_stiffness", "must be positive, got 0");
  expect_single_error(with_keys("    torsional_stiffness: -2\n"), 6, 26,
                      "cables[0].torsional_stiffness", "must be positive, got -2");
  expect_single_error(with_keys("    torsional_stiffness: 2e16\n"), 6, 26,
                      "cables[0].torsional_stiffness", "must be at most 1e+16 N m^2, got 2e16");
  expect_single_error(with_keys("    torsional_stiffness: 1e-19\n"), 6, 26,
                      "cables[0].torsional_stiffness", "must be at least 1e-18 N m^2, got 1e-19");
}

TEST(JobTorsion, ShearModulusMustBePositiveAndInBounds) {
  expect_single_error(with_keys("    shear_modulus: -4.0e8\n"), 6, 20, "cables[0].shear_modulus",
                      "must be positive, got -4.0e8");
  expect_single_error(with_keys("    shear_modulus: 0.5\n"), 6, 20, "cables[0].shear_modulus",
                      "must be at least 1 Pa, got 0.5");
  expect_single_error(with_keys("    shear_modulus: 2e13\n"), 6, 20, "cables[0].shear_modulus",
                      "must be at most 1e+13 Pa, got 2e13");
}

TEST(JobTorsion, PoissonRatioInMinusOneToOneHalf) {
  for (const char* nu : {"0.51", "-1", "-1.5", "2"}) {
    SCOPED_TRACE(nu);
    expect_single_error(with_keys("    poisson_ratio: " + std::string(nu) + "\n"), 6, 20,
                        "cables[0].poisson_ratio",
                        "Poisson's ratio must lie in (-1, 0.5], got " + std::string(nu) +
                            ": 0.5 is an incompressible material (the elastomer jacket of a "
                            "cable), and at -1 the shear modulus E / (2 (1 + nu)) would be "
                            "infinite");
  }
  expect_single_error(with_keys("    poisson_ratio: half\n"), 6, 20, "cables[0].poisson_ratio",
                      "expected a number, got a string 'half'");
  // The ends: 0.5 is allowed, just above -1 too.
  EXPECT_NEAR(cable_torsional_stiffness(cable_of(with_keys("    poisson_ratio: 0.5\n"))), kEI / 1.5,
              1e-15 * kEI);
  const Job auxetic = parse_job(with_keys("    poisson_ratio: -0.9\n"), "good.yaml");
  EXPECT_NEAR(cable_torsional_stiffness(auxetic.cables[0]), kEI / 0.1, 1e-13 * kEI);
}

TEST(JobTorsion, DerivedGjOutsideItsBoundsIsReportedAtTheKeyThatMadeIt) {
  // G = 1 Pa on r = 10 µm: G pi r^4 / 2 = 1.57e-20 N m^2.
  expect_single_error(
      test::with(with_keys("    shear_modulus: 1\n"), "radius: 0.01", "radius: 0.00001"), 6, 20,
      "cables[0].shear_modulus",
      "with radius 1e-05 m this modulus gives GJ = G pi r^4 / 2 = 1.57e-20 N m^2, outside the "
      "1e-18 ... 1e+16 N m^2 a torsional stiffness may have");
  // EI = 1e16 with nu = -0.9: GJ = 1e17.
  expect_single_error(with_keys("    bending_stiffness: 1e16\n    poisson_ratio: -0.9\n"), 7, 20,
                      "cables[0].poisson_ratio",
                      "this ratio gives GJ = EI / (1 + nu) = 1e+17 N m^2, outside the");
  // The default nu = 0.5 on EI = 1e-18: GJ = 6.7e-19, at the EI that made it.
  expect_single_error(with_keys("    bending_stiffness: 1e-18\n"), 6, 24,
                      "cables[0].bending_stiffness",
                      "with the default poisson_ratio 0.5 this gives GJ = EI / 1.5 = 6.67e-19 "
                      "N m^2, outside the 1e-18 ... 1e+16 N m^2");
}

TEST(JobTorsion, TorsionKeyOfATorsionFreeCableIsAWarning) {
  const Job job =
      parse_job(with_keys("    model: torsion_free\n    torsional_stiffness: 3\n"), "good.yaml");
  ASSERT_EQ(job.warnings.size(), 1u);
  const JobDiagnostic& w = job.warnings[0];
  EXPECT_EQ(w.mark.line, 7);
  EXPECT_EQ(w.mark.column, 26);
  EXPECT_EQ(w.mark.key_path, "cables[0].torsional_stiffness");
  EXPECT_EQ(w.message,
            "'torsional_stiffness' is ignored: a cable with 'model: torsion_free' has no "
            "torsional stiffness (no twist, no torque)");
  EXPECT_EQ(job.cables[0].model, CableModelKind::kTorsionFree);
  // Its value is still checked.
  expect_single_error(with_keys("    model: torsion_free\n    poisson_ratio: 0.7\n"), 7, 20,
                      "cables[0].poisson_ratio", "Poisson's ratio must lie in (-1, 0.5]");
}

TEST(JobTorsion, GjFarFromEiIsAPlausibilityWarning) {
  // GJ / EI = 100 / 7.85 = 12.7.
  const Job job = parse_job(with_keys("    torsional_stiffness: 100\n"), "w.yaml");
  ASSERT_EQ(job.warnings.size(), 1u);
  EXPECT_EQ(job.warnings[0].mark.line, 6);
  EXPECT_EQ(job.warnings[0].mark.column, 26);
  EXPECT_EQ(job.warnings[0].mark.key_path, "cables[0].torsional_stiffness");
  EXPECT_NE(job.warnings[0].message.find("this gives GJ / EI = 100 / 7.85 = 12.7, far from cables "
                                         "and hoses (0.1 ... 2"),
            std::string::npos)
      << job.warnings[0].message;
  // G = 1e7 Pa against E = 1e9: GJ / EI = 2 G / E = 0.02.
  const Job soft = parse_job(with_keys("    shear_modulus: 1.0e7\n"), "w.yaml");
  ASSERT_EQ(soft.warnings.size(), 1u);
  EXPECT_EQ(soft.warnings[0].mark.key_path, "cables[0].shear_modulus");
  EXPECT_NE(soft.warnings[0].message.find("= 0.02, far"), std::string::npos)
      << soft.warnings[0].message;
  // Inside the range: 2/3 (nu = 0.5), 0.8 (G = 4e8), and just inside its ends 0.1 and 2.
  EXPECT_TRUE(parse_job(with_keys("    shear_modulus: 4.0e8\n"), "ok.yaml").warnings.empty());
  EXPECT_TRUE(parse_job(with_keys("    shear_modulus: 5.1e7\n"), "ok.yaml").warnings.empty());
  EXPECT_TRUE(parse_job(with_keys("    shear_modulus: 9.9e8\n"), "ok.yaml").warnings.empty());
  EXPECT_EQ(parse_job(with_keys("    shear_modulus: 1.01e9\n"), "w.yaml").warnings.size(), 1u);
}

}  // namespace
}  // namespace wiresim
