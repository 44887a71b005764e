/// \file
/// run_case(), sweeps, and the report texts of pantosim/io/writers.hpp (the same CSV and JSON
/// builders as the command line, so that Python writes the same files).

#include "bindings.hpp"

#include "pantosim/io/writers.hpp"
#include "pantosim/study/run_case.hpp"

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

}  // namespace

void bind_study(py::module_& m) {
  py::class_<CaseResult>(m, "CaseResult", "Everything run_case() makes for one case.")
      .def_readonly("model", &CaseResult::model, "compiled catenary (CatenaryModel)")
      .def_readonly("modes", &CaseResult::modes, "kept modes (ModalBasis)")
      .def_readonly("simulation", &CaseResult::simulation, "histories and snapshots (SimulationResult)")
      .def_readonly("statistics", &CaseResult::statistics,
                    "ContactStatistics per pantograph, over run.window (a list copy)")
      .def("__repr__", [](const CaseResult& r) {
        return "<pantosim.CaseResult " + std::to_string(r.modes.num_modes()) + " modes, " +
               std::to_string(r.simulation.pantographs.size()) + " pantograph(s), " +
               std::to_string(r.simulation.num_steps) + " steps>";
      });

  m.def("check_case", &check_case, py::arg("case"),
        "Build and check everything a case names without running it (pantosim check). Raises "
        "InputError located in the case file.",
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "run_case",
      [](const Case& c, const py::object& progress) {
        const ProgressCallback callback = progress_callback(progress);
        py::gil_scoped_release release;
        return run_case(c, callback);
      },
      py::arg("case"), py::arg("progress") = py::none(),
      "Run one case: model, modes, simulation, statistics (pantosim run). Raises InputError "
      "located in the case file, or SimulationError. Releases the GIL while it runs; "
      "progress(fraction) is called with the GIL held; Ctrl-C stops it.");

  // ---- sweeps --------------------------------------------------------------------------------
  py::class_<Vary>(m, "Vary", "One swept case key and its values (TOML value text each).")
      .def(py::init([](std::string key, const py::iterable& values) {
             Vary v{std::move(key), {}};
             for (const auto& value : values) v.values.push_back(toml_value(value));
             return v;
           }),
           py::arg("key"), py::arg("values"),
           "values: TOML texts, or Python bools, ints, floats, lists written as TOML.")
      .def_readwrite("key", &Vary::key, "case key, e.g. \"run.speed_kmh\"")
      .def_readwrite("values", &Vary::values, "TOML value texts, e.g. [\"150\", \"175\"]")
      .def("__eq__", [](const Vary& a, const Vary& b) { return a.key == b.key && a.values == b.values; },
           py::is_operator())
      .def("__repr__", [](const Vary& v) {
        return "Vary(" + std::string(py::repr(py::str(v.key))) + ", " +
               std::string(py::repr(py::cast(v.values))) + ")";
      })
      .def(py::pickle([](const Vary& v) { return py::make_tuple(v.key, v.values); },
                      [](const py::tuple& t) {
                        return Vary{t[0].cast<std::string>(), t[1].cast<std::vector<std::string>>()};
                      }));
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
      .def("__repr__", [](const SweepPoint& p) {
        std::string out = "SweepPoint(";
        for (const Override& o : p.overrides) out += o.key + "=" + o.value + " ";
        if (!p.error.empty()) return out + "error=" + std::string(py::repr(py::str(p.error))) + ")";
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
                              t[1].cast<std::vector<ContactStatistics>>(), t[2].cast<std::string>()};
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

  // ---- report texts and files ------------------------------------------------------------------
  py::class_<OutputFile>(m, "OutputFile", "One output file held in memory until it is written.")
      .def(py::init([](std::string name, std::string content) {
             return OutputFile{std::move(name), std::move(content)};
           }),
           py::arg("name"), py::arg("content"))
      .def_readwrite("name", &OutputFile::name, "file name inside the output directory")
      .def_readwrite("content", &OutputFile::content, "the whole text")
      .def("__repr__", [](const OutputFile& f) {
        return "<pantosim.OutputFile " + f.name + ": " + std::to_string(f.content.size()) + " bytes>";
      });
  m.def("write_file_atomic", &write_file_atomic, py::arg("path"), py::arg("content"),
        "Write `content` to `path` atomically (temporary file, fsync, rename).");
  m.def("write_output_files", &write_output_files, py::arg("dir"), py::arg("files"),
        "Create `dir` if needed and write each OutputFile atomically, in order.");
  m.def("run_output_files", &run_output_files, py::arg("case"), py::arg("result"),
        "The files of `pantosim run --out DIR`: history.csv, snapshots.csv, modes.csv, "
        "modes-shapes.csv, case.toml, summary.json (last).");
  m.def("sweep_output_files", &sweep_output_files, py::arg("source"), py::arg("vary"),
        py::arg("points"), "The files of `pantosim sweep --out DIR`: sweep.csv, sweep.json.");
  m.def("history_csv", &history_csv, py::arg("result"), "history.csv text of a SimulationResult.");
  m.def("snapshots_csv", &snapshots_csv, py::arg("result"), "snapshots.csv text.");
  m.def("modes_csv", &modes_csv, py::arg("modes"), "modes.csv text.");
  m.def("mode_shapes_csv", &mode_shapes_csv, py::arg("model"), py::arg("modes"),
        "modes-shapes.csv text.");
  m.def("sweep_csv", &sweep_csv, py::arg("vary"), py::arg("points"), "sweep.csv text.");
  m.def("summary_json", &summary_json, py::arg("case"), py::arg("result"),
        "The JSON text that `pantosim run --json` prints and summary.json holds.");
  m.def("modes_json", &modes_json, py::arg("modes"),
        py::arg("refinements") = std::vector<ModalBasis>{},
        "The JSON text of `pantosim modes --json`.");
  m.def("sweep_json", &sweep_json, py::arg("source"), py::arg("vary"), py::arg("points"),
        "The JSON text of `pantosim sweep --json` and sweep.json.");
}

}  // namespace pantosim::python
