// The user-error tier: a mistake in a case file (or an unreadable one), reported with where it is,
// the offending token and a hint, never a crash. what() is
//   FILE:LINE:COL: error: MESSAGE\n  TOKEN\n  hint: HINT
// with the TOKEN and hint lines left out when empty, and ":LINE:COL" left out when line is 0
// (errors about the file as a whole, such as "cannot open").
#pragma once
#include <stdexcept>
#include <string>

#include "harness/base/excerpt.h"
#include "harness/case/scene.h"

namespace ff {

struct UserError : std::runtime_error {
  SourceLoc loc;
  std::string token, hint;
  UserError(SourceLoc where, std::string msg, std::string tok = {}, std::string hnt = {})
      : std::runtime_error(
            format(where, excerpt(msg, 4 * kExcerptBytes), excerpt(tok), excerpt(hnt, 12 * kExcerptBytes))),
        loc(std::move(where)),
        token(excerpt(tok)),  // a hostile token is quoted, not echoed (harness/base/excerpt.h)
        hint(std::move(hnt)) {}

  // Builds what(): location, message, then the token and hint lines when present.
  static std::string format(const SourceLoc& at, const std::string& msg, const std::string& tok,
                            const std::string& hnt) {
    std::string s = at.line > 0 ? at.str() : at.file;
    s += ": error: " + msg;
    if (!tok.empty()) s += "\n  " + tok;
    if (!hnt.empty()) s += "\n  hint: " + hnt;
    return s;
  }
};

}  // namespace ff
