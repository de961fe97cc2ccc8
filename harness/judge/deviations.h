// Known deviations of a backend from the GL 2.1 specification, as rules: golden/deviations/<backend>.txt.
// A rule names one behaviour of the backend and says, in code (harness/judge/deviation_rules.cpp),
// which scenes show it and which parts of a comparison it explains; it never names a case, so a new
// scene that meets the same behaviour is recognised.
//
// Format, one rule per line:      <rule id> | <predicate> | <spec section> | <reason>
//   - '#' as the first non-blank character makes the line a comment; blank lines are ignored;
//   - the rule id is [a-z0-9-]+ and unique in the file; the predicate is one of FF_DEVIATION_PREDICATES;
//   - the reason is everything after the third '|' (it may contain '|' and '#');
//   - every field is trimmed and must be non-empty.
// A malformed line is an error "file:line: ..." (DeviationFileError), never silently skipped; the
// file must be a regular file of at most kMaxDeviationFileBytes.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ff {

// The parts a failing comparison is made of; a rule explains some of them.
#define FF_FAILURE_PARTS(X)                                               \
  X(VertexColor, "vertex colours")                                        \
  X(VertexPosition, "vertex positions")                                   \
  X(VertexStructure, "primitive structure (count, kind or vertex count)") \
  X(Coverage, "coverage")                                                 \
  X(PixelColor, "pixel colours")                                          \
  X(Image, "image budget")                                                \
  X(NaN, "NaN pixels")                                                    \
  X(Probe, "@probe expectations")                                         \
  X(RasterPos, "raster position")                                         \
  X(LineResetToken, "feedback line tokens (LINE vs LINE_RESET)")

enum class FailurePart : unsigned {
#define FF_X(id, text) id,
  FF_FAILURE_PARTS(FF_X)
#undef FF_X
};
using PartSet = unsigned;  // bit (1 << FailurePart)
constexpr PartSet part_bit(FailurePart p) { return 1u << static_cast<unsigned>(p); }
// "vertex colours, coverage" for the parts in `s`, in list order.
std::string describe_parts(PartSet s);

struct Deviation {
  std::string rule, section, reason;
  int line = 0;           // where it is listed
  std::string predicate;  // FF_DEVIATION_PREDICATES name
  std::string file;       // which list it came from
  Deviation() = default;
  Deviation(std::string rule_, std::string section_, std::string reason_, int line_ = 0, std::string predicate_ = {},
            std::string file_ = {})
      : rule(std::move(rule_)),
        section(std::move(section_)),
        reason(std::move(reason_)),
        line(line_),
        predicate(std::move(predicate_)),
        file(std::move(file_)) {}
};

struct DeviationList {
  std::string file;  // where it was read from ("" when built in memory)
  std::vector<Deviation> rules;
  const Deviation* find(const std::string& ruleId) const;
};

class DeviationFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxDeviationFileBytes = 1 << 20;

// A missing file is an empty list (a backend with no known deviations); anything else that is not a
// regular file, or a file over the limit, is a DeviationFileError.
DeviationList load_deviations(const std::string& path);
// The same, from text already read; `path` only names the source in errors.
DeviationList parse_deviations(const std::string& text, const std::string& path);

// golden/deviations/<backend>.txt under `root` (the repository root).
std::string deviations_path(const std::string& root, const std::string& backend);

}  // namespace ff
