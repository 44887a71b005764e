/// \file
/// The pantosim command line: parses arguments, calls the library, prints and writes. No physics
/// here: every number comes from the library; this file only formats it.
///
///   pantosim run    [CASE] [--set K=V]... [--json] [--out DIR [--format LIST] [--plot] [--view]]
///                          [--quiet]
///   pantosim modes  CASE   [--set K=V]... [--json] [--shapes FILE.csv] [--convergence]
///                          [--max-hz F] [--max-modes N]  (a case or a catenary file alone)
///   pantosim statics CASE  [--set K=V]... [--json] [--out DIR [--plot]]   (FE; or catenary)
///   pantosim sweep  [CASE] --vary K=... [--vary ...] [--zip K=... K2=...] [-j N] [--set K=V]...
///                          [--out DIR [--format LIST]]
///                          [--resume] [--json] [--quiet]
///   pantosim check  CASE   [--set K=V]...
///   pantosim assess CASE   [--set K=V]... [--json] [options]   (assess.cpp, docs/statistics.md)
///   pantosim study  thesis --out DIR [--docs DIR] [--no-figures]   (study.cpp)
///   pantosim plot   RESULTS_DIR [--out DIR] [--formats LIST]       (study.cpp, Python)
///   pantosim compare DIR_A DIR_B [DIR...] [--tolerance ...] [--json] [--out DIR] (compare.cpp)
///   pantosim view   RESULTS_DIR... [--out FILE]                    (view.cpp, Python)
///
/// Exit codes: 0 ok; 2 bad input (case errors, command-line errors, missing files, a failed
/// sweep point); 3 the simulation failed (SimulationError); 1 anything else (and for compare,
/// a statistic that moved more than its tolerance allows). Errors print one
/// line "pantosim: error: <message>" on stderr, and nothing is written when one happens.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "pantosim/case/case.hpp"
#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/catenary/line.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/error.hpp"
#include "pantosim/report/sweep_store.hpp"
#include "pantosim/report/writers.hpp"
#include "pantosim/study/run_case.hpp"
#include "pantosim/study/statics.hpp"
#include "pantosim/study/sweep.hpp"
#include "pantosim/study/view.hpp"
#include "pantosim/version.hpp"

namespace {

using namespace pantosim;
using namespace pantosim::cli;
namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitInput = 2;
constexpr int kExitSimulation = 3;

// ---- options ---------------------------------------------------------------------------------

struct RunOptions {
  CaseOptions input;
  bool json = false;
  std::string out_dir;
  std::string format = "csv";  ///< --format: csv, mat, hdf5 (comma-separated)
  bool plot = false;           ///< --plot: figures and index.html into out_dir
  bool view = false;  ///< --view: view.html into out_dir (and snapshots to animate, if none)
  bool quiet = false;
};

struct ModesOptions {
  CaseOptions input;
  bool json = false;
  std::string shapes_file;
  bool convergence = false;
  double max_hz = 20.0;  ///< FE: the modes up to this frequency
  int max_modes = 1000;  ///< FE: at most this many (the lowest)
};

struct StaticsOptions {
  CaseOptions input;
  bool json = false;
  std::string out_dir;
  bool plot = false;
};

struct SweepOptions {
  CaseOptions input;
  std::vector<std::string> vary;
  std::vector<std::string> zip;  ///< keys stepped together: one axis after the --vary axes
  int jobs = 0;
  std::string out_dir;
  std::string format = "csv";  ///< --format: csv, mat, hdf5 (comma-separated)
  bool resume = false;
  bool json = false;
  bool quiet = false;
  std::string spread;  ///< --spread KEY: the spread of each statistic over that key
};

// ---- small helpers ---------------------------------------------------------------------------

/// An output directory must be a directory or not exist yet (checked before any work).
void check_output_dir(const std::string& dir, const char* option) {
  if (dir.empty()) throw InputError(option, "", "a directory path");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(option, dir, "a directory (existing or to be created), not a file");
  }
}

/// An output file must be in an existing directory and not be a directory itself.
void check_output_file(const std::string& file, const char* option) {
  const fs::path path(file);
  std::error_code ec;
  if (file.empty() || fs::is_directory(path, ec)) {
    throw InputError(option, file, "a file path (not a directory)");
  }
  const fs::path parent = path.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw InputError(option, file, "a file in an existing directory");
  }
}

/// A progress line on stderr, rewritten in place; only when stderr is a terminal.
class ProgressLine {
 public:
  ProgressLine(bool enabled, std::string label)
      : enabled_(enabled && ::isatty(::fileno(stderr)) == 1), label_(std::move(label)) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine() { clear(); }

