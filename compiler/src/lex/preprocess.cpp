// The preprocessor: pulls the tokens of a file and their leading trivia from the lexer one by
// one, keeps a stack of conditional-compilation states, splices {$I file} includes (lexed the
// same way, recursively, with a depth limit) and drops tokens and comments of inactive branches.
// Trivia stay attached to the token that follows them in the output, so comments still reach
// the AST. The source ends at the first active `end` `.` (the program's or unit's final
// `end.`, in the main file or in an include file), as in Turbo Pascal, whose compiler read no
// further: nothing after it is lexed, and open conditionals there are not errors.
#include "lex/preprocess.hpp"

#include "lex/lex.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

namespace roopc::lex {
namespace {

using diag::DiagId;

constexpr int kMaxIncludeDepth = 16;

std::string Upper(std::string_view s) {
  std::string out(s);
  for (char &c : out)
    if (c >= 'a' && c <= 'z')
      c = static_cast<char>(c - 'a' + 'A');
  return out;
}

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char &c : out)
    if (c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// The first word of a directive argument (a symbol name or file name).
std::string FirstWord(std::string_view arg) {
  std::size_t end = 0;
  while (end < arg.size() && static_cast<unsigned char>(arg[end]) > 32)
    ++end;
  return std::string(arg.substr(0, end));
}

bool IsSwitchLetter(std::string_view name) {
  return name.size() == 1 &&
         std::string_view("ABDEFGILNOPQRSTVXY").find(name[0]) != std::string_view::npos;
}

class Preprocessor {
public:
  Preprocessor(SourceManager &sources, diag::DiagnosticEngine &diags,
               const PreprocessOptions &options, TokenizedBuffer &out)
      : sources_(sources), diags_(diags), options_(options), out_(out) {
    for (const char *d : {"VER70", "MSDOS", "CPU86"})
      defines_.insert(d);
    for (const std::string &d : options.defines)
      defines_.insert(Upper(d));
    // Turbo Pascal 7's default switch states.
    for (char c : std::string_view("ABDEFGILNOPQRSTVXY"))
      switches_[c] = std::string_view("ADEILSVXY").find(c) != std::string_view::npos;
  }

  void Process(FileId file, int depth);
  void Finish();

private:
  bool Active() const { return conds_.empty() || conds_.back().active; }
  void HandleTrivia(const Trivia &t, int depth);
  void HandleSwitches(const Trivia &t);
  void Include(const Trivia &t, int depth);
  std::optional<FileId> FindInclude(const std::string &name, FileId from);
  void EmitToken(const TokenizedBuffer &in, const Token &tok);

  struct Cond {
    SourceLoc loc;
    std::string name; // IFDEF, IFNDEF, IFOPT
    bool parent_active;
    bool active;
    bool seen_else = false;
  };

  SourceManager &sources_;
  diag::DiagnosticEngine &diags_;
  const PreprocessOptions &options_;
  TokenizedBuffer &out_;
  std::set<std::string> defines_;
  std::map<char, bool> switches_;
  std::vector<Cond> conds_;
  std::vector<Trivia> pending_;
  std::vector<FileId> include_stack_;
  TokenKind last_emitted_ = TokenKind::EndOfFile;
  bool ended_ = false;  // the final `end.` was emitted
  SourceLoc end_loc_{}; // where the EndOfFile token goes
};

void Preprocessor::Process(FileId file, int depth) {
  TokenStream in(sources_, file, diags_, out_.memory());
  while (!ended_) {
    const Token &tok = in.Next();
    for (std::uint32_t i = tok.trivia_begin; i < tok.trivia_end && !ended_; ++i)
      HandleTrivia(in.buffer().trivia()[i], depth);
    if (ended_) // an include file held the final `end.`
      return;
    if (tok.kind == TokenKind::EndOfFile) {
      if (depth == 0)
        end_loc_ = tok.loc;
      return;
    }
    if (!Active())
      continue;
    EmitToken(in.buffer(), tok);
    if (tok.kind == TokenKind::Dot && last_emitted_ == TokenKind::KwEnd) {
      ended_ = true;
      end_loc_ = {tok.loc.file, tok.loc.offset + tok.length};
    }
    last_emitted_ = tok.kind;
  }
}

void Preprocessor::EmitToken(const TokenizedBuffer &in, const Token &tok) {
  Token copy = tok;
  switch (tok.kind) {
  case TokenKind::IntLiteral:
    copy.value = out_.AddInt(in.IntValue(tok));
    break;
  case TokenKind::RealLiteral:
    copy.value = out_.AddReal(in.RealValue(tok));
    break;
  case TokenKind::StringLiteral:
    copy.value = out_.AddString(in.StringValue(tok));
    break;
  default:
    break;
  }
  copy.trivia_begin = static_cast<std::uint32_t>(out_.trivia().size());
  for (Trivia &t : pending_)
    out_.AddTrivia(std::move(t));
  pending_.clear();
  copy.trivia_end = static_cast<std::uint32_t>(out_.trivia().size());
  out_.AddToken(copy);
}

void Preprocessor::Finish() {
  if (!ended_)
    for (const Cond &c : conds_)
      diags_.Report(c.loc, DiagId::unterminated_conditional, c.name);
  Token eof;
  eof.kind = TokenKind::EndOfFile;
  eof.loc = end_loc_;
  eof.space_before = true;
  eof.trivia_begin = static_cast<std::uint32_t>(out_.trivia().size());
  for (Trivia &t : pending_)
    out_.AddTrivia(std::move(t));
  pending_.clear();
  eof.trivia_end = static_cast<std::uint32_t>(out_.trivia().size());
  out_.AddToken(eof);
}

void Preprocessor::HandleTrivia(const Trivia &t, int depth) {
  if (t.kind != Trivia::Kind::Directive) {
    if (Active())
      pending_.push_back(t);
    return;
  }
  const std::string &name = t.directive_name;
  std::string word = FirstWord(t.directive_argument);
  if (name == "IFDEF" || name == "IFNDEF" || name == "IFOPT") {
    bool parent = Active();
    bool value = false;
    if (word.empty()) {
      diags_.Report(t.loc, DiagId::directive_missing_name, name);
    } else if (name == "IFOPT") {
      char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
      bool want_on = word.size() > 1 && word[1] == '+';
      auto it = switches_.find(letter);
      value = it != switches_.end() && it->second == want_on;
    } else {
      value = defines_.count(Upper(word)) != 0;
      if (name == "IFNDEF")
        value = !value;
    }
    conds_.push_back({t.loc, name, parent, parent && value});
    return;
  }
  if (name == "ELSE") {
    if (conds_.empty() || conds_.back().seen_else) {
      diags_.Report(t.loc, DiagId::else_without_if);
      return;
    }
    Cond &c = conds_.back();
    c.seen_else = true;
    c.active = c.parent_active && !c.active;
    return;
  }
  if (name == "ENDIF") {
    if (conds_.empty())
      diags_.Report(t.loc, DiagId::endif_without_if);
    else
      conds_.pop_back();
    return;
  }
  if (!Active())
    return;
  pending_.push_back(t); // every active directive reaches the parser
  if (name == "DEFINE" || name == "UNDEF") {
    if (word.empty())
      diags_.Report(t.loc, DiagId::directive_missing_name, name);
    else if (name == "DEFINE")
      defines_.insert(Upper(word));
    else
      defines_.erase(Upper(word));
  } else if (name == "I" && !t.directive_argument.empty() && t.directive_argument[0] != '+' &&
             t.directive_argument[0] != '-') {
    Include(t, depth);
  } else if (IsSwitchLetter(name) || name == "M" || name == "L" || name == "C") {
    HandleSwitches(t);
  } else {
    diags_.Report(t.loc, DiagId::unknown_directive, name);
  }
}

// {$R+} or {$R+,Q-,I-}: record the switch states for {$IFOPT}.
void Preprocessor::HandleSwitches(const Trivia &t) {
  std::string all = t.directive_name + t.directive_argument;
  std::size_t i = 0;
  while (i + 1 < all.size()) {
    char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(all[i])));
    char sign = all[i + 1];
    if ((sign == '+' || sign == '-') && switches_.count(letter))
      switches_[letter] = sign == '+';
    std::size_t comma = all.find(',', i);
    if (comma == std::string::npos)
      break;
    i = comma + 1;
    while (i < all.size() && all[i] == ' ')
      ++i;
  }
}

