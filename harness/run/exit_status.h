// The exit status of every ffconform command (README.md, "Exit status").
#pragma once

namespace ff {

enum class ExitStatus : int {
  Pass = 0,        // every result PASS, KNOWN-DEVIATION, UNSUPPORTED by @requires (QUALITY-WARNING too,
                   // unless --warnings-fail)
  Failures = 1,    // some result is a failure
  Usage = 2,       // a usage or input error: bad flag or value, no such file, bad deviation list,
                   // bad case file, missing or stale golden
  Incomplete = 3,  // results are missing: a job died, a worker's answer was lost (BAD-OUTPUT), no case
                   // was selected, or a requested backend could not run (without --allow-unsupported)
};

constexpr int exit_code(ExitStatus s) { return static_cast<int>(s); }

}  // namespace ff
