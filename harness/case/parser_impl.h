// The parser's inside, shared by its files (parser.cpp: the driver; commands.cpp: the command
// table and arguments; directives.cpp: the @ lines). Not for use outside harness/case.
#pragma once
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "harness/case/enum_names.h"
#include "harness/case/error.h"
#include "harness/case/lexer.h"
#include "harness/case/parser.h"

namespace ff::parse {

// An enum argument: what it is called in messages, and which enums fill it (ref/glenum.h kinds).
struct EnumClass {
  std::string_view what;
  gl::arg::Kinds kind;
};

class Parser;

// Reads one command's arguments left to right against a usage string such as
// "Light LIGHTi POSITION x y z w": usage word k names argument k, so a missing one is named.
class Args {
 public:
  Args(Parser& p, const Line& L) : p_(p), L_(L) {}
  void usage(std::string u) { usage_ = std::move(u); }
  const std::string& usage() const { return usage_; }
  bool more() const { return i_ < L_.tokens.size(); }
  const Token& command() const { return L_.tokens[0]; }
  const Token& last() const { return L_.tokens[i_ - 1]; }  // the token read most recently
  const Line& line() const { return L_; }
  const Token& raw() { return next(); }  // the next token, unparsed

  gl::Enum enum_arg(const EnumClass& cls);
  float number();
  float integer();
  std::vector<float> numbers(int n) {
    std::vector<float> v;
    for (int k = 0; k < n; ++k) v.push_back(number());
    return v;
  }
  void done();  // no trailing token

 private:
  [[noreturn]] void missing();
  const Token& next() {
    if (!more()) missing();
    return L_.tokens[i_++];
  }
  Parser& p_;
  const Line& L_;
  std::size_t i_ = 1;
  std::string usage_;
};

class Parser {
 public:
  Parser(Scene& s, bool robust, const ParseLimits& limits) : s_(s), robust_(robust), limits_(limits) {}

  [[noreturn]] void fail(int line, int col, std::string msg, std::string token, std::string hint) const {
    throw UserError({s_.file, line, col}, std::move(msg), std::move(token), std::move(hint));
  }
  [[noreturn]] void fail(int line, const Token& t, std::string msg, std::string hint) const {
    fail(line, t.col, std::move(msg), t.text, std::move(hint));
  }
  // An out-of-range value: an error unless the case is a @robustness case (GL then reports it).
  void require(bool ok, int line, const Token& t, std::string msg, std::string hint) const {
    if (!ok && !robust_) fail(line, t, std::move(msg), hint + " (allowed in an @robustness case)");
  }
  bool robust() const { return robust_; }
  // A GL integer argument (a count, index, size, list or buffer name) as long. One that a 32-bit
  // GLint/GLsizei/GLuint cannot hold, or NaN (@robustness admits both as numbers), cannot be passed to
  // GL at all: an error even under @robustness (converting it would be undefined behaviour).
  long gl_integer(int line, const Token& t, float f, const std::string& what) const {
    if (!(std::fabs(f) < 2147483648.0f))
      fail(line, t, what + " must be a 32-bit integer (|n| < 2^31)", "GL's counts, sizes and names are 32-bit");
    return static_cast<long>(f);
  }
  float parse_number(int line, int col, std::string_view text) const {
    return parse_binary32(s_.file, line, col, text, robust_);
  }

  void parse_line(const Line& L) {
    if (L.tokens.empty()) return;
    if (L.tokens[0].text.starts_with("@"))
      directive(L);
    else
      command(L);
  }
  void finish();

  // Vertex arrays (arrays.cpp): the @array blocks by name, each client array's pointer, and the
  // draws whose reads are checked against the blocks' final sizes when the file ends.
  struct Pointer {
    bool enabled = false;
    int size = 0, stride = 0;
    gl::Enum type = 0;
    std::string block;
    long offset = 0;
  };
  struct DrawCheck {
    int line = 0;
    Token at;
    Pointer arrays[4];
    long first = 0, count = 0;  // DrawArrays / ArrayElement: elements first..first+count-1
    std::string indexBlock;     // DrawElements: the indices' block, type and offset
    gl::Enum indexType = 0;
    long indexOffset = 0;
    long start = -1, end = -1;  // DrawRangeElements: every index must lie in [start, end]
  };
  std::map<std::string, std::shared_ptr<std::vector<std::uint8_t>>> arrays;
  Pointer pointers[4];  // VERTEX_ARRAY, NORMAL_ARRAY, COLOR_ARRAY, SECONDARY_COLOR_ARRAY
  std::vector<DrawCheck> drawChecks;
  void dir_array(const Line& L);
  void check_draws() const;

