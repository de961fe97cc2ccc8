#include "harness/run/sensitivity_table.h"

#include <cstdio>

#include "harness/judge/sensitivity.h"

namespace ff {
namespace {

const LayerResult& layer_of(const CaseResult& c, ref::Mutant m) {
  const std::string l = sensitivity_layer(m);
  return l == "color" ? c.cmp.color : l == "coverage" ? c.cmp.coverage : c.cmp.vertices;
}

// The bound the mutant's perturbation is judged against, and its size.
std::pair<double, double> bound_and_amount(const CaseResult& c, ref::Mutant m) {
  switch (m) {
    case ref::Mutant::SenseVertexColor: return {c.bounds.color, kSenseColor};
    case ref::Mutant::SenseWindowXY: return {c.bounds.position, kSenseWindowXY};
    case ref::Mutant::SenseWindowZ: return {c.bounds.depth, kSenseWindowZ};
    case ref::Mutant::SensePixelColor: return {c.bounds.pixelColor, kSenseColor};
    default: return {0, 0};
  }
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Why case `c` did not see mutant `m`, or "" when nothing explains it. A perturbation at or below the
// case's bound is invisible by construction (the bound's derivation, or its @tolerance, says why the
// bound is that large); a removed NEAR pixel may be stood in for by a neighbour (§3.4.1 rule 1).
std::string blind_reason(const CaseResult& c, ref::Mutant m) {
  if (m == ref::Mutant::SensePixelRemoved) {
    auto it = c.info.find("sensitivity");
    const bool removedNear = it != c.info.end() && it->second.rfind("NEAR", 0) == 0;
    return removedNear ? "the removed pixel is a line's NEAR pixel and a written neighbour may stand in for it "
                         "(§3.4.1 rule 1)"
                       : "";
  }
  const bool colourMutant = m == ref::Mutant::SenseVertexColor || m == ref::Mutant::SensePixelColor;
  if (colourMutant && !c.bounds.colorTieDraws.empty())
    return "the colour is a tie under §2.1.1's precision, not compared: " + c.bounds.derivation;
  auto [bound, amount] = bound_and_amount(c, m);
  // The float reference the mutant starts from is itself off the oracle by up to its tier bound, so a
  // perturbation within a few float ulps of the bound may land on either side.
  if (bound + 1e-6 < amount) return "";
  return "bound " + num(bound) + " ≥ " + num(amount) + ": " + c.bounds.derivation;
}

}  // namespace

SensitivityTables sensitivity_tables(const std::vector<std::string>& eligible, const CaseContext& ctx) {
  SensitivityTables t;
  std::string kills =
      "| sensitivity mutant | layer | cases that compare it | killed | blind |\n|---|---|---|---|---|\n";
  std::string blind;
  for (ref::Mutant m : ref::kSensitivityMutants) {
    const std::string name(ref::mutant_name(m));
    size_t applicable = 0, killed = 0, blindCount = 0;
    for (const std::string& f : eligible) {
      CaseResult c = run_one(f, Backend{MutantBackend{m}}, ctx);
      auto it = c.info.find("sensitivity");
      if (it == c.info.end() || it->second.empty() || !layer_of(c, m).ran) continue;  // nothing it compares
      ++applicable;
      // Seen: beyond the tight bound, whether or not within §2.1.1's loose one (QUALITY-WARNING).
      if (c.verdict == Verdict::Fail || c.verdict == Verdict::QualityWarning) {
        ++killed;
        continue;
      }
      ++blindCount;
      std::string why = blind_reason(c, m);
      if (why.empty()) {
        why = "**UNEXPLAINED**: the bound is below the perturbation, yet the case passed (" + it->second + ")";
        ++t.unexplained;
      }
      blind += "| `" + name + "` | `" + c.caseName + "` | " + why + " |\n";
    }
    kills += "| `" + name + "` | " + sensitivity_layer(m) + " | " + std::to_string(applicable) + " | " +
             std::to_string(killed) + " | " + std::to_string(blindCount) + " |\n";
    std::fprintf(stderr, "%-26s killed by %zu of %zu case(s) that compare it\n", name.c_str(), killed, applicable);
  }
  t.markdown = kills +
               "\nBlind cases (a case that compares the quantity but passes the perturbed output), each with "
               "its reason:\n\n" +
               (blind.empty() ? std::string("none\n") : "| mutant | case | why |\n|---|---|---|\n" + blind);
  return t;
}

}  // namespace ff
