// The case-file parser's driver: text -> lines -> commands and directives -> Scene. The format's
// one description is docs/case-format.md; lexer.cpp, commands.cpp and directives.cpp follow it.
#include "harness/case/parser.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/case/parser_impl.h"

namespace ff {

using namespace std::string_literals;

namespace parse {

void Parser::finish() {
  if (openBegin)
    fail(beginLine, *openBegin, "`Begin` without `End`: the file ends inside Begin/End",
         "add `End` after the last vertex of this primitive");
  if (list.name != 0)
    fail(list.line, 1, "`NewList " + std::to_string(list.name) + "` without `EndList`: the file ends inside the list",
         "NewList", "add `EndList` after the list's last command");
  check_draws();
  if (!sawExpect_) {
    if (robust_)
      s_.expect.noCrash = true;
    else
      s_.expect.vertices = s_.expect.coverage = s_.expect.color = true;
  }
}

namespace {

bool has_robustness_line(const std::vector<std::string_view>& lines, const std::string& file) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    try {
      const Line L = split_line(lines[i], static_cast<int>(i) + 1, file);
      if (!L.tokens.empty() && L.tokens[0].text == "@robustness") return true;
    } catch (const UserError&) {  // reported in order by the real pass
    }
  }
  return false;
}

}  // namespace
}  // namespace parse

Scene parse_case_text(const std::string& text, const std::string& file, const ParseLimits& limits) {
  Scene s;
  s.file = file;
  s.name = scene_name_for(file);
  s.text = text;
  s.expectFail = file.ends_with(".expect_fail.case");
  const std::vector<std::string_view> lines = physical_lines(text);
  parse::Parser p(s, parse::has_robustness_line(lines, file), limits);
  for (std::size_t i = 0; i < lines.size(); ++i) p.parse_line(split_line(lines[i], static_cast<int>(i) + 1, file));
  p.finish();
  return s;
}

Scene parse_case_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw UserError({path, 0, 0}, std::filesystem::exists(path, ec) ? "not a regular file" : "no such case file", {},
                    "give the path of a .case file, relative to where ffconform runs");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw UserError({path, 0, 0}, "cannot open case file: "s + std::strerror(errno), {},
                    "check the file's permissions");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UserError({path, 0, 0}, "cannot read case file", {}, "check the file's permissions");
  return parse_case_text(text.str(), path);
}

std::string scene_name_for(const std::string& path) {
  const std::filesystem::path p(path);
  std::vector<std::string> parts;
  for (const auto& c : p) parts.push_back(c.string());
  std::string name;
  std::size_t from = parts.size();
  for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    if (parts[i] == "cases") from = i + 1;
  if (from == parts.size()) from = parts.size() >= 2 ? parts.size() - 2 : 0;
  for (std::size_t i = from; i < parts.size(); ++i) {
    if (parts[i].empty() || parts[i] == "/") continue;
    name += (name.empty() ? "" : "/") + parts[i];
  }
  if (name.ends_with(".case")) name.resize(name.size() - 5);
  return name;
}

}  // namespace ff
