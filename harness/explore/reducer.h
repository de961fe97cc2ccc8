// Delta debugging on case-file text (Zeller and Hildebrandt, "Simplifying and isolating
// failure-inducing input", 2002), with case-aware steps: drop whole Begin/End blocks, then chunks
// of lines down to single lines (ddmin), then simplify each number toward 0, 1, -1, small integers
// and short decimals, then shrink @size. A candidate is kept only if it parses (`valid`) and stays
// `interesting` (for explore: the same signature). Every kept step makes the case strictly smaller
// (fewer lines, a simpler number, a smaller target), so the reduction ends; a test budget bounds it too.
#pragma once
#include <functional>
#include <string>

namespace ff::explore {

using TextPredicate = std::function<bool(const std::string& caseText)>;

struct ReduceOptions {
  int maxTests = 400;       // calls of `interesting` at most (valid() is not counted)
  double maxSeconds = 1e9;  // wall-clock budget
};

struct ReduceStats {
  int tests = 0, kept = 0;
  int callsBefore = 0, callsAfter = 0;
  bool budgetHit = false;
};

// `text` itself must be interesting (not checked: the caller has just seen it). Comments and the
// @title/@tags lines are dropped first; the result ends in a newline.
std::string reduce_case(const std::string& text, const TextPredicate& valid, const TextPredicate& interesting,
                        const ReduceOptions& opt = {}, ReduceStats* stats = nullptr);

// GL calls in a case (lines that are neither blank, comments nor @ directives).
int count_calls(const std::string& text);

// The simpler numbers to try in place of `token`, simplest first; empty when it is not a number or
// nothing simpler exists. Simpler: 0, then 1, -1, then fewer characters.
std::vector<std::string> simpler_numbers(const std::string& token);

}  // namespace ff::explore