  /// A fraction of the work in [0, 1].
  void fraction(double f) {
    const int percent = f >= 0.0 ? static_cast<int>(100.0 * std::min(f, 1.0)) : 0;
    if (!enabled_ || percent == last_) return;
    last_ = percent;
    fmt::print(stderr, "\r{} {:3d}%", label_, percent);
    std::fflush(stderr);
  }
  /// `done` of `total` items.
  void count(int done, int total) {
    if (!enabled_ || done == last_) return;
    last_ = done;
    fmt::print(stderr, "\r{} {}/{}", label_, done, total);
    std::fflush(stderr);
  }
  /// Erase the line (before anything else is printed).
  void clear() {
    if (enabled_ && last_ >= 0) {
      fmt::print(stderr, "\r\033[K");
      std::fflush(stderr);
    }
    last_ = -1;
  }

 private:
  bool enabled_;
  std::string label_;
  int last_ = -1;
};

std::string seconds(double t) { return fmt::format("{:.3f} s", t); }

/// Text of a table: columns padded to their widest cell and right-aligned (numbers line up).
/// With `free_text_last`, the last cell of each row (a status or an error message, which may
/// come early in a short row) is printed as it is and does not widen its column.
class Table {
 public:
  explicit Table(std::vector<std::string> header, bool free_text_last = false)
      : free_text_last_(free_text_last) {
    rows_.push_back(std::move(header));
  }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::FILE* out) const {
    std::vector<std::size_t> width;
    for (const auto& row : rows_) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i >= width.size()) width.push_back(0);
        if (!is_free_text(row, i)) width[i] = std::max(width[i], row[i].size());
      }
    }
    for (const auto& row : rows_) {
      std::string line;
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i > 0) line += "  ";
        line += is_free_text(row, i) ? row[i] : fmt::format("{:>{}}", row[i], width[i]);
      }
      fmt::print(out, "{}\n", line);
    }
  }

 private:
  bool is_free_text(const std::vector<std::string>& row, std::size_t i) const {
    return free_text_last_ && i + 1 == row.size() && &row != &rows_.front();
  }
  std::vector<std::vector<std::string>> rows_;
  bool free_text_last_;
};

/// Print the one error line and give the exit code.
int error_exit(int code, const std::string& message) {
  std::fflush(stdout);
  fmt::print(stderr, "pantosim: error: {}\n", message);
  return code;
}

// ---- run -------------------------------------------------------------------------------------

void print_contact(const ContactStatistics& s) {
  print_field(2, "window",
              fmt::format("{} to {} ({} samples)", seconds(s.window_start_time),
                          seconds(s.window_end_time), s.num_samples));
  print_field(2, "static uplift", fmt::format("{:.1f} N", s.static_uplift));
  print_field(2, "high",
              fmt::format("{:.1f} N at t = {}, x = {:.1f} m", s.max, seconds(s.t_max), s.x_max));
  print_field(2, "low",
              fmt::format("{:.1f} N at t = {}, x = {:.1f} m", s.min, seconds(s.t_min), s.x_min));
  print_field(2, "mean", fmt::format("{:.1f} N", s.mean));
  print_field(2, "std", fmt::format("{:.1f} N", s.std));
  print_field(2, "variation", fmt::format("{:.1f} %", s.percent_variation));
  if (!s.loss_of_contact) {
    print_field(2, "loss of contact", "none");
    return;
  }
  print_field(2, "loss of contact",
              fmt::format("{} event{}, {:.2f} % of the window", s.loss_events.size(),
                          s.loss_events.size() == 1 ? "" : "s", 100.0 * s.loss_fraction));
  for (const LossOfContactEvent& e : s.loss_events) {
    print_field(2, "",
                fmt::format("at t = {}, x = {:.1f} m, for {}", seconds(e.start_time),
                            e.start_position, seconds(e.duration)));
  }
}

/// "M = 640, chosen: estimated error 0.31 % against 320 terms (tolerance 0.5 %)".
std::string sine_terms_text(const ModalBasis& modes) {
  std::string text = fmt::format("M = {}{}", modes.sine_terms,
                                 modes.sine_terms_chosen ? ", chosen from the line" : "");
  if (modes.reference_sine_terms == 0) return text + ": error not estimated";
  const std::string error =
      std::isinf(modes.estimated_error)
          ? fmt::format("not bounded (mode {} has no physical counterpart)", modes.error_mode + 1)
          : fmt::format("{:.2g} % (mode {})", 100.0 * modes.estimated_error, modes.error_mode + 1);
  return fmt::format("{}: estimated error {} against {} terms (tolerance {} %{})", text, error,
                     modes.reference_sine_terms, format_value(100.0 * modes.tolerance),
                     modes.converged() ? "" : ", not converged");
}

