#include "tools/cli_args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "harness/base/suggest.h"
#include "harness/run/exit_status.h"

namespace ff::cli {
namespace {

bool parse_long(const std::string& s, long& out) {
  if (s.empty() || s.size() > 18) return false;
  size_t i = s[0] == '-' ? 1 : 0;
  if (i == s.size()) return false;
  for (size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return false;
  errno = 0;
  out = std::strtol(s.c_str(), nullptr, 10);
  return errno == 0;
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> out;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& l : o->get_lnames()) out.push_back("--" + l);
    for (const std::string& s : o->get_snames()) out.push_back("-" + s);
  }
  return out;
}

// The innermost subcommand the user named.
const CLI::App& current_app(const CLI::App& root) {
  const CLI::App* a = &root;
  for (;;) {
    auto subs = a->get_subcommands();
    if (subs.empty()) return *a;
    a = subs.front();
  }
}

}  // namespace

CLI::Validator whole_number(const std::string& what, long lo, long hi) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        long n = 0;
        if (!parse_long(v, n) || n < lo || n > hi)
          return "'" + v + "' is not a whole number of " + what + " from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + " (e.g. " + std::to_string(std::max(lo, std::min(hi, 2L))) + ")";
        return "";
      },
      "INT", "whole_number");
}

CLI::Validator seconds(double hi) {
  return CLI::Validator(
      [=](std::string& v) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double d = std::strtod(v.c_str(), &end);
        if (v.empty() || end != v.c_str() + v.size() || errno != 0 || !std::isfinite(d) || !(d > 0) || d > hi)
          return "'" + v + "' is not a number of seconds in (0, " + std::to_string(static_cast<long>(hi)) +
                 "] (e.g. 60)";
        return "";
      },
      "SECONDS", "seconds");
}

CLI::Validator backend_name() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        try {
          parse_any_backend(v);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      },
      "BACKEND", "backend");
}

CLI::Validator tier_name_check() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        try {
          parse_tier(v);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      },
      "TIER", "tier");
}

CLI::Validator existing_path() {
  return CLI::Validator(
      [](std::string& v) -> std::string {
        std::error_code ec;
        if (!std::filesystem::exists(v, ec)) return "no such case file or folder: " + v;
        return "";
      },
      "PATH", "existing_path");
}

void parse_shard(const std::string& text, const std::string& origin, int& index, int& count) {
  const size_t slash = text.find('/');
  long i = -1, n = -1;
  if (slash == std::string::npos || !parse_long(text.substr(0, slash), i) || !parse_long(text.substr(slash + 1), n) ||
      n < 1 || n > 1000000 || i < 0 || i >= n)
    throw CLI::ValidationError(origin, "'" + text + "' is not a shard I/N with 0 <= I < N <= 1000000 (e.g. 0/2)");
  index = static_cast<int>(i);
  count = static_cast<int>(n);
}

std::string explain(const CLI::App& root, const CLI::ParseError& e) {
  std::string msg = e.what();
  const CLI::App& app = current_app(root);
  if (const auto* x = dynamic_cast<const CLI::ExtrasError*>(&e)) {
    (void)x;
    for (const std::string& arg : app.remaining()) {
      if (arg.rfind("-", 0) == 0) {
        const std::string key = arg.substr(0, arg.find('='));
        const std::string hint = did_you_mean(key, option_names(app));
        msg += "\n  unknown option " + key + (hint.empty() ? "" : "; " + hint.substr(0, hint.size() - 1));
      } else if (&app == &root) {
        std::vector<std::string> subs;
        for (const CLI::App* s : root.get_subcommands({})) subs.push_back(s->get_name());
        const std::string hint = did_you_mean(arg, subs);
        msg += "\n  unknown command " + arg + (hint.empty() ? "" : "; " + hint.substr(0, hint.size() - 1)) +
               " (commands: " + join_names(subs) + ")";
      }
    }
  }
  return msg;
}

int parse_or_exit(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const CLI::App& where = current_app(app);
    if (&where == &app && argc >= 2 && argv[1][0] != '-') {
      std::vector<std::string> subs;
      for (const CLI::App* s : app.get_subcommands({})) subs.push_back(s->get_name());
      std::fprintf(stderr, "ffconform: unknown command '%s'; %scommands: %s\nrun 'ffconform --help' for usage\n",
                   argv[1], did_you_mean(argv[1], subs).c_str(), join_names(subs).c_str());
      return exit_code(ExitStatus::Usage);
    }
    std::fprintf(stderr, "ffconform%s: %s\nrun 'ffconform%s --help' for usage\n",
                 &where == &app ? "" : (" " + where.get_name()).c_str(), explain(app, e).c_str(),
                 &where == &app ? "" : (" " + where.get_name()).c_str());
    return exit_code(ExitStatus::Usage);
  }
  return -1;
}

}  // namespace ff::cli
