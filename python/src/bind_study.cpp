/// \file
/// run_case(), sweeps, and the report texts of pantosim/report/writers.hpp (the same CSV and JSON
/// builders as the command line, so that Python writes the same files).

#include "bindings.hpp"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pantosim/analysis/standard_statistics.hpp"
#include "pantosim/report/compare.hpp"
#include "pantosim/report/data_files.hpp"
#include "pantosim/report/sweep_store.hpp"
#include "pantosim/report/writers.hpp"
#include "pantosim/study/assess.hpp"
#include "pantosim/study/run_case.hpp"
#include "pantosim/study/statics.hpp"
#include "pantosim/study/view.hpp"
#include "pantosim/task_team.hpp"

namespace pantosim::python {

namespace {

bool same_statistics(const std::vector<ContactStatistics>& a,
                     const std::vector<ContactStatistics>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!py::cast(a[i]).equal(py::cast(b[i]))) return false;
  }
  return true;
}

bool same_point(const SweepPoint& a, const SweepPoint& b) {
  if (a.error != b.error || a.overrides.size() != b.overrides.size()) return false;
  for (std::size_t i = 0; i < a.overrides.size(); ++i) {
    if (a.overrides[i].key != b.overrides[i].key || a.overrides[i].value != b.overrides[i].value) {
      return false;
    }
  }
  return same_statistics(a.statistics, b.statistics);
}

/// `formats` of the output functions: "csv,mat" or ["csv", "mat"] (parse_output_formats()).
OutputFormats to_formats(const py::handle& formats) {
  if (py::isinstance<py::str>(formats)) return parse_output_formats(formats.cast<std::string>());
  std::string text;
  for (const auto& f : py::reinterpret_borrow<py::iterable>(formats)) {
    if (!text.empty()) text += ",";
    text += py::str(f).cast<std::string>();
  }
  return parse_output_formats(text);
}

DataFormat to_data_format(const std::string& name) {
  if (name == "mat") return DataFormat::mat;
  if (name == "hdf5") return DataFormat::hdf5;
  throw InputError("format", name, "\"mat\" (MATLAB v7.3) or \"hdf5\"");
}

