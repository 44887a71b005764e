/// \file
/// The spec structs (case-file tables), Case and the case reader. The spec structs of the line,
/// the catenary and the pantographs are bound in bind_specs_*.cpp, files of their own so that
/// the build compiles them on several cores (in one file they were the module's longest compile,
/// 6.5 min under the sanitizers).

#include "spec_binding.hpp"

namespace pantosim::python {

namespace {

/// The top level of a case as a dict: Case.from_dict() and Case.to_dict(). The case reader's
/// own top level also has `include` and per-pantograph `file`, which only make sense on disk.
struct CaseDict {
  std::string description;
  CatenarySpec catenary;
  std::vector<PantographSpec> pantographs;
  RunConfig run;
};

template <class V>
void visit_fields(V& v, CaseDict& c) {
  v.field("description", c.description, "free text, ignored");
  v.table("catenary", c.catenary);
  v.tables("pantographs", c.pantographs);
  v.table("run", c.run);
}

Case case_from_dict(const py::handle& mapping) {
  CaseDict d;
  DictReader::read_table(mapping, "", d, true);
  if (d.pantographs.empty()) {
    throw InputError("pantographs", "", "a case needs at least one [[pantographs]] entry");
  }
  Case c;
  c.source = "<dict>";
  c.catenary = std::move(d.catenary);
  c.pantographs = std::move(d.pantographs);
  c.run = d.run;
  return c;
}

py::dict case_to_dict(const Case& c) {
  CaseDict d{{}, c.catenary, c.pantographs, c.run};
  py::dict out = DictWriter::to_dict(d, true);
  PyDict_DelItemString(out.ptr(), "description");
  return out;
}

}  // namespace

// ---- overrides from Python values ------------------------------------------------------------

std::string toml_value(py::handle value) {
  if (PyUnicode_Check(value.ptr())) return value.cast<std::string>();
  if (is_bool(value))
    return py::cast<bool>(py::bool_(py::reinterpret_borrow<py::object>(value))) ? "true" : "false";
  if (is_integer(value)) {
    return py::str(py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr())));
  }
  if (is_number(value)) {
    // repr() of a float is the shortest text that reads back to the same double, and TOML
    // reads inf, -inf, nan and exponents such as 1e-05 as Python writes them.
    return py::repr(py::float_(value.cast<double>()));
  }
  if (is_sequence(value)) {
    std::string out = "[";
    for (const auto& item : value) out += (out.size() > 1 ? ", " : "") + toml_value(item);
    return out + "]";
  }
  throw py::type_error("cannot write " + std::string(py::repr(value)) +
                       " as a TOML value; give a bool, int, float, str or a list of them");
}

std::vector<Override> to_overrides(py::handle overrides) {
  std::vector<Override> out;
  if (overrides.is_none()) return out;
  if (PyUnicode_Check(overrides.ptr())) return {parse_override(overrides.cast<std::string>())};
  if (is_mapping(overrides)) {
    for (const auto& item : py::reinterpret_borrow<py::object>(overrides).attr("items")()) {
      const py::tuple kv = py::reinterpret_borrow<py::tuple>(item);
      out.push_back(Override{py::str(kv[0]), toml_value(kv[1])});
    }
    return out;
  }
  for (const auto& item : py::reinterpret_borrow<py::iterable>(overrides)) {
    if (py::isinstance<Override>(item)) {
      out.push_back(item.cast<Override>());
    } else if (PyUnicode_Check(item.ptr())) {
      out.push_back(parse_override(item.cast<std::string>()));
    } else if ((PyTuple_Check(item.ptr()) || PyList_Check(item.ptr())) && py::len(item) == 2) {
      const py::sequence kv = py::reinterpret_borrow<py::sequence>(item);
      out.push_back(Override{py::str(kv[0]), toml_value(kv[1])});
    } else {
      throw py::type_error(
          "an override is an Override, a \"KEY=VALUE\" text or a (key, value) "
          "pair, not " +
          std::string(py::repr(item)));
    }
  }
  return out;
}

// ---- the bindings ---------------------------------------------------------------------------

