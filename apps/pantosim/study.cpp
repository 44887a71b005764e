/// \file
/// pantosim study thesis --out DIR: reproduce the whole of the thesis's Chapter 4 and write a
/// report. The command is thin: it runs the Python study module
///   <python> -m pantosim.thesis_study --out DIR --cases CASES [options]
/// with PYTHONPATH set to the pantosim Python package (the build tree's, else the installed
/// one), after checking that Python, NumPy and matplotlib are there (exit 2 with a clear line
/// when not). Its exit status is the module's (0 ok, 2 bad input, 1 other).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"

#ifndef PANTOSIM_STUDY_PYTHON
#define PANTOSIM_STUDY_PYTHON "/usr/bin/python3"
#endif
#ifndef PANTOSIM_PYTHON_BUILD_DIR
#define PANTOSIM_PYTHON_BUILD_DIR ""
#endif
#ifndef PANTOSIM_SOURCE_CASES_DIR
#define PANTOSIM_SOURCE_CASES_DIR ""
#endif

namespace pantosim::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kExitInput = 2;

struct StudyOptions {
  std::string name;                   ///< the study; "thesis"
  std::string out_dir;                ///< --out
  std::string cases_dir;              ///< --cases; default: cases/thesis here, else the source tree's
  std::string docs_dir;               ///< --docs: also write report.md and figures there
  bool no_figures = false;            ///< --no-figures
  int jobs = 0;                       ///< -j
  bool quiet = false;
};

int fail(const std::string& message) {
  fmt::print(stderr, "pantosim: error: {}\n", message);
  return kExitInput;
}

/// Run argv with `pythonpath` prepended to PYTHONPATH; the exit status, or -1 if it could not
/// start. With `silent`, stdout and stderr go to /dev/null.
int run_process(const std::vector<std::string>& argv, const std::string& pythonpath, bool silent) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (!pythonpath.empty()) {
      const char* old = std::getenv("PYTHONPATH");
      const std::string path =
          old != nullptr && *old != '\0' ? pythonpath + ":" + old : pythonpath;
      ::setenv("PYTHONPATH", path.c_str(), 1);
    }
    ::setenv("MPLBACKEND", "Agg", 1);
    if (silent) {
      std::FILE* null = std::freopen("/dev/null", "w", stdout);
      if (null != nullptr) ::dup2(::fileno(stdout), ::fileno(stderr));
    }
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// The directory that holds the pantosim package: the build tree's, else an installed one
/// next to this executable (<prefix>/bin/pantosim -> <prefix>/lib/pythonX.Y/*-packages).
std::optional<fs::path> python_package_root() {
  std::error_code ec;
  const fs::path build(PANTOSIM_PYTHON_BUILD_DIR);
  if (!build.empty() && fs::exists(build / "pantosim" / "__init__.py", ec)) return build;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path lib = exe.parent_path().parent_path() / "lib";
  if (!fs::is_directory(lib, ec)) return std::nullopt;
  for (const auto& python : fs::directory_iterator(lib, ec)) {
    if (python.path().filename().string().rfind("python", 0) != 0) continue;
    for (const char* site : {"dist-packages", "site-packages"}) {
      const fs::path root = python.path() / site;
      if (fs::exists(root / "pantosim" / "__init__.py", ec)) return root;
    }
  }
  return std::nullopt;
}

/// Run `<python> ARGS` with the pantosim package on PYTHONPATH, after checking that Python,
/// NumPy, matplotlib (when `figures`) and the package import; exit 2 with a clear line if not.
int launch_python(const std::vector<std::string>& args, bool figures) {
  const std::string python = PANTOSIM_STUDY_PYTHON;
  if (::access(python.c_str(), X_OK) != 0) {
    return fail(fmt::format("pantosim needs Python 3 at {} (Debian: apt-get install python3)",
                            python));
  }
  const std::optional<fs::path> root = python_package_root();
  if (!root) {
    return fail("the pantosim Python package is not built or installed (it needs pybind11 and "
                "NumPy at configure time: apt-get install pybind11-dev python3-numpy, then "
                "reconfigure with -DPython3_EXECUTABLE=" + python + ")");
  }
  const std::string path = root->string();
  auto importable = [&](const char* module) {
    return run_process({python, "-c", fmt::format("import {}", module)}, path, true) == 0;
  };
  if (!importable("numpy")) {
    return fail(fmt::format("pantosim's Python part needs NumPy for {} (Debian: apt-get install python3-numpy)",
                            python));
  }
  if (figures && !importable("matplotlib")) {
    return fail(fmt::format("figures need matplotlib for {} (Debian: apt-get "
                            "install python3-matplotlib; or pass --no-figures)",
                            python));
  }
  if (!importable("pantosim")) {
    return fail(fmt::format("the pantosim Python package at {} does not import with {}", path,
                            python));
  }

  std::vector<std::string> argv = {python};
  argv.insert(argv.end(), args.begin(), args.end());
  const int code = run_process(argv, path, false);
  if (code < 0) return fail(fmt::format("could not start {}", python));
  return code;
}

