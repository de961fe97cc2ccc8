// `ffconform explore` argument handling, kept here so the CLI's dispatcher needs one line.
#pragma once
#include <string>
#include <vector>

namespace ff::explore {

// args: everything after "explore". Returns the exit status; throws std::invalid_argument on a
// usage error (the CLI turns it into exit 2 with its message).
int explore_main(const std::vector<std::string>& args);

}  // namespace ff::explore