/// "Rayleigh a = 0.1 1/s, b = 1e-4 s (zeta = 0.02 at 1 and 20 Hz)".
std::string damping_text(const FeSpec& fe, const Case& c) {
  std::string text = fmt::format("Rayleigh a = {} 1/s, b = {} s", format_value(fe.rayleigh_mass),
                                 format_value(fe.rayleigh_stiffness));
  const FeSpec& asked = c.catenary.fe;
  if (!std::isnan(asked.damping_ratio) && asked.damping_frequencies.size() == 2) {
    text += fmt::format(" (zeta = {} at {} and {} Hz)", format_value(asked.damping_ratio),
                        format_value(asked.damping_frequencies[0]),
                        format_value(asked.damping_frequencies[1]));
  }
  return text;
}

void print_summary(const Case& c, const CaseResult& r) {
  const CatenaryModel& m = r.model();
  auto plural = [](int n, const char* word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
  };
  print_field(0, "case", c.source);
  const ModalBasis* modes = r.modes();
  const std::string method =
      modes != nullptr
          ? fmt::format("{} (M = {})", plural(modes->num_modes(), "mode"), modes->sine_terms)
          : fmt::format("method {}", r.line.method_name());
  print_field(0, "catenary",
              fmt::format("{}{}{:.1f} m, {}, {}, {}", m.name, m.name.empty() ? "" : ": ", m.length,
                          plural(m.num_spans(), "span"), plural(m.num_wires(), "wire"), method));
  if (modes != nullptr) print_field(0, "sine terms", sine_terms_text(*modes));
  if (const FeLine* fe = r.line.fe()) print_field(0, "damping", damping_text(fe->model.fe, c));
  print_field(0, "wave speed",
              fmt::format("{:.1f} m/s ({:.1f} km/h), contact wire", m.contact_wave_speed(),
                          m.contact_wave_speed() * 3.6));
  print_field(0, "speed", fmt::format("{:.1f} km/h ({:.2f} m/s)", c.run.speed * 3.6, c.run.speed));
  print_field(0, "run",
              fmt::format("{} s steps, {} ({} steps)", format_value(r.simulation.time_step),
                          seconds(r.simulation.duration), r.simulation.num_steps));
  if (const FeLine* fe = r.line.fe(); fe != nullptr && fe->model.fe.uses_moving_window()) {
    const FeSpec& f = fe->model.fe;
    print_field(
        0, "moving window",
        fmt::format("{} m ahead, {} m behind, {} m absorbing layers; {} (off the window "
                    "the wire is at rest)",
                    format_value(f.moving_window_ahead), format_value(f.moving_window_behind),
                    format_value(f.moving_window_absorbing),
                    plural(static_cast<int>(r.run_statistics.window_moves), "move")));
  }
  for (std::size_t i = 0; i < r.simulation.pantographs.size(); ++i) {
    const PantographHistory& h = r.simulation.pantographs[i];
    print_field(0, "pantograph", h.name.empty() ? fmt::format("pantographs[{}]", i) : h.name);
    if (i < r.statistics.size()) print_contact(r.statistics[i]);
  }
}

