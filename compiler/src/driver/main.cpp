// roopc's command line (CLI11): `roopc [options] FILE.pas` translates to C++,
// `roopc build FILE.pas [-o EXE] [-g]` compiles it with the runtime, `roopc run FILE.pas
// [-- ARGS]` builds into a cache and runs it; `roopc --version`, `roopc --help` (every mode's
// options), `roopc build --help`. Exit status: 0 ok, 1 source errors, 2 bad usage or
// unreadable file, 3 the C++ compiler rejected roopc's output (a roopc bug).
#include <CLI/CLI.hpp>

#include <cctype>
#include <cstdlib>
#include <iostream>
#include <map>

#include "driver/build.hpp"
#include "driver/translate.hpp"
#include "roopc_version.hpp"

namespace {

using roopc::driver::BuildOptions;
using roopc::driver::TranslateOptions;

// The options every mode shares.
void AddCommonOptions(CLI::App &app, TranslateOptions &t, std::string &format) {
  app.add_option("-I", t.includeDirs, "Add DIR to the unit and include file search path")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_option("-D", t.defines,
                 "Define the conditional symbol NAME, as {$DEFINE NAME} does, in the program "
                 "and every unit it uses (repeatable; -DNAME works too)")
      ->type_name("NAME")
      ->allow_extra_args(false)
      ->check(
          [](const std::string &name) {
            bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
            for (char c : name)
              ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
            return ok ? std::string() : "a conditional symbol is a Pascal identifier: " + name;
          },
          "identifier");
  app.add_flag_callback(
      "--no-line-directives", [&t] { t.lineDirectives = false; },
      "Do not write #line directives into the C++");
  app.add_flag("--native-layout", t.nativeLayout,
               "Lay data out natively (C++ alignment, real as an 8-byte double) instead of as "
               "Turbo Pascal does (also {$ROOPL NATIVELAYOUT})");
  app.add_option("--diagnostics-format", format, "How to print diagnostics")
      ->check(CLI::IsMember({"text", "json"}))
      ->default_val("text");
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"roopc " ROOPC_VERSION
               ": translates Turbo Pascal 7 programs to C++ and builds them"};
  app.require_subcommand(0, 1);
  app.fallthrough(false);
  app.set_version_flag("--version", "roopc " ROOPC_VERSION, "Print roopc's version and exit");
  app.footer("`roopc --help` lists every subcommand's options; `roopc build --help` and `roopc "
             "run --help` show one. More: docs/tutorial.md and README.md.");

  TranslateOptions translate;
  std::string format = "text";
  AddCommonOptions(app, translate, format);
  app.add_option("file", translate.input, "The program (FILE.pas) to translate")
      ->type_name("FILE.pas");
  app.add_option("--out-dir", translate.outDir, "Write the C++ into DIR (default: beside FILE)")
      ->type_name("DIR");
  app.add_option("--depfile", translate.depfile,
                 "Write a Makefile-style list of every source file read")
      ->type_name("FILE");

  BuildOptions build;
  std::string buildFormat = "text";
  CLI::App *buildCmd = app.add_subcommand("build", "Translate and compile FILE.pas");
  AddCommonOptions(*buildCmd, build.translate, buildFormat);
  buildCmd->add_option("file", build.translate.input, "The program to build")
      ->required()
      ->type_name("FILE.pas");
  buildCmd->add_option("-o", build.output, "The executable to write (default: FILE)")
      ->type_name("EXE");
  buildCmd->add_flag("-g", build.debug, "Debug build (-g -O0) instead of -O2");

  BuildOptions run;
  std::string runFormat = "text";
  std::vector<std::string> runArgs;
  CLI::App *runCmd = app.add_subcommand("run", "Build FILE.pas into a cache and run it");
  AddCommonOptions(*runCmd, run.translate, runFormat);
  runCmd->add_option("file", run.translate.input, "The program to run")
      ->required()
      ->type_name("FILE.pas");
  runCmd->add_flag("-g", run.debug, "Debug build");
  runCmd->add_option("args", runArgs, "Arguments for the program (after --)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp &e) {
    // The top-level help shows the subcommands' options too; `roopc build --help` its own.
    if (app.get_subcommands().empty()) {
      std::cout << app.help("", CLI::AppFormatMode::All);
      return 0;
    }
    return app.exit(e);
  } catch (const CLI::CallForAllHelp &e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion &e) {
    return app.exit(e);
  } catch (const CLI::ParseError &e) {
    app.exit(e);
    return 2;
  }

  auto formatOf = [](const std::string &f) {
    return f == "json" ? roopc::diag::Format::Json : roopc::diag::Format::Text;
  };
  if (buildCmd->parsed()) {
    build.translate.format = formatOf(buildFormat);
    return roopc::driver::Build(build, std::cerr);
  }
  if (runCmd->parsed()) {
    run.translate.format = formatOf(runFormat);
    return roopc::driver::Run(run, runArgs, std::cerr);
  }
  if (translate.input.empty()) {
    std::cerr << "roopc: error: no input file\n" << app.help();
    return 2;
  }
  translate.format = formatOf(format);
  const roopc::driver::TranslateResult result = roopc::driver::Translate(translate, std::cerr);
  // Exit without freeing the trees (result.trees): the system takes the memory back at once.
  std::cout.flush();
  std::exit(result.status);
}
