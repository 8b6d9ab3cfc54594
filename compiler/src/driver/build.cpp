// Implementation of roopc build / roopc run: locating the runtime, invoking the C++ compiler
// with posix_spawn (no shell), the content-addressed run cache.
#include "driver/build.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

extern char **environ;

namespace roopc::driver {

namespace fs = std::filesystem;

namespace {

fs::path SelfPath() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p;
}

int Spawn(const std::vector<std::string> &argv) {
  std::vector<char *> args;
  for (const std::string &a : argv)
    args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0)
    return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0)
    return -1;
  if (WIFEXITED(status))
    return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string Compiler() {
  const char *cxx = std::getenv("CXX");
  return cxx && *cxx ? cxx : "c++";
}

std::vector<std::string> CompileCommand(const BuildOptions &o, const RuntimePaths &rt,
                                        const std::string &cpp, const std::string &units,
                                        const std::string &exe) {
  // -fno-optimize-sibling-calls: TP makes every call, so unbounded recursion ends in error 202
  // (pas::StackCheck) instead of becoming a loop that never ends
  std::vector<std::string> cmd = {Compiler(), "-std=c++20", "-fwrapv", "-fno-strict-aliasing",
                                  "-fno-optimize-sibling-calls"};
  if (o.debug) {
    cmd.push_back("-g");
    cmd.push_back("-O0");
  } else {
    cmd.push_back("-O2");
    // line tables only: a fault's run-time error (202, 216) names its Pascal line (the
    // runtime reads them with libbacktrace); they cost no run time. The compiler's folder is
    // recorded as ".", so the message names the file as #line does
    cmd.push_back("-g1");
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (!ec)
      cmd.push_back("-fdebug-prefix-map=" + cwd.string() + "=.");
    // {$R-} indexing is asserted in debug builds only (docs/codegen.md), as with CMake's
    // release configurations: the asserts cost a third of the n-body benchmark's time
    cmd.push_back("-DNDEBUG");
    // g++'s SLP vectorizer pairs record fields into 16-byte stores and loads that overlap
    // differently, so loads cannot be forwarded from the stores (n-body: 0.33 s -> 0.18 s;
    // bench/NOTES.md); the other benchmarks do not change
    cmd.push_back("-fno-tree-slp-vectorize");
  }
#ifdef ROOPC_SANITIZE_FLAGS
  // roopc of a sanitizer build: its runtime is instrumented, so the program must be too
  cmd.push_back(ROOPC_SANITIZE_FLAGS);
#endif
  cmd.push_back("-I" + rt.includeDir);
  cmd.push_back(cpp);
  cmd.push_back(units);
  // The units' archives come first (they call the runtime); a program that does not use
  // roopl or Graph pulls nothing from them, and --as-needed keeps fmt and libpng out of its
  // executable.
  if (!rt.graphLibrary.empty())
    cmd.push_back(rt.graphLibrary);
  if (!rt.unitLibrary.empty()) {
    cmd.push_back(rt.unitLibrary);
    cmd.push_back(rt.library);
    cmd.push_back("-Wl,--as-needed");
    cmd.push_back("-lfmt");
    cmd.push_back("-pthread");
  } else {
    cmd.push_back(rt.library);
  }
#ifdef ROOPC_RUNTIME_BACKTRACE
  cmd.push_back("-lbacktrace");
#endif
  if (!rt.graphLibrary.empty()) {
    cmd.push_back("-Wl,--as-needed");
    cmd.push_back("-lpng");
    cmd.push_back("-pthread");
  }
  cmd.push_back("-lm");
  cmd.push_back("-o");
  cmd.push_back(exe);
  return cmd;
}

// FNV-1a, 64 bits: the run cache's key over everything that determines the executable.
std::uint64_t Hash(std::uint64_t h, const std::string &s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string FileStamp(const std::string &path) {
  std::error_code ec;
  auto size = fs::file_size(path, ec);
  auto time = fs::last_write_time(path, ec);
  return path + ":" + std::to_string(size) + ":" +
         std::to_string(time.time_since_epoch().count());
}

} // namespace

RuntimePaths FindRuntime() {
  RuntimePaths rt;
  const fs::path self = SelfPath();
  if (!self.empty()) {
    const fs::path prefix = self.parent_path().parent_path();
    if (fs::exists(prefix / "include/roopl/pascal.hpp") &&
        fs::exists(prefix / "lib/libroopl_rt.a")) {
      rt.includeDir = (prefix / "include").string();
      rt.library = (prefix / "lib/libroopl_rt.a").string();
      rt.unitsDir = (prefix / "share/roopl/units").string();
      if (fs::exists(prefix / "lib/libroopl_unit.a"))
        rt.unitLibrary = (prefix / "lib/libroopl_unit.a").string();
      if (fs::exists(prefix / "lib/libroopl_graph.a"))
        rt.graphLibrary = (prefix / "lib/libroopl_graph.a").string();
      rt.found = true;
      return rt;
    }
  }
#if defined(ROOPC_BUILD_RUNTIME_INCLUDE) && defined(ROOPC_BUILD_RUNTIME_LIBRARY)
  rt.includeDir = ROOPC_BUILD_RUNTIME_INCLUDE;
  rt.library = ROOPC_BUILD_RUNTIME_LIBRARY;
  rt.found = fs::exists(fs::path(rt.includeDir) / "roopl/pascal.hpp");
  if (const fs::path unit = fs::path(rt.library).parent_path() / "libroopl_unit.a";
      fs::exists(unit))
    rt.unitLibrary = unit.string();
  if (const fs::path graph = fs::path(rt.library).parent_path() / "libroopl_graph.a";
      fs::exists(graph))
    rt.graphLibrary = graph.string();
#endif
#ifdef ROOPC_BUILD_UNITS_DIR
  rt.unitsDir = ROOPC_BUILD_UNITS_DIR;
#endif
  return rt;
}