int command_run(const RunOptions& o) {
  if (o.plot && o.out_dir.empty())
    throw InputError("--plot", "", "needs --out DIR for the figures");
  if (o.view && o.out_dir.empty())
    throw InputError("--view", "", "needs --out DIR for the results and view.html");
  if (!o.out_dir.empty()) check_output_dir(o.out_dir, "--out");
  const OutputFormats formats = parse_output_formats(o.format);
  if (o.format != "csv" && o.out_dir.empty()) {
    throw InputError("--format", o.format, "given with --out DIR (the files go there)");
  }
  const CaseSource source = case_source(o.input);
  Case c = load_case(source);
  if (o.view) {
    // A case without snapshots gets frames to animate (study/view.hpp); its own are kept.
    const std::vector<Override> frames = view_snapshot_overrides(c);
    if (!frames.empty()) {
      c = load_case(source, frames);
      if (!o.quiet) {
        std::string set;
        for (const Override& f : frames) set += fmt::format(" --set {}={}", f.key, f.value);
        fmt::print(stderr, "pantosim: note: --view: the case has no snapshots; animating with{}\n",
                   set);
      }
    }
  }
  CaseResult result;
  {
    ProgressLine progress(!o.quiet, "pantosim: running");
    result = run_case(
        c, [&progress](double f) { progress.fraction(f); }, {}, o.input.strict);
  }
  print_warnings(result.diagnostics);
  if (!o.out_dir.empty()) write_output_files(o.out_dir, run_output_files(c, result, formats));
  if (o.json) {
    fmt::print("{}", summary_json(c, result));
  } else {
    print_summary(c, result);
    if (!o.out_dir.empty() && !o.quiet) print_field(0, "results", o.out_dir);
  }
  // The results are complete on disk; the figures and the page come from Python modules.
  if (o.plot) {
    const int code = plot_results(o.out_dir, "");
    if (code != kExitOk) return code;
  }
  if (o.view) return view_results({o.out_dir}, "", o.quiet || o.json);
  return kExitOk;
}

// ---- modes -----------------------------------------------------------------------------------

/// The kept frequencies at M, 2M, 4M, 8M sine terms side by side, with the change relative to
/// the finest level computed.
void print_convergence(const std::vector<ModalBasis>& levels) {
  std::vector<std::string> header = {"mode"};
  for (std::size_t l = 0; l < levels.size(); ++l) {
    header.push_back(fmt::format("M={} Hz", levels[l].sine_terms));
    if (l + 1 < levels.size()) header.push_back("change");
  }
  Table table(header);
  const ModalBasis& finest = levels.back();
  for (int i = 0; i < levels.front().num_modes(); ++i) {
    std::vector<std::string> row = {fmt::format("{}", i + 1)};
    const bool in_finest = i < finest.num_modes();
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const bool here = i < levels[l].num_modes();
      row.push_back(here ? fmt::format("{:.4f}", levels[l].frequency_hz(i)) : "-");
      if (l + 1 < levels.size()) {
        row.push_back(here && in_finest ? fmt::format("{:+.2f}%", 100.0 *
                                                                      (levels[l].frequency_hz(i) -
                                                                       finest.frequency_hz(i)) /
                                                                      finest.frequency_hz(i))
                                        : "-");
      }
    }
    table.add(row);
  }
  fmt::print("\nconvergence in sine terms (change relative to M = {}):\n", finest.sine_terms);
  table.print(stdout);
}

/// The FE line's natural modes up to o.max_hz (about the static state, every dropper taut).
int command_fe_modes(const ModesOptions& o, const Case& c) {
  if (o.convergence) {
    throw InputError("--convergence", "",
                     "studies the sine terms of the modal method (catenary.method = \"modal\"); "
                     "for the FE method refine catenary.fe.element_length_m instead");
  }
  if (!(o.max_hz > 0.0)) throw InputError("--max-hz", format_value(o.max_hz), "a frequency > 0");
  if (o.max_modes < 1) throw InputError("--max-modes", std::to_string(o.max_modes), "at least 1");
  const CatenaryLine line = build_case_line(c);
  const FeLine& fe = *line.fe();
  const FeModes modes = with_location(
      c, [&] { return compute_fe_modes_below(fe.model, fe.statics, o.max_hz, o.max_modes); });
  if (!o.shapes_file.empty()) write_file_atomic(o.shapes_file, fe_mode_shapes_csv(fe.model, modes));
  if (o.json) {
    fmt::print("{}", fe_modes_json(modes));
    return kExitOk;
  }
  print_field(0, "case", c.source);
  print_field(0, "catenary", fe.model.catenary.name);
  if (modes.modes_below > modes.num_modes()) {
    fmt::print(
        "the lowest {} of the {} modes up to {} Hz (--max-modes {}; finite elements, {} DOFs, "
        "every dropper taut)\n\n",
        modes.num_modes(), modes.modes_below, format_value(o.max_hz), o.max_modes,
        fe.model.num_dofs);
  } else {
    fmt::print("{} modes up to {} Hz (finite elements, {} DOFs, every dropper taut)\n\n",
               modes.num_modes(), format_value(o.max_hz), fe.model.num_dofs);
  }
  Table table({"mode", "frequency_hz"});
  for (int i = 0; i < modes.num_modes(); ++i) {
    table.add({fmt::format("{}", i + 1), fmt::format("{:.4f}", modes.frequency_hz(i))});
  }
  table.print(stdout);
  return kExitOk;
}