int command_study(const StudyOptions& o) {
  if (o.name != "thesis") return fail(fmt::format("unknown study \"{}\": the one study is thesis", o.name));
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec)) {
    return fail(fmt::format("--out = {}: a directory (existing or to be created), not a file",
                            o.out_dir));
  }
  std::string cases = o.cases_dir;
  if (cases.empty()) {
    cases = "cases/thesis";
    if (!fs::exists(fs::path(cases) / "reference.toml", ec) &&
        !std::string(PANTOSIM_SOURCE_CASES_DIR).empty()) {
      cases = fs::path(PANTOSIM_SOURCE_CASES_DIR) / "thesis";
    }
  }
  if (!fs::exists(fs::path(cases) / "reference.toml", ec)) {
    return fail(fmt::format("--cases = {}: a folder with the thesis cases and reference.toml "
                            "(cases/thesis in the source tree)",
                            cases));
  }

  std::vector<std::string> args = {"-m", "pantosim.thesis_study", "--out", o.out_dir,
                                   "--cases", cases};
  if (!o.docs_dir.empty()) args.insert(args.end(), {"--docs", o.docs_dir});
  if (o.no_figures) args.emplace_back("--no-figures");
  if (o.jobs > 0) args.insert(args.end(), {"--jobs", fmt::format("{}", o.jobs)});
  if (o.quiet) args.emplace_back("--quiet");
  return launch_python(args, !o.no_figures);
}

struct PlotOptions {
  std::string results_dir;            ///< a `pantosim run --out` or `pantosim sweep --out` folder
  std::string out_dir;                ///< --out; default: the results folder
};

}  // namespace

int run_python_module(const std::vector<std::string>& args, bool figures) {
  return launch_python(args, figures);
}

int plot_results(const std::string& results_dir, const std::string& out_dir) {
  std::vector<std::string> args = {"-m", "pantosim.plot", results_dir, "--quiet"};
  if (!out_dir.empty()) args.insert(args.end(), {"--out", out_dir});
  return launch_python(args, true);
}

std::function<int()> add_plot_command(CLI::App& app) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "figures (PNG + SVG) and index.html for a results folder of run or sweep --out");
  cmd->add_option("RESULTS_DIR", options->results_dir, "folder written by run --out or sweep --out")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", options->out_dir, "write the figures there (default: RESULTS_DIR)")
      ->type_name("DIR");
  return [options] { return plot_results(options->results_dir, options->out_dir); };
}

std::function<int()> add_study_command(CLI::App& app) {
  auto options = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "reproduce a published study and report how far it is (thesis: Chapter 4)");
  cmd->add_option("STUDY", options->name, "the study to run: thesis")
      ->required()
      ->check(CLI::IsMember({"thesis"}));
  cmd->add_option("--out", options->out_dir,
                  "write report.md, index.html, tables (CSV) and figures (PNG + SVG) into DIR")
      ->type_name("DIR")
      ->required();
  cmd->add_option("--cases", options->cases_dir,
                  "folder of the thesis cases and reference.toml (default: cases/thesis)")
      ->type_name("DIR");
  cmd->add_option("--docs", options->docs_dir,
                  "also write report.md as DOCS/thesis.md and the figures into DOCS/figures "
                  "(docs/validation)")
      ->type_name("DOCS");
  cmd->add_flag("--no-figures", options->no_figures, "tables and report only (fast)");
  cmd->add_option("-j,--jobs", options->jobs, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet,-q", options->quiet, "no progress lines");
  return [options] { return command_study(*options); };
}

}  // namespace pantosim::cli