  // State the validation needs (GL's rules on Begin/End and the matrix stacks).
  std::optional<Token> openBegin;
  int beginLine = 0;
  gl::Enum matrixMode = gl::MODELVIEW;
  int modelviewDepth = 1, projectionDepth = 1;

  // Display lists and attribute stacks (lists.cpp). `stacks` mirrors the depths GL would have; a
  // COMPILE body leaves them as they were, and its stack-changing lines run again at each CallList.
  struct Stacks {
    std::vector<gl::Enum> attrib;  // per PushAttrib: the matrix mode it saved (TRANSFORM_BIT), else 0
    int clientAttribDepth = 0;
  } stacks;
  struct OpenList {
    long name = 0;  // 0: no list is being defined
    bool execute = false;
    int line = 0;
    Stacks saved;
    std::vector<Line> body;  // its PushMatrix, PopMatrix, MatrixMode, Push/PopAttrib and CallList lines
    gl::Enum savedMode = gl::MODELVIEW;
    int savedModelview = 1, savedProjection = 1;
  } list;
  std::map<long, std::vector<Line>> listBodies;
  bool deferred() const { return list.name != 0 && !list.execute; }  // compiled, not executed
  void run_list(long n, int depth);
  void reparse(const Line& L);  // commands.cpp: a kept line's checks and state changes once more

  // Buffer objects (buffers.cpp): the names bound to ARRAY_BUFFER and ELEMENT_ARRAY_BUFFER; a
  // buffer's data is the @array block "buffer:N" (a copy taken at BufferData).
  long boundBuffer[2] = {0, 0};
  struct ClientState {
    Pointer pointers[4];
    long boundBuffer[2] = {0, 0};
  };
  std::vector<ClientState> clientStack;  // PushClientAttrib's saved array state
  void save_client_state(ClientState& s) const;
  void restore_client_state(const ClientState& s);

 private:
  void command(const Line& L);  // commands.cpp
  void unknown_command(const Line& L) const;
  void directive(const Line& L);  // directives.cpp
  void dir_title(const Line& L);
  void dir_tags(const Line& L);
  void dir_size(const Line& L);
  void dir_expect(const Line& L);
  void dir_expect_image(const Line& L, std::size_t i);
  void dir_tolerance(const Line& L);
  void dir_requires(const Line& L);
  void dir_robustness(const Line& L);
  void dir_mesh(const Line& L);
  void dir_probe(const Line& L);
  int directive_int(const Line& L, const Token& t, const std::string& what) const;

  Scene& s_;
  bool robust_;
  ParseLimits limits_;
  bool sawExpect_ = false;
  int titleLine_ = 0, sizeLine_ = 0, robustLine_ = 0;
  std::set<std::string> tolNames_;
};

// The vertex-array commands' argument parsers (arrays.cpp), named in FF_COMMANDS.
// MASK: one bit or several joined by '|' (no spaces), each of the class `cls`; `example` shows a mask.
gl::Enum bit_mask(Parser& p, Args& a, const EnumClass& cls, const char* example);
void parse_client_state(Parser& p, Args& a, Call& c);
void parse_pointer(Parser& p, Args& a, Call& c);
void parse_array_element(Parser& p, Args& a, Call& c);
void parse_draw_arrays(Parser& p, Args& a, Call& c);
void parse_draw_elements(Parser& p, Args& a, Call& c);
// Display lists and attribute stacks (lists.cpp), buffer objects (buffers.cpp).
void parse_new_list(Parser& p, Args& a, Call& c);
void parse_end_list(Parser& p, Args& a, Call& c);
void parse_call_list(Parser& p, Args& a, Call& c);
void parse_push_attrib(Parser& p, Args& a, Call& c);
void parse_pop_attrib(Parser& p, Args& a, Call& c);
void parse_bind_buffer(Parser& p, Args& a, Call& c);
std::string buffer_block(long name);  // the @array key of buffer `name`'s data
void parse_buffer_data(Parser& p, Args& a, Call& c);

}  // namespace ff::parse
