// libFuzzer target for the scenario loader: any input must either load or be refused with an
// InputError. Every other exception, a crash, a leak or undefined behaviour is a bug.
//
//   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
//         -DAWDSIM_BUILD_FUZZ=ON -DAWDSIM_BUILD_TESTS=OFF -DAWDSIM_BUILD_BENCH=OFF
//   cmake --build build-fuzz --target scenario_loader_fuzzer
//   mkdir -p /tmp/awdsim-corpus
//   ./build-fuzz/fuzz/scenario_loader_fuzzer -max_total_time=60 /tmp/awdsim-corpus fuzz/corpus
// (libFuzzer writes new inputs into the first directory; keep the checked-in seeds clean)

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "scenarios/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // the input is a scenario file; a line "#set KEY=VALUE" at the end also exercises --set
  std::string yaml(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  const std::string marker = "\n#set ";
  const auto at = yaml.rfind(marker);
  if (at != std::string::npos) overrides.push_back(yaml.substr(at + marker.size()));
  awdsim::Scenario s;
  try {
    s = awdsim::LoadScenarioString(yaml, "fuzz.yaml", overrides);
  } catch (const awdsim::InputError&) {
    return 0;  // the expected way to refuse bad input
  }
  // what loads must dump, and the dump must load (no InputError here) to the same dump
  const std::string dump = awdsim::DumpResolvedYaml(s);
  const awdsim::Scenario again = awdsim::LoadScenarioString(dump, "fuzz.yaml");
  if (awdsim::DumpResolvedYaml(again) != dump) std::abort();
  return 0;
}