int command_modes(const ModesOptions& o) {
  if (!o.shapes_file.empty()) check_output_file(o.shapes_file, "--shapes");
  const Case c = load_case(case_source(o.input), {}, false);
  if (c.catenary.method == "fe") return command_fe_modes(o, c);
  if (c.catenary.method != "modal") {
    InputError e("catenary.method", c.catenary.method, "\"modal\" or \"fe\"");
    locate(e, c);
    throw e;
  }
  const CatenaryLine line = build_case_line(c);
  const CatenaryModel& model = line.modal()->model;
  const ModalBasis& modes = line.modal()->modes;
  const Diagnostics diagnostics = with_location(c, [&] {
    // The case's run checks, as pantosim check (a catenary file alone has no run).
    if (!c.pantographs.empty()) prepare_run(line, c.pantographs, c.run);
    return case_diagnostics(c, line);
  });
  raise_if_strict(diagnostics, o.input.strict);

  // Refinements: the same line at 2M, 4M, 8M sine terms, up to the library's cap of unknowns.
  std::vector<ModalBasis> refinements;
  if (o.convergence) {
    for (int factor : {2, 4, 8}) {
      ModalSpec spec = model.modal;
      spec.sine_terms = factor * modes.sine_terms;
      if (spec.sine_terms * model.num_wires() > kMaxModalUnknowns) {
        fmt::print(stderr,
                   "pantosim: note: the convergence table ends at M = {}: {} sine terms over {} "
                   "wires would pass the cap of {} unknowns\n",
                   spec.sine_terms / 2, spec.sine_terms, model.num_wires(), kMaxModalUnknowns);
        break;
      }
      spec.unconverged_on_purpose = true;
      refinements.push_back(with_location(c, [&] { return compute_modes(model, spec); }));
    }
  }
  print_warnings(diagnostics);
  if (!o.shapes_file.empty()) write_file_atomic(o.shapes_file, mode_shapes_csv(model, modes));

  if (o.json) {
    fmt::print("{}", modes_json(c, modes, refinements, diagnostics));
    return kExitOk;
  }
  print_field(0, "case", c.source);
  print_field(0, "catenary", model.name);
  fmt::print(
      "kept {} of {} physical modes ({} candidates, M = {} sine terms per wire; "
      "spurious above {:.1f} Hz)\n",
      modes.num_modes(), modes.num_physical, modes.num_candidates, modes.sine_terms,
      modes.spurious_threshold);
  fmt::print("sine terms: {}\n\n", sine_terms_text(modes));
  Table table({"mode", "frequency_hz", "modal_mass_kg"});
  for (int i = 0; i < modes.num_modes(); ++i) {
    table.add({fmt::format("{}", i + 1), fmt::format("{:.4f}", modes.frequency_hz(i)),
               fmt::format("{:.3f}", modes.modal_mass(i))});
  }
  table.print(stdout);
  if (o.convergence) {
    std::vector<ModalBasis> levels = {modes};
    levels.insert(levels.end(), refinements.begin(), refinements.end());
    print_convergence(levels);
  }
  return kExitOk;
}

// ---- statics ---------------------------------------------------------------------------------