void bind_specs(py::module_& m) {
  bind_line_specs(m);
  bind_line_spec_lists(m);
  bind_catenary_specs(m);
  bind_pantograph_specs(m);

  // Run.
  bind_spec<StatisticsWindow>(
      m, "StatisticsWindow",
      "Part of the run over which contact statistics are taken: by "
      "position (x_min, x_max) or by time (t_min, t_max), not both; "
      "unset (NaN) bounds mean the whole run.",
      PANTOSIM_MEMBER(StatisticsWindow, x_min), PANTOSIM_MEMBER(StatisticsWindow, x_max),
      PANTOSIM_MEMBER(StatisticsWindow, t_min), PANTOSIM_MEMBER(StatisticsWindow, t_max));
  bind_spec<IntegratorConfig>(m, "IntegratorConfig",
                              "The time integration of a run ([run.integrator]): \"rk4\" (modal), "
                              "\"hht\" or \"newmark\" (fe); empty = the method's default.",
                              PANTOSIM_MEMBER(IntegratorConfig, scheme),
                              PANTOSIM_MEMBER(IntegratorConfig, alpha),
                              PANTOSIM_MEMBER(IntegratorConfig, max_iterations));
  bind_spec<RunConfig>(
      m, "RunConfig",
      "How a coupled run is made ([run] of a case file): speed, travel, step, "
      "integrator, output, snapshots and the statistics window.",
      PANTOSIM_MEMBER(RunConfig, speed), PANTOSIM_MEMBER(RunConfig, start_position),
      PANTOSIM_MEMBER(RunConfig, end_position), PANTOSIM_MEMBER(RunConfig, time_step),
      PANTOSIM_MEMBER(RunConfig, output_interval), PANTOSIM_MEMBER(RunConfig, snapshot_times),
      PANTOSIM_MEMBER(RunConfig, snapshot_interval), PANTOSIM_MEMBER(RunConfig, snapshot_points),
      PANTOSIM_MEMBER(RunConfig, threads), PANTOSIM_MEMBER(RunConfig, integrator),
      PANTOSIM_MEMBER(RunConfig, window));

  // Every mismatch between the member lists above and visit_fields() (tests require none).
  py::list drift;
  for (const std::string& d : binding_drift()) drift.append(d);
  m.attr("_binding_drift") = drift;

  // ---- case files ----------------------------------------------------------------------------
  py::class_<SourceLocation>(m, "SourceLocation", "Where a case key was written.")
      .def(py::init<>())
      .def_readwrite("file", &SourceLocation::file,
                     "path as given, or \"<command line>\", "
                     "\"<built-in default>\"")
      .def_readwrite("line", &SourceLocation::line, "1-based; 0 = unknown")
      .def("__repr__", [](const SourceLocation& s) {
        return "SourceLocation(file=" + std::string(py::repr(py::str(s.file))) +
               ", line=" + std::to_string(s.line) + ")";
      });

  py::class_<Override>(m, "Override",
                       "One `--set KEY=VALUE` override; value is TOML value text (bare words are "
                       "strings).")
      .def(py::init([](std::string key, const py::object& value) {
             return Override{std::move(key), toml_value(value)};
           }),
           py::arg("key"), py::arg("value"),
           "key: dotted case key such as \"run.speed_kmh\"; value: TOML text, or a Python "
           "bool, int, float or list written as TOML.")
      .def_readwrite("key", &Override::key, "dotted key, e.g. \"run.speed_kmh\"")
      .def_readwrite("value", &Override::value, "TOML value text, e.g. \"225\"")
      .def("__repr__",
           [](const Override& o) {
             return "Override(" + std::string(py::repr(py::str(o.key))) + ", " +
                    std::string(py::repr(py::str(o.value))) + ")";
           })
      .def("__str__", [](const Override& o) { return o.key + "=" + o.value; })
      .def(
          "__eq__",
          [](const Override& a, const Override& b) { return a.key == b.key && a.value == b.value; },
          py::is_operator())
      .def(py::pickle([](const Override& o) { return py::make_tuple(o.key, o.value); },
                      [](const py::tuple& t) {
                        return Override{t[0].cast<std::string>(), t[1].cast<std::string>()};
                      }));
  m.def("parse_override", &parse_override, py::arg("text"),
        "Parse \"KEY=VALUE\"; raises InputError on a missing '=' or an empty key.");
  m.def(
      "toml_value", [](const py::object& v) { return toml_value(v); }, py::arg("value"),
      "The TOML value text of a Python bool, int, float, str (as given) or list, as "
      "overrides and sweeps write it.");

  py::class_<Case>(m, "Case",
                   "Everything one run needs: the catenary, the pantographs and the run. Read "
                   "with read_case(), parse_case() or default_case(), or build from specs or "
                   "from a dict (Case.from_dict).")
      .def(py::init([](const CatenarySpec& catenary, const std::vector<PantographSpec>& pantographs,
                       const RunConfig& run, std::string source) {
             Case c;
             c.source = std::move(source);
             c.catenary = catenary;
             c.pantographs = pantographs;
             c.run = run;
             return c;
           }),
           py::arg("catenary") = CatenarySpec{},
           py::arg("pantographs") = std::vector<PantographSpec>{}, py::arg("run") = RunConfig{},
           py::arg("source") = "<python>")
      .def_readwrite("source", &Case::source, "main case file path, or \"<built-in default>\"")
      .def_readwrite("catenary", &Case::catenary, "[catenary]")
      .def_readwrite("pantographs", &Case::pantographs, "[[pantographs]], at least one")
      .def_readwrite("run", &Case::run, "[run]")
      .def_readwrite("locations", &Case::locations,
                     "case key -> SourceLocation where it was written (a copy)")
      .def_readwrite("resolved_toml", &Case::resolved_toml,
                     "the merged case as TOML (includes and overrides applied); empty for a "
                     "case built in Python")
      .def_readwrite("overrides", &Case::overrides,
                     "the overrides applied by read_case()/load_case(), in order (a copy); the "
                     "JSON results record them")
      .def_static("from_dict", &case_from_dict, py::arg("d"),
                  "A case from a dict with the case-file tables catenary, pantographs (a list) "
                  "and run, keyed and in units as in case files. Raises InputError.")
      .def("to_dict", &case_to_dict, "The case as a dict keyed as in case files.")
      .def(
          "__eq__",
          [](const Case& a, const Case& b) {
            return Flattener::equal(CaseDict{{}, a.catenary, a.pantographs, a.run},
                                    CaseDict{{}, b.catenary, b.pantographs, b.run});
          },
          py::is_operator(),
          "True when the catenary, pantographs and run are equal (NaN equal to NaN); the "
          "source, locations and text are not compared.")
      .def("__copy__", [](const Case& c) { return Case(c); })
      .def(
          "__deepcopy__", [](const Case& c, const py::dict&) { return Case(c); }, py::arg("memo"))
      .def("__repr__", [](const Case& c) {
        return "<pantosim.Case " + std::string(py::repr(py::str(c.source))) + ": " +
               std::to_string(c.pantographs.size()) + " pantograph(s)>";
      });

  py::class_<CaseSource>(m, "CaseSource",
                         "A case file (or the built-in default) plus overrides: what a sweep "
                         "re-reads per point.")
      .def(py::init([](const py::object& file, const py::object& overrides) {
             CaseSource s;
             if (!file.is_none()) s.file = file.cast<std::filesystem::path>();
             s.overrides = to_overrides(overrides);
             return s;
           }),
           py::arg("file") = py::none(), py::arg("overrides") = py::none(),
           "file: case file path, or None for the built-in default case; overrides: see "
           "read_case().")
      .def_readwrite("file", &CaseSource::file, "case file; empty = the built-in default case")
      .def_readwrite("overrides", &CaseSource::overrides, "applied in order (a copy)")
      .def("__repr__",
           [](const CaseSource& s) {
             return "CaseSource(" + std::string(py::repr(py::str(s.file.string()))) + ", " +
                    std::string(py::repr(py::cast(s.overrides))) + ")";
           })
      .def(py::pickle(
          [](const CaseSource& s) { return py::make_tuple(s.file.string(), s.overrides); },
          [](const py::tuple& t) {
            return CaseSource{t[0].cast<std::string>(), t[1].cast<std::vector<Override>>()};
          }));

  m.def(
      "read_case",
      [](const std::filesystem::path& file, const py::object& overrides, bool require_pantographs) {
        return read_case(file, to_overrides(overrides), require_pantographs);
      },
      py::arg("file"), py::arg("overrides") = py::none(), py::arg("require_pantographs") = true,
      "Read a case file: includes merged, pantograph files expanded, overrides applied last, "
      "profile CSV files read in. overrides: dict {key: value}, or a list of \"KEY=VALUE\" "
      "texts, (key, value) pairs or Override objects. require_pantographs=False also reads a "
      "catenary file alone. Raises InputError with file and line.");
  m.def(
      "parse_case",
      [](const std::string& text, const std::string& source_name,
         const std::filesystem::path& base_dir, const py::object& overrides,
         bool require_pantographs) {
        return parse_case(text, source_name, base_dir, to_overrides(overrides),
                          require_pantographs);
      },
      py::arg("text"), py::arg("source_name") = "<text>", py::arg("base_dir") = ".",
      py::arg("overrides") = py::none(), py::arg("require_pantographs") = true,
      "Read a case from TOML text; source_name is used in messages, base_dir resolves "
      "includes and pantograph files.");
  m.def(
      "default_case",
      [](const py::object& overrides) { return default_case(to_overrides(overrides)); },
      py::arg("overrides") = py::none(),
      "The built-in default: thesis baseline copper catenary (Table 4.1), Prototype #1 "
      "(Table 4.2), 200 km/h, statistics over 0 <= x <= 200 m.");
  m.def(
      "load_case",
      [](const CaseSource& source, const py::object& extra) {
        return load_case(source, to_overrides(extra));
      },
      py::arg("source"), py::arg("extra") = py::none(),
      "read_case(source.file, overrides) or default_case(overrides), then `extra` on top.");
  m.def(
      "builtin_case_files",
      [] {
        py::list out;
        for (const BuiltinCaseFile& f : builtin_case_files()) {
          out.append(py::make_tuple(std::string(f.name), std::string(f.text)));
        }
        return out;
      },
      "The case files built into the library as (name, text) pairs; the default case first.");
}

}  // namespace pantosim::python
