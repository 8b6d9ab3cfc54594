// Implementation of the translation step: SourceManager -> parse -> sema -> emit -> files.
#include "driver/translate.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "driver/build.hpp"
#include "emit/emit.hpp"
#include "parse/parse.hpp"
#include "sema/check.hpp"
#include "source/source_manager.hpp"

namespace roopc::driver {

namespace fs = std::filesystem;

std::string DisplayPath(const std::string &path) {
  fs::path p(path);
  if (!p.is_absolute())
    return p.lexically_normal().generic_string();
  std::error_code ec;
  fs::path rel = fs::relative(p, fs::current_path(ec), ec);
  if (ec || rel.empty())
    return p.filename().generic_string();
  return rel.generic_string();
}

namespace {

bool WriteFile(const fs::path &path, const std::string &text, std::ostream &err) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    err << "roopc: error: cannot write '" << path.string() << "'\n";
    return false;
  }
  return true;
}

std::string EscapeDep(const std::string &path) {
  std::string s;
  for (char c : path) {
    if (c == ' ' || c == '#')
      s += '\\';
    if (c == '$')
      s += '$';
    s += c;
  }
  return s;
}

} // namespace

namespace {

// A user unit read for the program: its tree and checked tables stay alive until emission.
struct LoadedUnit {
  std::string name; // as declared
  std::string path;
  bool builtin = false; // found in the built-in unit directory
  std::unique_ptr<ast::Module> module;
  sema::CheckedProgram checked;
};

// The names generated code gives the files read (#line, the header comment), so the C++ of
// the same sources is byte-identical wherever the tree sits (ccache, distcc): a file of the
// built-in unit folder by its path inside that folder (`roopl.pas`, `roopl_interface.inc`),
// so the C++ does not depend on where the toolchain is installed; any other file by its path
// relative to the working folder (DisplayPath), never absolute.
void AssignDisplayNames(SourceManager &sources, const fs::path &builtinDir) {
  std::error_code ec;
  const fs::path builtin =
      builtinDir.empty() ? fs::path() : fs::weakly_canonical(fs::absolute(builtinDir, ec), ec);
  for (FileId f = 0; f < sources.FileCount(); ++f) {
    const std::string &name = sources.Name(f);
    if (!builtin.empty()) {
      const fs::path file = fs::weakly_canonical(fs::absolute(name, ec), ec);
      const fs::path inside = file.lexically_relative(builtin);
      if (!inside.empty() && *inside.begin() != "..") {
        sources.SetDisplayName(f, inside.generic_string());
        continue;
      }
    }
    sources.SetDisplayName(f, DisplayPath(name));
  }
}

// The file name #line gives a unit (AssignDisplayNames).
std::string UnitDisplayPath(const SourceManager &sources, const LoadedUnit &u) {
  return sources.DisplayName(u.module->file);
}

// `system` is always there: using it is a mistake sema reports.
bool IsSystemUnit(const std::string &lower) { return lower == "system"; }

// The built-in units whose C++ the runtime library already has: their Pascal source (in the
// built-in unit directory) only tells sema what they declare; the translation includes this
// header instead of translating them (docs/codegen.md, "Units").
std::string RuntimeHeaderOf(const std::string &lower) {
  if (lower == "crt" || lower == "dos" || lower == "strings" || lower == "windos" ||
      lower == "graph")
    return "roopl/units/" + lower + ".hpp";
  return {};
}

std::string LowerCase(std::string s) {
  for (char &c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Finds NAME.pas (in any letter case) in the folders, in order; a name longer than DOS's
// eight characters is also looked for by its first eight, as TP looked for its file
// (`uses LitClavier` reads LITCLAVI.PAS).
std::string FindUnitFile(const std::string &name, const std::string &inFile,
                         const std::vector<fs::path> &dirs) {
  std::error_code ec;
  const std::string wanted = LowerCase(name) + ".pas";
  // DOS file names have 8 characters: TP looked for unit U_Code_Clavier in U_CODE_C.PAS
  const std::string dos = LowerCase(name.substr(0, 8)) + ".pas";
  for (const fs::path &dir : dirs) {
    if (!inFile.empty() && fs::exists(dir / inFile, ec))
      return (dir / inFile).string();
    if (fs::exists(dir / (name + ".pas"), ec))
      return (dir / (name + ".pas")).string();
    std::string truncated;
    for (const auto &entry : fs::directory_iterator(dir.empty() ? fs::path(".") : dir, ec)) {
      const std::string file = LowerCase(entry.path().filename().string());
      if (file == wanted)
        return (dir / entry.path().filename()).string();
      if (file == dos && truncated.empty())
        truncated = (dir / entry.path().filename()).string();
    }
    if (!truncated.empty())
      return truncated;
  }
  return {};
}

class UnitLoader {
public:
  UnitLoader(SourceManager &sources, diag::DiagnosticEngine &diags,
             const parse::ParseOptions &popts, std::vector<fs::path> dirs, fs::path builtinDir,
             sema::DataLayout layout)
      : sources_(sources), diags_(diags), popts_(popts), dirs_(std::move(dirs)),
        builtinDir_(std::move(builtinDir)), layout_(layout) {}

  // Loads (parses and checks) every user unit `m` uses, dependencies first.
  void loadUsedBy(const ast::Module &m, const fs::path &dir) {
    for (const ast::UsedUnit &u : m.uses)
      load(u, dir, false);
    for (const ast::UsedUnit &u : m.implementation_uses)
      load(u, dir, true);
  }

  std::vector<std::unique_ptr<LoadedUnit>> units;

  // The checked units, and the interfaces of units still being loaded that an implementation
  // section uses back (TP's circular unit references through `implementation uses`).
  std::vector<const sema::CheckedProgram *> checked() const {
    std::vector<const sema::CheckedProgram *> r;
    for (const auto &i : interfaces_)
      if (i->pending)
        r.push_back(&i->checked);
    for (const auto &u : units)
      r.push_back(&u->checked);
    return r;
  }

private:
  void load(const ast::UsedUnit &u, const fs::path &dir, bool fromImplementation) {
    const std::string lower = LowerCase(u.name.name);
    if (IsSystemUnit(lower))
      return;
    for (const auto &l : units)
      if (LowerCase(l->name) == lower)
        return;
    for (std::size_t i = 0; i < inProgress_.size(); ++i)
      if (inProgress_[i] == lower) {
        // a cycle through interfaces only is an error; one through an implementation's
        // uses (this one, or the one the unit in progress is loading) is what TP allows
        if (!fromImplementation && !inProgressImpl_[i]) {
          diags_.Report(u.name.loc, diag::DiagId::unit_cycle, u.name.name);
          return;
        }
        // A unit whose implementation uses one still being loaded: that unit's interface
        // is enough (its interface uses are loaded already). Its errors are reported when
        // it is checked whole.
        for (const auto &iface : interfaces_)
          if (iface->pending && iface->name == lower)
            return;
        auto iface = std::make_unique<PendingInterface>();
        iface->name = lower;
        diag::DiagnosticEngine scratch;
        sema::CheckOptions copts;
        copts.units = checked();
        copts.interfaceOnly = true;
        copts.layout = layout_;
        iface->checked = sema::Check(*inProgressModules_[i], sources_, scratch, copts);
        interfaces_.push_back(std::move(iface));
        return;
      }
    std::vector<fs::path> dirs = {dir};
    dirs.insert(dirs.end(), dirs_.begin(), dirs_.end());
    std::string path = FindUnitFile(u.name.name, u.in_file, dirs);
    bool builtin = false;
    if (path.empty() && !builtinDir_.empty()) {
      path = FindUnitFile(u.name.name, {}, {builtinDir_});
      builtin = !path.empty();
    }
    // a built-in unit using another (Printer uses Dos) finds it beside itself: still built in
    std::error_code ec;
    if (!builtin && !path.empty() && !builtinDir_.empty() &&
        fs::equivalent(fs::path(path).parent_path(), builtinDir_, ec))
      builtin = true;
    if (path.empty())
      return; // sema reports the unit as not found
    auto file = sources_.AddFile(path);
    if (!file)
      return;
    auto unit = std::make_unique<LoadedUnit>();
    unit->path = path;
    unit->builtin = builtin;
    unit->module = parse::ParseFile(sources_, *file, diags_, popts_);
    if (unit->module && unit->module->module_kind != ast::ModuleKind::Unit && !builtin &&
        !builtinDir_.empty()) {
      // a program of the unit's name beside the user's (a test folder's objects.pas): TP
      // looks for the unit (its .TPU), so the built-in unit of that name still serves
      if (std::string b = FindUnitFile(u.name.name, {}, {builtinDir_}); !b.empty())
        if (auto bf = sources_.AddFile(b)) {
          unit->path = path = b;
          unit->builtin = builtin = true;
          unit->module = parse::ParseFile(sources_, *bf, diags_, popts_);
        }
    }
    if (!unit->module || unit->module->module_kind != ast::ModuleKind::Unit)
      return;
    unit->name = unit->module->name.name;
    inProgress_.push_back(lower);
    inProgressModules_.push_back(unit->module.get());
    inProgressImpl_.push_back(false);
    const fs::path unitDir = fs::path(path).parent_path();
    for (const ast::UsedUnit &used : unit->module->uses)
      load(used, unitDir, false);
    inProgressImpl_.back() = true;
    for (const ast::UsedUnit &used : unit->module->implementation_uses)
      load(used, unitDir, true);
    inProgress_.pop_back();
    inProgressModules_.pop_back();
    inProgressImpl_.pop_back();
    sema::CheckOptions copts;
    copts.units = checked();
    copts.layout = layout_; // a program's units share its layout
    unit->checked = sema::Check(*unit->module, sources_, diags_, copts);
    if (builtin)
      unit->checked.runtimeHeader = RuntimeHeaderOf(LowerCase(unit->name));
    unit->checked.builtinUnit = builtin;
    for (const auto &iface : interfaces_)
      if (iface->name == lower)
        iface->pending = false; // the whole unit takes over
    units.push_back(std::move(unit));
  }

  SourceManager &sources_;
  diag::DiagnosticEngine &diags_;
  const parse::ParseOptions &popts_;
  std::vector<fs::path> dirs_;
  fs::path builtinDir_; // the built-in units (crt, dos, graph, printer, roopl), searched last
  sema::DataLayout layout_;
  std::vector<std::string> inProgress_;
  std::vector<const ast::Module *> inProgressModules_;
  std::vector<bool> inProgressImpl_; // its interface's uses are all loaded
  struct PendingInterface {
    std::string name; // lower case
    sema::CheckedProgram checked;
    bool pending = true;
  };
  std::vector<std::unique_ptr<PendingInterface>> interfaces_;
};

} // namespace

TranslateResult Translate(const TranslateOptions &options, std::ostream &err) {
  TranslateResult result;
  SourceManager sources;
  std::string why;
  auto file = sources.AddFile(options.input, &why);
  if (!file) {
    err << "roopc: error: cannot open file '" << options.input << "': " << why << "\n";
    result.status = 2;
    return result;
  }
  diag::DiagnosticEngine diags;
  parse::ParseOptions popts;
  popts.preprocess.include_dirs = options.includeDirs;
  popts.preprocess.defines = options.defines; // every unit is parsed with these options too
  std::unique_ptr<ast::Module> module = parse::ParseFile(sources, *file, diags, popts);
  // Sema runs on a tree with syntax errors too (ErrorExpr/ErrorType stand in), so one run
  // reports the semantic errors beside the syntax ones.
  std::vector<fs::path> includeDirs;
  for (const std::string &d : options.includeDirs)
    includeDirs.emplace_back(d);
  result.nativeLayout = options.nativeLayout || (module && WantsNativeLayout(*module));
  const sema::DataLayout layout =
      result.nativeLayout ? sema::DataLayout::Native : sema::DataLayout::Turbo;
  const fs::path builtinDir = FindRuntime().unitsDir;
  UnitLoader loader(sources, diags, popts, includeDirs, builtinDir, layout);
  sema::CheckedProgram checked;
  if (module) {
    loader.loadUsedBy(*module, fs::path(options.input).parent_path());
    sema::CheckOptions copts;
    copts.units = loader.checked();
    copts.layout = layout;
    checked = sema::Check(*module, sources, diags, copts);
  }
  diag::RenderAll(diags, sources, options.format, err);
  if (diags.HasErrors() || !module) {
    result.status = 1;
    return result;
  }

  const fs::path input(options.input);
  const fs::path outDir = options.outDir.empty() ? input.parent_path() : fs::path(options.outDir);
  std::error_code ec;
  if (!outDir.empty())
    fs::create_directories(outDir, ec);
  const std::string stem = input.stem().string();
  const fs::path cppPath = outDir / (stem + ".cpp");
  const fs::path unitsPath = outDir / (stem + ".units.cpp");

  AssignDisplayNames(sources, builtinDir);
  // which record, array and object types keep TP's bytes, decided for the modules together
  std::vector<sema::ObservedTypes::Module> modules;
  for (const auto &u : loader.units)
    modules.push_back({&u->checked, u->builtin});
  modules.push_back({&checked, false});
  const bool unitAlone = module->module_kind == ast::ModuleKind::Unit;
  const sema::ObservedTypes observed = sema::ObservedTypes::Find(modules, unitAlone);

  emit::EmitOptions eopts;
  eopts.lineDirectives = options.lineDirectives;
  eopts.sourceName = sources.DisplayName(*file);
  eopts.observed = &observed;
  if (module->module_kind == ast::ModuleKind::Unit) {
    // a unit on its own: FILE.hpp (interface) and FILE.cpp, and the units it uses
    for (const auto &u : loader.units) {
      if (!u->checked.runtimeHeader.empty())
        continue;
      emit::EmitOptions uopts;
      uopts.lineDirectives = options.lineDirectives;
      uopts.sourceName = UnitDisplayPath(sources, *u);
      uopts.observed = &observed;
      const emit::EmittedUnit ue = emit::EmitUnit(u->checked, sources, uopts);
      const std::string base = LowerCase(u->name);
      if (!WriteFile(outDir / (base + ".hpp"), ue.hpp, err) ||
          !WriteFile(outDir / (base + ".cpp"), ue.cpp, err)) {
        result.status = 2;
        return result;
      }
    }
    eopts.ownHeader = stem + ".hpp"; // FILE.cpp includes FILE.hpp even when the unit is named otherwise
    const emit::EmittedUnit e = emit::EmitUnit(checked, sources, eopts);
    if (!WriteFile(outDir / (stem + ".hpp"), e.hpp, err) || !WriteFile(cppPath, e.cpp, err)) {
      result.status = 2;
      return result;
    }
    result.isUnit = true;
    result.cppPath = cppPath.string();
    result.cppText = e.hpp + e.cpp;
    return result;
  }
  for (const auto &u : loader.units) {
    if (u->checked.runtimeHeader.empty())
      eopts.unitInitOrder.push_back(u->name);
    else
      eopts.runtimeHeaders.push_back(u->checked.runtimeHeader);
  }
  std::string programText = emit::EmitProgram(checked, sources, eopts);
  std::string unitTexts; // the units' C++, for the run cache's key
  std::string units = "// " + stem + ": the user units this program uses, compiled with it.\n";
  for (const auto &u : loader.units) {
    if (!u->checked.runtimeHeader.empty())
      continue;
    emit::EmitOptions uopts;
    uopts.lineDirectives = options.lineDirectives;
    uopts.sourceName = UnitDisplayPath(sources, *u);
    uopts.observed = &observed;
    const emit::EmittedUnit e = emit::EmitUnit(u->checked, sources, uopts);
    const std::string base = LowerCase(u->name);
    if (!WriteFile(outDir / (base + ".hpp"), e.hpp, err) ||
        !WriteFile(outDir / (base + ".cpp"), e.cpp, err)) {
      result.status = 2;
      return result;
    }
    units += "#include \"" + base + ".cpp\"\n";
    unitTexts += e.hpp;
    unitTexts += e.cpp;
  }
  if (!WriteFile(cppPath, programText, err) ||
      !WriteFile(unitsPath, units, err)) {
    result.status = 2;
    return result;
  }
  // The run cache's key covers the program and its units (moved, not copied: megabytes for a
  // large program).
  result.cppText = std::move(programText);
  result.cppText += unitTexts;
  result.cppPath = cppPath.string();
  result.unitsPath = unitsPath.string();

  if (!options.depfile.empty()) {
    std::string dep = EscapeDep(fs::absolute(cppPath, ec).lexically_normal().string()) + ":";
    for (FileId f = 0; f < sources.FileCount(); ++f)
      dep += " " + EscapeDep(fs::absolute(sources.Name(f), ec).lexically_normal().string());
    dep += "\n";
    if (!WriteFile(options.depfile, dep, err)) {
      result.status = 2;
      return result;
    }
  }
  struct Trees {
    std::unique_ptr<ast::Module> module;
    sema::CheckedProgram checked;
    std::vector<std::unique_ptr<LoadedUnit>> units;
  };
  result.trees = std::make_shared<Trees>(Trees{std::move(module), std::move(checked),
                                               std::move(loader.units)});
  return result;
}

} // namespace roopc::driver