int command_statics(const StaticsOptions& o) {
  if (o.plot && o.out_dir.empty())
    throw InputError("--plot", "", "needs --out DIR for the figures");
  if (!o.out_dir.empty()) check_output_dir(o.out_dir, "--out");
  const Case c = load_case(case_source(o.input), {}, false);
  const LineStatics s = case_statics(c);
  if (!o.out_dir.empty()) write_output_files(o.out_dir, statics_output_files(s));
  if (o.json) {
    fmt::print("{}", statics_json(s));
  } else {
    print_field(0, "case", c.source);
    print_field(0, "catenary", s.catenary);
    print_field(0, "profile error",
                fmt::format("{:.3g} m (design heights at droppers and "
                            "held arms)",
                            s.profile_error));
    print_field(0, "slack droppers", fmt::format("{} of {}", s.num_slack, s.droppers.size()));
    fmt::print("\ndroppers\n");
    Table droppers({"x_m", "upper", "lower", "length_m", "cut_length_m", "force_n"});
    for (const StaticsDropper& d : s.droppers) {
      droppers.add({fmt::format("{:.3f}", d.position), d.upper_wire, d.lower_wire,
                    fmt::format("{:.4f}", d.length), fmt::format("{:.4f}", d.unstretched_length),
                    fmt::format("{:.2f}", d.force)});
    }
    droppers.print(stdout);
    if (!s.registrations.empty()) {
      fmt::print("\nsteady arms\n");
      Table arms({"x_m", "wire", "model", "reaction_n", "angle_deg", "stiffness_n_m", "mass_kg",
                  "height_m"});
      for (const StaticsRegistration& r : s.registrations) {
        arms.add({fmt::format("{:.3f}", r.position), r.wire,
                  r.model + (r.held ? " (held)" : " (free)"), fmt::format("{:.2f}", r.reaction),
                  fmt::format("{:.2f}", r.angle * 57.29577951308232),
                  fmt::format("{:.1f}", r.stiffness), fmt::format("{:.3f}", r.mass),
                  fmt::format("{:.4f}", r.height)});
      }
      arms.print(stdout);
    }
    fmt::print("\nsupports\n");
    Table supports({"x_m", "wire", "reaction_n"});
    for (const StaticsSupport& p : s.supports) {
      supports.add({fmt::format("{:.3f}", p.position), p.wire, fmt::format("{:.2f}", p.reaction)});
    }
    supports.print(stdout);
    if (!s.sags.empty()) {
      fmt::print("\nsag per span against the cable formula q L^2 / (8 T)\n");
      Table sags({"wire", "span", "sag_m", "cable_sag_m", "ratio"});
      for (const StaticsSag& g : s.sags) {
        sags.add({g.wire, fmt::format("{}", g.span), fmt::format("{:.4f}", g.sag),
                  fmt::format("{:.4f}", g.cable_sag), fmt::format("{:.3f}", g.sag / g.cable_sag)});
      }
      sags.print(stdout);
    }
    if (!o.out_dir.empty()) print_field(0, "results", o.out_dir);
  }
  if (o.plot) return plot_results(o.out_dir, "");
  return kExitOk;
}

// ---- sweep -----------------------------------------------------------------------------------

void print_sweep(const std::vector<Vary>& vary, const std::vector<SweepPoint>& points) {
  std::vector<std::string> header;
  for (const Vary& v : vary) header.push_back(v.key);
  for (const char* h : {"high_n", "low_n", "variation_%", "contact"}) header.emplace_back(h);
  Table table(header, true);
  for (const SweepPoint& p : points) {
    std::vector<std::string> row;
    for (const Override& ov : p.overrides) row.push_back(ov.value);
    if (!p.error.empty() || p.statistics.empty()) {
      row.push_back("error: " + (p.error.empty() ? std::string("no statistics") : p.error));
    } else {
      const ContactStatistics& s = p.statistics.front();
      row.push_back(fmt::format("{:.1f}", s.max));
      row.push_back(fmt::format("{:.1f}", s.min));
      row.push_back(fmt::format("{:.1f}", s.percent_variation));
      row.push_back(s.loss_of_contact ? "LOSS" : "ok");
    }
    table.add(row);
  }
  table.print(stdout);
}

/// Mean, sample std and the 5-95 % range of each statistic over the spread key, per group.
void print_spread(const std::string& key, const std::vector<SweepSpread>& spreads) {
  fmt::print("\nspread over {} (n points that ran)\n", key);
  std::vector<std::string> header;
  for (const Override& o : spreads.front().group) header.push_back(o.key);
  for (const char* h : {"pantograph", "statistic", "n", "mean", "std", "p05", "p95"})
    header.emplace_back(h);
  Table table(header);
  for (const SweepSpread& g : spreads) {
    for (const SpreadStatistic& st : g.statistics) {
      std::vector<std::string> row;
      for (const Override& o : g.group) row.push_back(o.value);
      row.push_back(fmt::format("{}", g.pantograph));
      row.push_back(st.name);
      row.push_back(fmt::format("{}", g.num_points));
      for (double v : {st.mean, st.std, st.p05, st.p95}) row.push_back(fmt::format("{:.4g}", v));
      table.add(row);
    }
  }
  table.print(stdout);
}