int Build(const BuildOptions &options, std::ostream &err) {
  RuntimePaths rt = FindRuntime();
  if (!rt.found) {
    err << "roopc: error: cannot find the runtime (roopl/pascal.hpp and libroopl_rt.a) next to "
           "roopc or in its build tree\n";
    return 2;
  }
  char tmpl[] = "/tmp/roopc-XXXXXX";
  const char *tmpdir = std::getenv("TMPDIR");
  std::string pattern = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/roopc-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  char *dir = mkdtemp(buf.data());
  if (!dir)
    dir = mkdtemp(tmpl);
  if (!dir) {
    err << "roopc: error: cannot create a temporary folder\n";
    return 2;
  }
  TranslateOptions t = options.translate;
  t.outDir = dir;
  TranslateResult tr = Translate(t, err);
  int status = tr.status;
  if (status == 0 && tr.isUnit) {
    err << "roopc: error: '" << options.translate.input
        << "' is a unit; build the program that uses it\n";
    status = 2;
  }
  if (status == 0) {
    std::string exe = options.output;
    if (exe.empty())
      exe = fs::path(options.translate.input).stem().string();
    const int rc = Spawn(CompileCommand(options, rt, tr.cppPath, tr.unitsPath, exe));
    if (rc != 0) {
      err << "roopc: error: the C++ compiler failed on the translation of '"
          << options.translate.input << "' (this is a bug in roopc)\n";
      status = 3;
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return status;
}

int Run(const BuildOptions &options, const std::vector<std::string> &args, std::ostream &err) {
  RuntimePaths rt = FindRuntime();
  if (!rt.found) {
    err << "roopc: error: cannot find the runtime next to roopc or in its build tree\n";
    return 2;
  }
  fs::path cache;
  if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    cache = fs::path(xdg) / "roopc";
  else if (const char *home = std::getenv("HOME"); home && *home)
    cache = fs::path(home) / ".cache/roopc";
  else
    cache = fs::temp_directory_path() / "roopc-cache";
  std::error_code ec;
  fs::create_directories(cache, ec);

  // Translate into a scratch folder, then key the executable by the C++ it would compile.
  fs::path scratch = cache / ("tmp-" + std::to_string(getpid()));
  fs::create_directories(scratch, ec);
  TranslateOptions t = options.translate;
  t.outDir = scratch.string();
  TranslateResult tr = Translate(t, err);
  if (tr.status == 0 && tr.isUnit) {
    err << "roopc: error: '" << options.translate.input
        << "' is a unit; run the program that uses it\n";
    tr.status = 2;
  }
  if (tr.status != 0) {
    fs::remove_all(scratch, ec);
    return tr.status;
  }
  std::uint64_t h = 1469598103934665603ull;
  h = Hash(h, tr.cppText);
  h = Hash(h, options.debug ? "debug" : "release");
  h = Hash(h, Compiler());
  h = Hash(h, FileStamp(rt.library));
  if (!rt.unitLibrary.empty())
    h = Hash(h, FileStamp(rt.unitLibrary));
  if (!rt.graphLibrary.empty())
    h = Hash(h, FileStamp(rt.graphLibrary));
  h = Hash(h, FileStamp((fs::path(rt.includeDir) / "roopl/pascal.hpp").string()));
  std::ostringstream key;
  key << std::hex << h;
  const fs::path exe = cache / key.str() / fs::path(options.translate.input).stem();
  if (!fs::exists(exe)) {
    fs::create_directories(exe.parent_path(), ec);
    const fs::path partial = exe.string() + ".part" + std::to_string(getpid());
    const int rc =
        Spawn(CompileCommand(options, rt, tr.cppPath, tr.unitsPath, partial.string()));
    if (rc != 0) {
      err << "roopc: error: the C++ compiler failed on the translation of '"
          << options.translate.input << "' (this is a bug in roopc)\n";
      fs::remove_all(scratch, ec);
      return 3;
    }
    fs::rename(partial, exe, ec);
  }
  fs::remove_all(scratch, ec);
  std::vector<std::string> argv = {exe.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char *> cargs;
  for (const std::string &a : argv)
    cargs.push_back(const_cast<char *>(a.c_str()));
  cargs.push_back(nullptr);
  err.flush();
  execv(cargs[0], cargs.data());
  err << "roopc: error: cannot run '" << exe.string() << "'\n";
  return 2;
}

} // namespace roopc::driver
