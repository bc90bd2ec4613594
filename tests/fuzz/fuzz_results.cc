// libFuzzer target: the bytes as a results.json (read_results, what `wiresim render` and
// `wiresim compare` read). It must either return a RunResult or throw std::runtime_error naming
// the file; memory errors, undefined behaviour and other exceptions are findings.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "sim/results_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wiresim;
  static fuzz::InputFile file("results.json");
  const std::filesystem::path& path = file.write(data, size);
  try {
    (void)read_results(path);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find(path.string()) == std::string::npos) {
      fuzz::finding(std::string("message does not name the file: ") + e.what());
    }
  } catch (const std::exception& e) {
    fuzz::finding(std::string("read_results threw something other than std::runtime_error: ") +
                  e.what());
  }
  return 0;
}
