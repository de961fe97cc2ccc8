// The sensitivity half of `ffconform mutants`: each sensitivity mutant (harness/judge/sensitivity.h) over the
// eligible cases, with the cases that kill it and the cases that are blind to it, each with why.
#pragma once
#include <string>
#include <vector>

#include "harness/run/runner.h"

namespace ff {

struct SensitivityTables {
  std::string markdown;  // the kill table and the blind list
  int unexplained = 0;   // blind cases with no reason (a bound below the perturbation that still passed)
};

SensitivityTables sensitivity_tables(const std::vector<std::string>& eligible, const CaseContext& ctx);

}  // namespace ff
