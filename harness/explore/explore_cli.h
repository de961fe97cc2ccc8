// `ffconform explore` after its arguments are parsed (tools/cli.cpp declares them on CLI11): the
// checks that span several options, then the search, the classification or one printed scene.
#pragma once
#include <string>
#include <vector>

#include "harness/explore/explore.h"

namespace ff::explore {

// classify: case files to judge and print signatures for, instead of a search (when non-empty);
// printIndex >= 0: print that generated scene of o.seed and return. Returns the exit status; throws
// std::invalid_argument on a usage error (the CLI turns it into exit 2 with its message).
int explore_command(ExploreOptions o, const std::vector<std::string>& classify, bool classifying, long printIndex);

}  // namespace ff::explore