/// An output file's content: text as str, a binary file (results.mat, .h5) as bytes.
py::object file_content(const OutputFile& f) {
  PyObject* text =
      PyUnicode_DecodeUTF8(f.content.data(), static_cast<Py_ssize_t>(f.content.size()), "strict");
  if (text != nullptr) return py::reinterpret_steal<py::object>(text);
  PyErr_Clear();
  return py::bytes(f.content);
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<CaseResult>(m, "CaseResult", "Everything run_case() makes for one case.")
      .def_readonly("line", &CaseResult::line,
                    "the built catenary (CatenaryLine: modal modes or FE statics)")
      .def_property_readonly("model", &CaseResult::model,
                             py::return_value_policy::reference_internal,
                             "the checked line (CatenaryModel), whatever the method")
      .def_property_readonly("modes", &CaseResult::modes,
                             py::return_value_policy::reference_internal,
                             "kept modes (ModalBasis) of a modal line; None for an FE line")
      .def_readonly("simulation", &CaseResult::simulation,
                    "histories and snapshots (SimulationResult)")
      .def_readonly("statistics", &CaseResult::statistics,
                    "ContactStatistics per pantograph, over run.window (a list copy)")
      .def_readonly("strip_statistics", &CaseResult::strip_statistics,
                    "per pantograph with several strips, ContactStatistics per strip")
      .def_readonly("diagnostics", &CaseResult::diagnostics,
                    "the case's warnings (list of Diagnostic), found before the run")
      .def_readonly("run_statistics", &CaseResult::run_statistics,
                    "what the integrator did (RunStatistics)")
      .def_readonly("lateral", &CaseResult::lateral,
                    "per pantograph on a staggered line, StripLateral per strip")
      .def("__repr__", [](const CaseResult& r) {
        return "<pantosim.CaseResult " + r.line.method_name() + ", " +
               std::to_string(r.simulation.pantographs.size()) + " pantograph(s), " +
               std::to_string(r.simulation.num_steps) + " steps>";
      });
  m.def("build_case_line", &build_case_line, py::arg("case"),
        "The case's catenary built by its method (build_line()), errors located in the case "
        "file.",
        py::call_guard<py::gil_scoped_release>());

  py::class_<Diagnostic>(m, "Diagnostic",
                         "A warning about a valid input that is probably not what was meant "
                         "(pantosim: warning: FILE:LINE: KEY = VALUE: message).")
      .def_readonly("key", &Diagnostic::key, "dotted case key")
      .def_readonly("value", &Diagnostic::value, "the value as text")
      .def_readonly("message", &Diagnostic::message, "what is off and what would do")
      .def_readonly("file", &Diagnostic::file, "case file that wrote the key")
      .def_readonly("line", &Diagnostic::line, "1-based line; 0 = unknown")
      .def_property_readonly("text", &Diagnostic::text, "FILE:LINE: KEY = VALUE: message")
      .def("__str__", &Diagnostic::text)
      .def("__repr__",
           [](const Diagnostic& d) { return "<pantosim.Diagnostic " + d.text() + ">"; });

  m.def("case_diagnostics", &case_diagnostics, py::arg("case"), py::arg("line"),
        "The case's warnings on its built line, located in the case file.",
        py::call_guard<py::gil_scoped_release>());
  m.def("check_case", &check_case, py::arg("case"), py::arg("strict") = false,
        "Build and check everything a case names without running it (pantosim check) and "
        "return its warnings (a list of Diagnostic). Raises InputError located in the case "
        "file; strict=True raises the first warning as an InputError (--strict).",
        py::call_guard<py::gil_scoped_release>());
  m.def("view_snapshot_overrides", &view_snapshot_overrides, py::arg("case"),
        "The overrides that give a case without snapshots the frames of an animation "
        "(run.snapshot_interval_s, and run.snapshot_points for a line over 1 km), as "
        "`pantosim run --view` adds them; empty when the case asks for snapshots. Raises "
        "InputError located in the case file.");
  m.def(
      "run_case",
      [](const Case& c, const py::object& progress, const py::object& controllers, bool strict) {
        const ProgressCallback callback = progress_callback(progress);
        std::vector<std::unique_ptr<Controller>> owned;
        const std::vector<const Controller*> given = to_controllers(controllers, owned);
        py::gil_scoped_release release;
        return run_case(c, callback, given, strict);
      },
      py::arg("case"), py::arg("progress") = py::none(), py::arg("controllers") = py::none(),
      py::arg("strict") = false,
      "Run one case: model, modes, simulation, statistics (pantosim run). Raises InputError "
      "located in the case file, or SimulationError; the warnings are in "
      "CaseResult.diagnostics, and strict=True raises the first as an InputError before the "
      "run (--strict). Releases the GIL while it runs; progress(fraction) is called with the "
      "GIL held; Ctrl-C stops it.");

  // ---- sweeps --------------------------------------------------------------------------------
  py::class_<Vary>(m, "Vary", "One swept case key and its values (TOML value text each).")
      .def(py::init([](std::string key, const py::iterable& values, bool zip) {
             Vary v{std::move(key), {}, zip};
             for (const auto& value : values) v.values.push_back(toml_value(value));
             return v;
           }),
           py::arg("key"), py::arg("values"), py::arg("zip") = false,
           "values: TOML texts, or Python bools, ints, floats, lists written as TOML; zip: "
           "stepped together with the other zipped keys (--zip).")
      .def_readwrite("key", &Vary::key, "case key, e.g. \"run.speed_kmh\"")
      .def_readwrite("values", &Vary::values, "TOML value texts, e.g. [\"150\", \"175\"]")
      .def_readwrite("zip", &Vary::zip, "stepped together with the other zipped keys")
      .def(
          "__eq__",
          [](const Vary& a, const Vary& b) {
            return a.key == b.key && a.values == b.values && a.zip == b.zip;
          },
          py::is_operator())
      .def("__repr__",
           [](const Vary& v) {
             return "Vary(" + std::string(py::repr(py::str(v.key))) + ", " +
                    std::string(py::repr(py::cast(v.values))) + (v.zip ? ", zip=True)" : ")");
           })
      .def(py::pickle([](const Vary& v) { return py::make_tuple(v.key, v.values, v.zip); },
                      [](const py::tuple& t) {
                        return Vary{t[0].cast<std::string>(), t[1].cast<std::vector<std::string>>(),
                                    t.size() > 2 && t[2].cast<bool>()};
                      }));
  m.def(
      "sweep_grid",
      [](const std::vector<Vary>& vary) {
        std::vector<std::vector<std::pair<std::string, std::string>>> out;
        for (const std::vector<Override>& point : sweep_grid(vary)) {
          auto& row = out.emplace_back();
          for (const Override& o : point) row.emplace_back(o.key, o.value);
        }
        return out;
      },
      py::arg("vary"),
      "The (key, TOML value) overrides of every grid point, in the order sweep() runs them.");
  m.def("parse_vary", &parse_vary, py::arg("text"),
        "Parse \"KEY=START:STOP:STEP\" (inclusive) or \"KEY=V1,V2,...\" as `pantosim sweep "
        "--vary` does; raises InputError.");

  py::class_<SweepPoint>(m, "SweepPoint",
                         "One grid point of a sweep: its overrides and its statistics, or its "
                         "error.")
      .def(py::init([](std::vector<Override> overrides, std::vector<ContactStatistics> statistics,
                       std::string error) {
             return SweepPoint{std::move(overrides), std::move(statistics), std::move(error)};
           }),
           py::arg("overrides") = std::vector<Override>{},
           py::arg("statistics") = std::vector<ContactStatistics>{}, py::arg("error") = "")
      .def_readwrite("overrides", &SweepPoint::overrides, "one Override per Vary, in Vary order")
      .def_readwrite("statistics", &SweepPoint::statistics,
                     "ContactStatistics per pantograph; empty on error")
      .def_readwrite("error", &SweepPoint::error,
                     "message of the InputError/SimulationError, or \"\"")
      .def("__eq__", &same_point, py::is_operator())
      .def("__repr__",
           [](const SweepPoint& p) {
             std::string out = "SweepPoint(";
             for (const Override& o : p.overrides) out += o.key + "=" + o.value + " ";
             if (!p.error.empty())
               return out + "error=" + std::string(py::repr(py::str(p.error))) + ")";
             if (!p.statistics.empty()) {
               out += "max_n=" + std::string(py::repr(py::float_(p.statistics.front().max))) +
                      " min_n=" + std::string(py::repr(py::float_(p.statistics.front().min)));
             }
             return out + ")";
           })
      .def(py::pickle(
          [](const SweepPoint& p) { return py::make_tuple(p.overrides, p.statistics, p.error); },
          [](const py::tuple& t) {
            return SweepPoint{t[0].cast<std::vector<Override>>(),
                              t[1].cast<std::vector<ContactStatistics>>(),
                              t[2].cast<std::string>()};
          }));

  m.def(
      "sweep",
      [](const CaseSource& source, const std::vector<Vary>& vary, int threads,
         const py::object& progress) {
        const py::handle callback = progress;
        const std::function<void(int, int)> report = [callback](int done, int total) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!callback.is_none()) callback(done, total);
        };
        py::gil_scoped_release release;
        return sweep(source, vary, threads, report);
      },
      py::arg("source"), py::arg("vary"), py::arg("threads") = 0, py::arg("progress") = py::none(),
      "The library's sweep (pantosim sweep): the grid over `vary` (first slowest), each point "
      "re-read from `source` and run on `threads` workers (0 = all cores); a failed point "
      "carries its error. progress(done, total) is called with the GIL held.");
  m.def("available_cpus", &TaskTeam::available_cpus,
        "The CPUs this process may run on (its affinity set on Linux, at least 1): the workers "
        "of threads=0 / --jobs 0.");

  py::class_<SpreadStatistic>(m, "SpreadStatistic",
                              "One statistic's spread over the points of a group.")
      .def_readonly("name", &SpreadStatistic::name, "statistic (max_n, mean_n, ...)")
      .def_readonly("mean", &SpreadStatistic::mean)
      .def_readonly("std", &SpreadStatistic::std, "sample standard deviation")
      .def_readonly("min", &SpreadStatistic::min)
      .def_readonly("p05", &SpreadStatistic::p05)
      .def_readonly("median", &SpreadStatistic::median)
      .def_readonly("p95", &SpreadStatistic::p95)
      .def_readonly("max", &SpreadStatistic::max);
  py::class_<SweepSpread>(m, "SweepSpread",
                          "The spread of every statistic of one pantograph over one swept key, "
                          "for one combination of the other keys.")
      .def_readonly("group", &SweepSpread::group, "the other keys' values (Override list)")
      .def_readonly("pantograph", &SweepSpread::pantograph, "0-based")
      .def_readonly("num_points", &SweepSpread::num_points, "points that ran")
      .def_readonly("num_failed", &SweepSpread::num_failed, "points that failed")
      .def_readonly("statistics", &SweepSpread::statistics, "SpreadStatistic list");
  m.def("sweep_spread", &sweep_spread, py::arg("vary"), py::arg("points"), py::arg("key"),
        "The spread of every statistic over swept key `key` (pantosim sweep --spread).");
  m.def("spread_csv", &spread_csv, py::arg("vary"), py::arg("key"), py::arg("spreads"),
        "spread.csv text.");

  m.def("check_sweep", &check_sweep, py::arg("source"), py::arg("vary"),
        "Read every grid value's case once: raises InputError for a bad file, key or value "
        "before anything runs.");
  m.def(
      "run_stored_sweep",
      [](const CaseSource& source, const std::vector<Vary>& vary, const std::filesystem::path& dir,
         int threads, bool resume, const py::object& progress, const py::object& formats) {
        const py::handle callback = progress;
        StoredSweepOptions options;
        options.threads = threads;
        options.resume = resume;
        options.formats = to_formats(formats);
        options.progress = [callback](int done, int total) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!callback.is_none()) callback(done, total);
        };
        py::gil_scoped_release release;
        return run_stored_sweep(source, vary, dir, options);
      },
      py::arg("source"), py::arg("vary"), py::arg("dir"), py::arg("threads") = 0,
      py::arg("resume") = false, py::arg("progress") = py::none(), py::arg("formats") = "csv",
      "The library's sweep with its results in `dir` (pantosim sweep --out DIR [--resume] "
      "[--format LIST]): each finished point stored at once in DIR/points, then sweep.csv "
      "(and sweep.mat / sweep.h5 as `formats` asks) and sweep.json; with resume, the points "
      "already stored for this case and grid are not run again.");

  // ---- assessment (pantosim assess) ----------------------------------------------------------
  py::class_<ForceExtremum>(m, "ForceExtremum", "A value of the force with its time and place.")
      .def_readonly("value", &ForceExtremum::value, "N")
      .def_readonly("time", &ForceExtremum::time, "s")
      .def_readonly("position", &ForceExtremum::position, "m");
  py::class_<Separation>(m, "Separation", "One separation (loss of contact) and whether it arcs.")
      .def_readonly("start_time", &Separation::start_time, "s")
      .def_readonly("start_position", &Separation::start_position, "m")
      .def_readonly("duration", &Separation::duration, "s")
      .def_readonly("duration_in_window", &Separation::duration_in_window, "s")
      .def_readonly("arcing", &Separation::arcing, "duration >= the arc threshold");
  py::class_<StandardStatistics>(m, "StandardStatistics",
                                 "EN 50317-style statistics of one pantograph over the window "
                                 "(docs/statistics.md); the JSON of assessment_json() names "
                                 "every field with its unit.")
      .def_readonly("window_start_time", &StandardStatistics::window_start_time, "s")
      .def_readonly("window_end_time", &StandardStatistics::window_end_time, "s")
      .def_readonly("window_start_position", &StandardStatistics::window_start_position, "m")
      .def_readonly("window_end_position", &StandardStatistics::window_end_position, "m")
      .def_readonly("num_samples", &StandardStatistics::num_samples)
      .def_readonly("static_uplift", &StandardStatistics::static_uplift, "N")
      .def_readonly("mean", &StandardStatistics::mean, "N, Fm of the filtered force")
      .def_readonly("std", &StandardStatistics::std, "N, sigma of the filtered force")
      .def_readonly("statistical_max", &StandardStatistics::statistical_max, "N, Fm + 3 sigma")
      .def_readonly("statistical_min", &StandardStatistics::statistical_min, "N, Fm - 3 sigma")
      .def_readonly("max_filtered", &StandardStatistics::max_filtered)
      .def_readonly("min_filtered", &StandardStatistics::min_filtered)
      .def_readonly("mean_raw", &StandardStatistics::mean_raw, "N")
      .def_readonly("std_raw", &StandardStatistics::std_raw, "N")
      .def_readonly("max_raw", &StandardStatistics::max_raw)
      .def_readonly("min_raw", &StandardStatistics::min_raw)
      .def_readonly("max_support_uplift", &StandardStatistics::max_support_uplift, "m")
      .def_readonly("loss_of_contact_percent", &StandardStatistics::loss_of_contact_percent, "%")
      .def_readonly("separations", &StandardStatistics::separations)
      .def_readonly("nq_percent", &StandardStatistics::nq_percent, "%");
  py::class_<Criterion>(m, "Criterion", "One acceptance criterion of the verdict.")
      .def_readonly("id", &Criterion::id)
      .def_readonly("name", &Criterion::name)
      .def_readonly("value", &Criterion::value)
      .def_readonly("lower", &Criterion::lower)
      .def_readonly("upper", &Criterion::upper)
      .def_readonly("unit", &Criterion::unit)
      .def_readonly("grade", &Criterion::grade,
                    "source grade of the limit (docs/sources.md#grades)")
      .def_readonly("passed", &Criterion::pass);
  py::class_<Verdict>(m, "Verdict", "An EN 50367-style verdict on one pantograph's run.")
      .def_readonly("target_mean_force", &Verdict::target_mean_force, "N, 0.00097 v^2 + 70")
      .def_readonly("mean_force_deviation", &Verdict::mean_force_deviation, "fraction")
      .def_readonly("criteria", &Verdict::criteria)
      .def_readonly("passed", &Verdict::pass);
  py::class_<PantographAssessment>(m, "PantographAssessment",
                                   "One pantograph's statistics and verdict.")
      .def_readonly("name", &PantographAssessment::name)
      .def_readonly("statistics", &PantographAssessment::statistics)
      .def_readonly("verdict", &PantographAssessment::verdict);
  py::class_<Assessment>(m, "Assessment", "The assessment of one run (pantosim assess).")
      .def_readonly("speed", &Assessment::speed, "m/s")
      .def_readonly("window", &Assessment::window, "the StatisticsWindow used")
      .def_readonly("window_from_case", &Assessment::window_from_case,
                    "the case's run.window (else the central spans)")
      .def_readonly("num_edge_spans", &Assessment::num_edge_spans)
      .def_readonly("pantographs", &Assessment::pantographs)
      .def_readonly("passed", &Assessment::pass, "every pantograph's verdict passes")
      .def_readonly("diagnostics", &Assessment::diagnostics, "the case's warnings");
  m.def(
      "assess",
      [](const Case& c, double cutoff_hz, int filter_order, double arc_ms, int edge_spans,
         double force_tolerance_percent, const py::object& progress, bool strict) {
        AssessConfig config;
        config.statistics.filter.cutoff_hz = cutoff_hz;
        config.statistics.filter.order = filter_order;
        config.statistics.arc_threshold = 1e-3 * arc_ms;
        config.statistics.num_edge_spans = edge_spans;
        config.limits.mean_force_tolerance = 1e-2 * force_tolerance_percent;
        const ProgressCallback callback = progress_callback(progress);
        py::gil_scoped_release release;
        return assess_case(c, config, callback, strict);
      },
      py::arg("case"), py::arg("cutoff_hz") = LowPassOptions{}.cutoff_hz,
      py::arg("filter_order") = LowPassOptions{}.order,
      py::arg("arc_ms") = 1e3 * StandardOptions{}.arc_threshold,
      py::arg("edge_spans") = StandardOptions{}.num_edge_spans,
      py::arg("force_tolerance_percent") = 100.0 * AssessOptions{}.mean_force_tolerance,
      py::arg("progress") = py::none(), py::arg("strict") = false,
      "Run a case and judge every pantograph by the standard statistics and the EN 50367-style "
      "criteria, as `pantosim assess` (its options by the same names). Returns an Assessment.");
  m.def(
      "assess_result",
      [](const Case& c, const CaseResult& result, double cutoff_hz, int filter_order, double arc_ms,
         int edge_spans, double force_tolerance_percent) {
        AssessConfig config;
        config.statistics.filter.cutoff_hz = cutoff_hz;
        config.statistics.filter.order = filter_order;
        config.statistics.arc_threshold = 1e-3 * arc_ms;
        config.statistics.num_edge_spans = edge_spans;
        config.limits.mean_force_tolerance = 1e-2 * force_tolerance_percent;
        return assess_result(c, result, config);
      },
      py::arg("case"), py::arg("result"), py::arg("cutoff_hz") = LowPassOptions{}.cutoff_hz,
      py::arg("filter_order") = LowPassOptions{}.order,
      py::arg("arc_ms") = 1e3 * StandardOptions{}.arc_threshold,
      py::arg("edge_spans") = StandardOptions{}.num_edge_spans,
      py::arg("force_tolerance_percent") = 100.0 * AssessOptions{}.mean_force_tolerance,
      "assess() of a finished run_case() of the same case (no second run): what `pantosim "
      "assess --out DIR` writes with write_run_outputs(..., assessment=...).");
  m.def("assessment_json", &assessment_json, py::arg("case"), py::arg("assessment"),
        "The JSON text of `pantosim assess --json`.");

  // ---- report texts and files ------------------------------------------------------------------
  py::class_<StripLateral>(m, "StripLateral",
                           "Where the contact ran across one strip (staggered line).")
      .def_readonly("name", &StripLateral::name, "strip name (\"\" for one strip)")
      .def_readonly("min", &StripLateral::min, "m, lowest lateral contact position")
      .def_readonly("max", &StripLateral::max, "m, highest")
      .def_property_readonly("range", &StripLateral::range, "m, max - min")
      .def_readonly("working_width", &StripLateral::working_width, "m (0 = not given)")
      .def_readonly("within_width", &StripLateral::within_width, "stayed within +-working_width/2")
      .def_readonly("outside_time", &StripLateral::outside_time, "s in contact outside it")
      .def_readonly("edges", &StripLateral::edges, "m, histogram bin edges across the strip")
      .def_readonly("work", &StripLateral::work, "N m per bin: sum of F v dt (wear)")
      .def_readonly("contact_time", &StripLateral::contact_time, "s per bin");
  m.def("lateral_statistics", &lateral_statistics, py::arg("history"), py::arg("speed"),
        py::arg("window"), py::arg("bins") = 20,
        "Lateral contact of each strip of a history on a staggered line (speed in m/s).");

  py::class_<StaticsDropper>(m, "StaticsDropper", "One dropper at static equilibrium.")
      .def_readonly("position", &StaticsDropper::position, "m")
      .def_readonly("upper_wire", &StaticsDropper::upper_wire, "name")
      .def_readonly("lower_wire", &StaticsDropper::lower_wire, "name")
      .def_readonly("length", &StaticsDropper::length, "m, static length")
      .def_readonly("unstretched_length", &StaticsDropper::unstretched_length, "m, cut length")
      .def_readonly("force", &StaticsDropper::force, "N")
      .def_readonly("stiffness", &StaticsDropper::stiffness, "N/m")
      .def_readonly("mass", &StaticsDropper::mass, "kg")
      .def_readonly("taut", &StaticsDropper::taut, "in tension");
  py::class_<StaticsRegistration>(m, "StaticsRegistration", "One steady arm at static equilibrium.")
      .def_readonly("position", &StaticsRegistration::position, "m")
      .def_readonly("wire", &StaticsRegistration::wire, "name")
      .def_readonly("model", &StaticsRegistration::model, "\"arm\" or \"spring\"")
      .def_readonly("held", &StaticsRegistration::held, "held at the design height")
      .def_readonly("reaction", &StaticsRegistration::reaction, "N, upward on the wire")
      .def_readonly("angle", &StaticsRegistration::angle, "rad below the horizontal")
      .def_readonly("pull_off", &StaticsRegistration::pull_off, "N")
      .def_readonly("stiffness", &StaticsRegistration::stiffness, "N/m")
      .def_readonly("mass", &StaticsRegistration::mass, "kg at the wire")
      .def_readonly("height", &StaticsRegistration::height, "m");
  py::class_<StaticsSupport>(m, "StaticsSupport", "One support spring.")
      .def_readonly("position", &StaticsSupport::position, "m")
      .def_readonly("wire", &StaticsSupport::wire, "name")
      .def_readonly("stiffness", &StaticsSupport::stiffness, "N/m")
      .def_readonly("reaction", &StaticsSupport::reaction, "N, upward on the wire");
  py::class_<StaticsSag>(m, "StaticsSag", "A hung wire's sag over one span vs the cable formula.")
      .def_readonly("wire", &StaticsSag::wire, "name")
      .def_readonly("span", &StaticsSag::span, "1-based")
      .def_readonly("sag", &StaticsSag::sag, "m, FE")
      .def_readonly("cable_sag", &StaticsSag::cable_sag, "m, q L^2 / (8 T)")
      .def_readonly("load", &StaticsSag::load, "N/m, q");
  py::class_<LineStatics>(m, "LineStatics", "The static design of an FE line (pantosim statics).")
      .def_readonly("source", &LineStatics::source, "case file")
      .def_readonly("catenary", &LineStatics::catenary, "catenary name")
      .def_readonly("wires", &LineStatics::wires, "wire names")
      .def_readonly("contact_wires", &LineStatics::contact_wires, "wires the pantographs touch")
      .def_readonly("droppers", &LineStatics::droppers, "StaticsDropper list")
      .def_readonly("registrations", &LineStatics::registrations, "StaticsRegistration list")
      .def_readonly("supports", &LineStatics::supports, "StaticsSupport list")
      .def_readonly("sags", &LineStatics::sags, "StaticsSag list")
      .def_readonly("node_wire", &LineStatics::node_wire, "wire index of each node")
      .def_readonly("node_x", &LineStatics::node_x, "m")
      .def_readonly("node_design", &LineStatics::node_design, "m, design height")
      .def_readonly("node_static", &LineStatics::node_static, "m, static height")
      .def_readonly("profile_error", &LineStatics::profile_error, "m")
      .def_readonly("num_slack", &LineStatics::num_slack, "slack droppers")
      .def_readonly("iterations", &LineStatics::iterations, "static solve iterations");
  m.def("line_statics", &line_statics, py::arg("line"), py::arg("source") = "",
        "The static design of an FE line.");
  m.def("case_statics", &case_statics, py::arg("case"),
        "The static design of a case's FE line (pantosim statics), errors located in the file.",
        py::call_guard<py::gil_scoped_release>());
  m.def("statics_json", &statics_json, py::arg("statics"), "statics.json text.");
  m.def("statics_output_files", &statics_output_files, py::arg("statics"),
        "The files of pantosim statics --out DIR.");
  m.def("fe_modes_json", &fe_modes_json, py::arg("modes"), "FE modes as JSON text.");
  m.def("fe_mode_shapes_csv", &fe_mode_shapes_csv, py::arg("model"), py::arg("modes"),
        "FE mode shapes CSV text.");

  py::class_<OutputFile>(m, "OutputFile", "One output file held in memory until it is written.")
      .def(py::init([](std::string name, std::string content) {
             return OutputFile{std::move(name), std::move(content)};
           }),
           py::arg("name"), py::arg("content"))
      .def(py::init([](std::string name, const py::bytes& content) {
             return OutputFile{std::move(name), std::string(content)};
           }),
           py::arg("name"), py::arg("content"))
      .def_readwrite("name", &OutputFile::name, "file name inside the output directory")
      .def_property(
          "content", &file_content,
          [](OutputFile& f, const py::object& v) {
            f.content = py::isinstance<py::bytes>(v) ? std::string(v.cast<py::bytes>())
                                                     : v.cast<std::string>();
          },
          "the whole file: str for a text (CSV, JSON, TOML), bytes for a binary file "
          "(results.mat, results.h5)")
      .def("__repr__", [](const OutputFile& f) {
        return "<pantosim.OutputFile " + f.name + ": " + std::to_string(f.content.size()) +
               " bytes>";
      });
  m.def(
      "write_file_atomic",
      [](const std::filesystem::path& path, const py::object& content) {
        const std::string bytes = py::isinstance<py::bytes>(content)
                                      ? std::string(content.cast<py::bytes>())
                                      : content.cast<std::string>();
        write_file_atomic(path, bytes);
      },
      py::arg("path"), py::arg("content"),
      "Write `content` (str or bytes) to `path` atomically (temporary file, fsync, rename).");
  m.def("write_output_files", &write_output_files, py::arg("dir"), py::arg("files"),
        "Create `dir` if needed and write each OutputFile atomically, in order.");
  m.def(
      "run_output_files",
      [](const Case& c, const CaseResult& r, const py::object& formats) {
        return run_output_files(c, r, to_formats(formats));
      },
      py::arg("case"), py::arg("result"), py::arg("formats") = "csv",
      "The files of `pantosim run --out DIR [--format LIST]`: history.csv, snapshots.csv, "
      "modes.csv and modes-shapes.csv (modal) or statics.csv (fe) with \"csv\"; results.mat "
      "with \"mat\", results.h5 with \"hdf5\"; case.toml; summary.json (last). formats: "
      "\"csv,mat\" or a list.");
  m.def(
      "assess_output_files",
      [](const Case& c, const CaseResult& r, const Assessment& a, const py::object& formats) {
        return assess_output_files(c, r, a, to_formats(formats));
      },
      py::arg("case"), py::arg("result"), py::arg("assessment"), py::arg("formats") = "csv",
      "The files of `pantosim assess --out DIR`: those of run_output_files() and "
      "assessment.json before summary.json.");
  m.def(
      "sweep_output_files",
      [](const CaseSource& source, const std::vector<Vary>& vary,
         const std::vector<SweepPoint>& points, const py::object& formats) {
        return sweep_output_files(source, vary, points, to_formats(formats));
      },
      py::arg("source"), py::arg("vary"), py::arg("points"), py::arg("formats") = "csv",
      "The files of `pantosim sweep --out DIR [--format LIST]`: sweep.csv, sweep.mat / sweep.h5 "
      "as asked, sweep.json.");
  m.def(
      "run_data_file",
      [](const Case& c, const CaseResult& r, const std::string& format,
         const std::optional<Assessment>& assessment) {
        const DataFormat f = to_data_format(format);
        std::string bytes;
        {
          py::gil_scoped_release release;
          bytes = assessment ? run_data_file(c, r, *assessment, f) : run_data_file(c, r, f);
        }
        return py::bytes(bytes);
      },
      py::arg("case"), py::arg("result"), py::arg("format") = "mat",
      py::arg("assessment") = py::none(),
      "The bytes of results.mat (format=\"mat\", MATLAB v7.3) or results.h5 (\"hdf5\") of a run "
      "(docs/data-files.md); with an Assessment, each pantograph's standard statistics too.");
  m.def(
      "sweep_data_file",
      [](const CaseSource& source, const std::vector<Vary>& vary,
         const std::vector<SweepPoint>& points, const std::string& format) {
        return py::bytes(sweep_data_file(source, vary, points, to_data_format(format)));
      },
      py::arg("source"), py::arg("vary"), py::arg("points"), py::arg("format") = "mat",
      "The bytes of sweep.mat or sweep.h5 (docs/data-files.md).");
  m.def("statics_csv", &statics_csv, py::arg("result"),
        "statics.csv text of an FE run (the static height of every wire); \"\" for a modal run.");
  m.def(
      "filtered_contact_force",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& time,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& force,
         double cutoff_hz, int filter_order) {
        StandardOptions options;
        options.filter.cutoff_hz = cutoff_hz;
        options.filter.order = filter_order;
        const std::vector<double> out = filtered_contact_force(
            std::span<const double>(time.data(), static_cast<std::size_t>(time.size())),
            std::span<const double>(force.data(), static_cast<std::size_t>(force.size())), options);
        return py::array_t<double>(static_cast<py::ssize_t>(out.size()), out.data());
      },
      py::arg("time"), py::arg("force"), py::arg("cutoff_hz") = LowPassOptions{}.cutoff_hz,
      py::arg("filter_order") = LowPassOptions{}.order,
      "The contact force (N) low-pass filtered as the standard statistics filter it (zero-phase "
      "Butterworth over the whole history, 0-20 Hz by default; docs/statistics.md), for a "
      "uniformly sampled time (s). Raises InputError (\"history.time\", \"filter.*\", "
      "\"run.output_interval_s\").");
  m.def("history_csv", &history_csv, py::arg("result"), "history.csv text of a SimulationResult.");
  m.def("snapshots_csv", &snapshots_csv, py::arg("result"), "snapshots.csv text.");
  m.def("modes_csv", &modes_csv, py::arg("modes"), "modes.csv text.");
  m.def("mode_shapes_csv", &mode_shapes_csv, py::arg("model"), py::arg("modes"),
        "modes-shapes.csv text.");
  m.def("sweep_csv", &sweep_csv, py::arg("vary"), py::arg("points"), "sweep.csv text.");
  m.def("summary_json", &summary_json, py::arg("case"), py::arg("result"),
        "The JSON text that `pantosim run --json` prints and summary.json holds.");
  m.def("modes_json", &modes_json, py::arg("case"), py::arg("modes"),
        py::arg("refinements") = std::vector<ModalBasis>{}, py::arg("diagnostics") = Diagnostics{},
        "The JSON text of `pantosim modes --json` for the case's modes.");
  m.def("sweep_json", &sweep_json, py::arg("source"), py::arg("vary"), py::arg("points"),
        "The JSON text of `pantosim sweep --json` and sweep.json.");

  // ---- comparing result folders (pantosim compare) -------------------------------------------
  py::class_<CompareTolerance>(m, "CompareTolerance",
                               "How far a statistic may move: |b - a| <= max(relative |a|, "
                               "absolute), per statistic or by default.")
      .def(py::init([](double relative, double absolute, std::map<std::string, double> rel_by,
                       std::map<std::string, double> abs_by) {
             return CompareTolerance{relative, absolute, std::move(rel_by), std::move(abs_by)};
           }),
           py::arg("relative") = 0.0, py::arg("absolute") = 0.0,
           py::arg("relative_by_statistic") = std::map<std::string, double>{},
           py::arg("absolute_by_statistic") = std::map<std::string, double>{})
      .def_readwrite("relative", &CompareTolerance::relative, "fraction of |reference|")
      .def_readwrite("absolute", &CompareTolerance::absolute, "in the statistic's unit")
      .def_readwrite("relative_by_statistic", &CompareTolerance::relative_by_statistic)
      .def_readwrite("absolute_by_statistic", &CompareTolerance::absolute_by_statistic);
  m.def("parse_compare_tolerance", &parse_compare_tolerance, py::arg("relative"),
        py::arg("absolute") = std::vector<std::string>{},
        "A CompareTolerance from --tolerance texts (\"0.01\", \"max_n=0.02\") and "
        "--abs-tolerance texts (\"0.5\", \"loss_fraction=0.001\"). Raises InputError.");
  m.def("compared_statistics", &compared_statistics, py::arg("kind") = "run",
        "(name, unit) of every statistic compare_results() compares for \"run\" or \"sweep\" "
        "folders.");
  py::class_<ComparedStatistic>(m, "ComparedStatistic", "One statistic in every folder.")
      .def_readonly("name", &ComparedStatistic::name)
      .def_readonly("unit", &ComparedStatistic::unit)
      .def_readonly("values", &ComparedStatistic::values, "one per folder (NaN: missing)")
      .def_readonly("difference", &ComparedStatistic::difference, "value - reference")
      .def_readonly("relative_difference", &ComparedStatistic::relative_difference,
                    "difference / |reference|")
      .def_readonly("allowed", &ComparedStatistic::allowed, "largest change allowed; NaN unchecked")
      .def_readonly("within", &ComparedStatistic::within, "per folder, within the tolerance");
  py::class_<ComparedGroup>(m, "ComparedGroup", "One pantograph (runs) or grid point (sweeps).")
      .def_readonly("name", &ComparedGroup::name)
      .def_readonly("labels", &ComparedGroup::labels)
      .def_readonly("statistics", &ComparedGroup::statistics);
  py::class_<ComparedFolder>(m, "ComparedFolder", "What made one folder, from its JSON.")
      .def_readonly("directory", &ComparedFolder::directory)
      .def_readonly("case_source", &ComparedFolder::case_source)
      .def_readonly("overrides", &ComparedFolder::overrides)
      .def_readonly("pantosim_version", &ComparedFolder::pantosim_version)
      .def_readonly("assessed", &ComparedFolder::assessed);
  py::class_<Comparison>(m, "Comparison", "The comparison of folders[1:] with folders[0].")
      .def_readonly("kind", &Comparison::kind, "\"run\" or \"sweep\"")
      .def_readonly("folders", &Comparison::folders)
      .def_readonly("groups", &Comparison::groups)
      .def_readonly("checked", &Comparison::checked, "a tolerance was given")
      .def_readonly("tolerance", &Comparison::tolerance)
      .def_readonly("num_exceeded", &Comparison::num_exceeded)
      .def_readonly("passed", &Comparison::passed)
      .def("to_json", &comparison_json, "The text of `pantosim compare --json`.")
      .def("__repr__", [](const Comparison& c) {
        return "<pantosim.Comparison " + c.kind + ", " + std::to_string(c.folders.size()) +
               " folders, " +
               (c.checked ? (c.passed ? std::string("passed") : std::string("FAILED"))
                          : std::string("unchecked")) +
               ">";
      });
  m.def("compare_results", &compare_results, py::arg("folders"), py::arg("tolerance") = py::none(),
        "The library's comparison of result folders (pantosim compare): folders[0] is the "
        "reference. Raises InputError for a folder that is not a complete results folder or a "
        "bad tolerance.");
  m.def("comparison_json", &comparison_json, py::arg("comparison"),
        "The JSON text of `pantosim compare --json`.");
}

}  // namespace pantosim::python