int command_sweep(const SweepOptions& o) {
  if (o.resume && o.out_dir.empty()) {
    throw InputError("--resume", "", "given with --out DIR (the finished points are kept there)");
  }
  if (!o.out_dir.empty()) check_output_dir(o.out_dir, "--out");
  const OutputFormats formats = parse_output_formats(o.format);
  if (o.format != "csv" && o.out_dir.empty()) {
    throw InputError("--format", o.format, "given with --out DIR (the files go there)");
  }
  const CaseSource source = case_source(o.input);
  if (o.vary.empty() && o.zip.empty()) {
    throw InputError("--vary", "", "give at least one --vary or --zip KEY=VALUES");
  }
  // --strict: the base case's warnings stop the sweep before any point runs.
  if (o.input.strict) check_case(load_case(source), true);
  std::vector<Vary> vary;
  for (const std::string& text : o.vary) vary.push_back(parse_vary(text));
  for (const std::string& text : o.zip) {
    vary.push_back(parse_vary(text));
    vary.back().zip = true;
  }
  if (!o.spread.empty()) sweep_spread(vary, {}, o.spread);  // a key that is not swept: stop now

  std::vector<SweepPoint> points;
  {
    ProgressLine progress(!o.quiet, "pantosim: sweep");
    const auto report = [&progress](int done, int total) { progress.count(done, total); };
    if (o.out_dir.empty()) {
      check_sweep(source, vary);  // a bad file, --set, key or value stops it before anything runs
      points = sweep(source, vary, o.jobs, report);
      const bool any_ran = std::any_of(points.begin(), points.end(),
                                       [](const SweepPoint& p) { return p.error.empty(); });
      if (!any_ran && !points.empty()) {
        throw InputError(
            "sweep", "",
            fmt::format("no sweep point ran; the first failed with: {}", points.front().error));
      }
    } else {
      StoredSweepOptions options;
      options.threads = o.jobs;
      options.resume = o.resume;
      options.formats = formats;
      options.progress = report;
      if (!o.quiet) {
        options.resumed = [&progress](int done, int total) {
          progress.clear();
          fmt::print(stderr, "pantosim: note: resuming: {} of {} points already done, {} to run\n",
                     done, total, total - done);
        };
      }
      points = run_stored_sweep(source, vary, o.out_dir, options);
    }
  }
  std::vector<SweepSpread> spreads;
  if (!o.spread.empty()) {
    spreads = sweep_spread(vary, points, o.spread);
    if (!o.out_dir.empty()) {
      write_file_atomic(fs::path(o.out_dir) / "spread.csv", spread_csv(vary, o.spread, spreads));
    }
  }
  if (o.json) {
    fmt::print("{}", sweep_json(source, vary, points));
  } else {
    print_sweep(vary, points);
    if (!spreads.empty()) print_spread(o.spread, spreads);
  }
  bool failed = false;
  for (const SweepPoint& p : points) failed = failed || !p.error.empty();
  if (failed) {
    fmt::print(stderr, "pantosim: error: some sweep points failed (see their rows)\n");
    return kExitInput;
  }
  return kExitOk;
}

// ---- check -----------------------------------------------------------------------------------

