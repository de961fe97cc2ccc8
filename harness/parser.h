// The scene case format (docs/case-format.md is its one description): text -> Scene.
// Every mistake is a UserError naming file:line:column, the offending token and a hint.
#pragma once
#include <string>

#include "harness/error.h"
#include "harness/scene.h"

namespace ff {

// Parses a case's text; `file` names it in errors and decides Scene::name and expectFail.
Scene parse_case_text(const std::string& text, const std::string& file);

// Reads and parses a case file; an unreadable file is a UserError too (line 0).
Scene parse_case_file(const std::string& path);

// "lighting/spot_edge" for ".../cases/lighting/spot_edge.case": the path after its last `cases/`
// component, without ".case". Outside a cases/ folder: parent folder name + "/" + stem, or the stem.
std::string scene_name_for(const std::string& path);

}  // namespace ff
