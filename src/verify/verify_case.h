// The verification suite: benchmarks with their acceptance bounds (`wiresim verify`,
// docs/verification.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace wiresim {

// The outcome of one verification case. `json` is the stable machine-readable record (other
// programs read it: add keys, never rename or remove them); `text` is the human table.
struct CaseResult {
  std::string name;
  bool passed = false;
  nlohmann::json json;
  std::string text;
};

struct VerifyCase {
  const char* name;
  const char* description;
  CaseResult (*run)();
};

// Every case, in the order `wiresim verify all` runs them.
const std::vector<VerifyCase>& verify_cases();

CaseResult verify_b1();
CaseResult verify_b2();
CaseResult verify_cantilever();
CaseResult verify_b3();
CaseResult verify_b4();
CaseResult verify_mesh();
CaseResult verify_t1();
CaseResult verify_t2();
CaseResult verify_t3();
CaseResult verify_t4();
CaseResult verify_e1();
CaseResult verify_s1();
CaseResult verify_s2();
CaseResult verify_s3();

}  // namespace wiresim