std::optional<FileId> Preprocessor::FindInclude(const std::string &name, FileId from) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  dirs.push_back(fs::path(sources_.Name(from)).parent_path());
  for (const std::string &d : options_.include_dirs)
    dirs.emplace_back(d);
  std::vector<std::string> names = {name, Lower(name), Upper(name)};
  if (fs::path(name).extension().empty())
    for (std::string n : {name + ".pas", Lower(name) + ".pas", Upper(name) + ".PAS"})
      names.push_back(n);
  // DOS kept 8 characters of a name and 3 of its extension: {$I LONGNAME1.INC} opened
  // LONGNAME.INC
  const fs::path given(name);
  const std::string stem = given.stem().string(), ext = given.extension().string();
  if (stem.size() > 8 || ext.size() > 4) {
    const std::string dos = (given.parent_path() / (stem.substr(0, 8) + ext.substr(0, 4))).string();
    for (const std::string &n : {dos, Lower(dos), Upper(dos)})
      names.push_back(n);
  }
  for (const fs::path &dir : dirs) {
    for (const std::string &n : names) {
      fs::path candidate = dir.empty() ? fs::path(n) : dir / n;
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec))
        continue;
      std::string path = candidate.lexically_normal().string();
      if (auto existing = sources_.FindByName(path))
        return existing;
      return sources_.AddFile(path);
    }
  }
  return std::nullopt;
}

void Preprocessor::Include(const Trivia &t, int depth) {
  std::string name = FirstWord(t.directive_argument);
  std::replace(name.begin(), name.end(), '\\', '/'); // DOS paths: {$I ..\common\defs.inc}
  if (depth + 1 > kMaxIncludeDepth) {
    diags_.Report(t.loc, DiagId::include_too_deep, kMaxIncludeDepth);
    return;
  }
  std::optional<FileId> file = FindInclude(name, t.loc.file);
  if (!file) {
    diags_.Report(t.loc, DiagId::include_not_found, name);
    return;
  }
  if (std::find(include_stack_.begin(), include_stack_.end(), *file) != include_stack_.end() ||
      *file == t.loc.file) {
    diags_.Report(t.loc, DiagId::include_too_deep, kMaxIncludeDepth);
    return;
  }
  include_stack_.push_back(t.loc.file);
  Process(*file, depth + 1);
  include_stack_.pop_back();
}

} // namespace

TokenizedBuffer Preprocess(FileId file, SourceManager &sources, diag::DiagnosticEngine &diags,
                           const PreprocessOptions &options, std::pmr::memory_resource *memory) {
  TokenizedBuffer out(sources, memory);
  // Pascal averages well over 4 bytes of source per token (spaces and comments included);
  // includes may add more, usually none
  out.ReserveTokens(sources.Text(file).size() / 4 + 16);
  Preprocessor pp(sources, diags, options, out);
  pp.Process(file, 0);
  pp.Finish();
  return out;
}

} // namespace roopc::lex