int command_check(const CaseOptions& o) {
  const Case c = load_case(case_source(o));
  print_warnings(check_case(c, o.strict));
  fmt::print("ok: {}\n", c.source);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "pantosim: dynamics of railway pantographs and overhead contact lines "
      "(catenaries)",
      "pantosim"};
  app.set_version_flag("--version", "pantosim " + pantosim::version(),
                       "print the version of pantosim and exit");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok; 2 bad input (case, command line, files, a failed sweep point); "
      "3 the simulation failed; 1 any other error.");

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "run one case and print its contact statistics");
  add_case_options(*run_cmd, run.input, false);
  run_cmd->add_flag("--json", run.json, "print the summary as JSON only");
  run_cmd
      ->add_option("--out", run.out_dir,
                   "write history.csv, snapshots.csv, modes.csv and modes-shapes.csv (modal) "
                   "or statics.csv (fe), case.toml, summary.json into DIR")
      ->type_name("DIR");
  run_cmd
      ->add_option("--format", run.format,
                   "with --out: the result files, a comma-separated list of csv (the CSV files), "
                   "mat (results.mat, MATLAB v7.3), hdf5 (results.h5)")
      ->type_name("LIST")
      ->capture_default_str();
  run_cmd->add_flag("--plot", run.plot,
                    "also write figures (PNG + SVG) and index.html into the --out DIR");
  run_cmd->add_flag("--view", run.view,
                    "also write view.html (interactive page, docs/viewer.md) into the --out DIR; "
                    "a case without snapshots gets frames to animate");
  run_cmd->add_flag("--quiet,-q", run.quiet, "no progress line or notes");

  ModesOptions modes;
  CLI::App* modes_cmd = app.add_subcommand("modes", "natural modes of the case's catenary");
  add_case_options(*modes_cmd, modes.input, true);
  modes_cmd->add_flag("--json", modes.json, "print the modes as JSON only");
  modes_cmd->add_option("--shapes", modes.shapes_file, "write sampled mode shapes (all wires)")
      ->type_name("FILE.csv");
  modes_cmd->add_flag("--convergence", modes.convergence,
                      "compare the kept frequencies at M, 2M, 4M, 8M sine terms (modal)");
  modes_cmd->add_option("--max-hz", modes.max_hz, "FE: the modes up to this frequency (20)")
      ->type_name("F");
  modes_cmd
      ->add_option("--max-modes", modes.max_modes,
                   "FE: at most this many, the lowest (1000); the summary counts them all")
      ->type_name("N");

  StaticsOptions statics;
  CLI::App* statics_cmd = app.add_subcommand(
      "statics",
      "static design of an FE line: dropper lengths and forces, support and steady-arm "
      "reactions, wire heights, sag against the cable formula");
  add_case_options(*statics_cmd, statics.input, true);
  statics_cmd->add_flag("--json", statics.json, "print the statics as JSON only");
  statics_cmd
      ->add_option("--out", statics.out_dir,
                   "write droppers.csv, registrations.csv, supports.csv, sag.csv, heights.csv, "
                   "statics.json into DIR")
      ->type_name("DIR");
  statics_cmd->add_flag("--plot", statics.plot, "also write the statics figure into the --out DIR");

  SweepOptions sweep_opts;
  CLI::App* sweep_cmd =
      app.add_subcommand("sweep", "run a grid of cases over one or more case keys");
  add_case_options(*sweep_cmd, sweep_opts.input, false);
  sweep_cmd
      ->add_option("--vary", sweep_opts.vary,
                   "KEY=START:STOP:STEP (inclusive) or KEY=V1,V2,...; several make a grid, the "
                   "first varies slowest")
      ->type_name("KEY=VALUES")
      ->allow_extra_args(false);
  sweep_cmd
      ->add_option("--zip", sweep_opts.zip,
                   "KEY=VALUES KEY2=VALUES ...: keys stepped together (the same number of "
                   "values; value i with value i), one axis after the --vary axes")
      ->type_name("KEY=VALUES");
  sweep_cmd->add_option("-j,--jobs", sweep_opts.jobs, "worker threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  sweep_cmd
      ->add_option("--out", sweep_opts.out_dir,
                   "write sweep.csv and sweep.json into DIR (each finished point as it "
                   "completes in DIR/points/)")
      ->type_name("DIR");
  sweep_cmd
      ->add_option("--format", sweep_opts.format,
                   "with --out: csv (sweep.csv), mat (sweep.mat, MATLAB v7.3), hdf5 (sweep.h5), "
                   "comma-separated; sweep.json is always written")
      ->type_name("LIST")
      ->capture_default_str();
  sweep_cmd->add_flag("--resume", sweep_opts.resume,
                      "with --out: skip the points already finished in DIR/points/ (an "
                      "interrupted sweep of the same case and grid)");
  sweep_cmd->add_flag("--json", sweep_opts.json, "print the sweep as JSON only");
  sweep_cmd
      ->add_option("--spread", sweep_opts.spread,
                   "a swept key (a seed: Monte Carlo): print the spread of each statistic over "
                   "it per combination of the other keys; with --out also spread.csv")
      ->type_name("KEY");
  sweep_cmd->add_flag("--quiet,-q", sweep_opts.quiet, "no progress line");

  CaseOptions check;
  CLI::App* check_cmd = app.add_subcommand("check", "read and check a case without running it");
  add_case_options(*check_cmd, check, true);

  const std::function<int()> assess = add_assess_command(app);
  const std::function<int()> study = add_study_command(app);
  const std::function<int()> plot = add_plot_command(app);
  const std::function<int()> compare = add_compare_command(app);
  const std::function<int()> view = add_view_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    return error_exit(kExitInput, e.what());
  }

  try {
    if (*run_cmd) return command_run(run);
    if (*modes_cmd) return command_modes(modes);
    if (*statics_cmd) return command_statics(statics);
    if (*sweep_cmd) return command_sweep(sweep_opts);
    if (*check_cmd) return command_check(check);
    if (app.got_subcommand("assess")) return assess();
    if (app.got_subcommand("study")) return study();
    if (app.got_subcommand("plot")) return plot();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("view")) return view();
    return error_exit(kExitInput, "no command given");
  } catch (const InputError& e) {
    return error_exit(kExitInput, e.what());
  } catch (const SimulationError& e) {
    return error_exit(kExitSimulation, e.what());
  } catch (const std::exception& e) {
    return error_exit(kExitFailure, e.what());
  }
}
