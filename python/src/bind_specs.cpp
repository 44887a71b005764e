/// \file
/// The spec structs (case-file tables), Case and the case reader.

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
  // Catenary.
  bind_spec<Placement>(
      m, "Placement",
      "Where a family of point elements (supports, droppers, point masses) sits "
      "along the line; exactly one of the four ways is used.",
      PANTOSIM_MEMBER(Placement, span_boundaries), PANTOSIM_MEMBER(Placement, per_span),
      PANTOSIM_MEMBER(Placement, span_offsets), PANTOSIM_MEMBER(Placement, positions));
  bind_spec<WireSpec>(
      m, "WireSpec",
      "One wire, pinned at x = 0 and x = L, constant tension, uniform density "
      "(thesis A.2).",
      PANTOSIM_MEMBER(WireSpec, name), PANTOSIM_MEMBER(WireSpec, tension),
      PANTOSIM_MEMBER(WireSpec, linear_density), PANTOSIM_MEMBER(WireSpec, bending_stiffness),
      PANTOSIM_MEMBER(WireSpec, start), PANTOSIM_MEMBER(WireSpec, end),
      PANTOSIM_MEMBER(WireSpec, height), PANTOSIM_MEMBER(WireSpec, contact),
      PANTOSIM_MEMBER(WireSpec, profile_positions), PANTOSIM_MEMBER(WireSpec, profile_heights),
      PANTOSIM_MEMBER(WireSpec, start_condition), PANTOSIM_MEMBER(WireSpec, end_condition),
      PANTOSIM_MEMBER(WireSpec, start_attached_to), PANTOSIM_MEMBER(WireSpec, end_attached_to));
  bind_spec<SupportSpec>(m, "SupportSpec",
                         "Springs from a wire to ground (towers, registration arms): thesis "
                         "S_j, eq. A.42. Default placement: the interior span boundaries.",
                         PANTOSIM_MEMBER(SupportSpec, wire),
                         PANTOSIM_MEMBER(SupportSpec, stiffness),
                         PANTOSIM_MEMBER(SupportSpec, placement));
  bind_spec<DropperSpec>(
      m, "DropperSpec", "Springs between two wires (droppers): thesis K_j, eq. A.40.",
      PANTOSIM_MEMBER(DropperSpec, upper_wire), PANTOSIM_MEMBER(DropperSpec, lower_wire),
      PANTOSIM_MEMBER(DropperSpec, stiffness), PANTOSIM_MEMBER(DropperSpec, placement),
      PANTOSIM_MEMBER(DropperSpec, slack), PANTOSIM_MEMBER(DropperSpec, compression_stiffness),
      PANTOSIM_MEMBER(DropperSpec, axial_stiffness), PANTOSIM_MEMBER(DropperSpec, linear_density));
  bind_spec<PointMassSpec>(m, "PointMassSpec", "Point masses on a wire (clamps, steady arms).",
                           PANTOSIM_MEMBER(PointMassSpec, wire),
                           PANTOSIM_MEMBER(PointMassSpec, mass),
                           PANTOSIM_MEMBER(PointMassSpec, placement));
  bind_spec<SteadyArmSpec>(
      m, "SteadyArmSpec",
      "Steady arms holding a contact wire at the supports (FE): a hinged arm (stiffness from "
      "its geometry and pull-off force) or a vertical spring.",
      PANTOSIM_MEMBER(SteadyArmSpec, wire), PANTOSIM_MEMBER(SteadyArmSpec, placement),
      PANTOSIM_MEMBER(SteadyArmSpec, model), PANTOSIM_MEMBER(SteadyArmSpec, registration),
      PANTOSIM_MEMBER(SteadyArmSpec, length), PANTOSIM_MEMBER(SteadyArmSpec, mass),
      PANTOSIM_MEMBER(SteadyArmSpec, inertia), PANTOSIM_MEMBER(SteadyArmSpec, pull_off),
      PANTOSIM_MEMBER(SteadyArmSpec, stiffness));
  bind_spec<StaggerSpec>(m, "StaggerSpec",
                         "Lateral position of a wire (zig-zag) at its registrations, linear "
                         "between.",
                         PANTOSIM_MEMBER(StaggerSpec, wire), PANTOSIM_MEMBER(StaggerSpec, offsets),
                         PANTOSIM_MEMBER(StaggerSpec, positions));
  bind_spec<IrregularitySpec>(
      m, "IrregularitySpec",
      "A deviation of a wire's surface height: a measured profile and/or a seeded random one "
      "with an RMS over a wavelength band.",
      PANTOSIM_MEMBER(IrregularitySpec, wire), PANTOSIM_MEMBER(IrregularitySpec, positions),
      PANTOSIM_MEMBER(IrregularitySpec, offsets), PANTOSIM_MEMBER(IrregularitySpec, rms),
      PANTOSIM_MEMBER(IrregularitySpec, min_wavelength),
      PANTOSIM_MEMBER(IrregularitySpec, max_wavelength), PANTOSIM_MEMBER(IrregularitySpec, seed));
  bind_spec<WearSpec>(m, "WearSpec",
                      "Wear of a wire (FE): the remaining fraction of its cross-section along it.",
                      PANTOSIM_MEMBER(WearSpec, wire), PANTOSIM_MEMBER(WearSpec, positions),
                      PANTOSIM_MEMBER(WearSpec, remaining));
  bind_spec<StitchSpec>(
      m, "StitchSpec", "Layout helper (FE): a stitch wire around each chosen support.",
      PANTOSIM_MEMBER(StitchSpec, wire), PANTOSIM_MEMBER(StitchSpec, placement),
      PANTOSIM_MEMBER(StitchSpec, length), PANTOSIM_MEMBER(StitchSpec, tension),
      PANTOSIM_MEMBER(StitchSpec, linear_density), PANTOSIM_MEMBER(StitchSpec, bending_stiffness));
  bind_spec<OverlapSpec>(
      m, "OverlapSpec", "Layout helper (FE): an overlap of two tension sections.",
      PANTOSIM_MEMBER(OverlapSpec, first_span), PANTOSIM_MEMBER(OverlapSpec, spans),
      PANTOSIM_MEMBER(OverlapSpec, rise), PANTOSIM_MEMBER(OverlapSpec, anchor_rise),
      PANTOSIM_MEMBER(OverlapSpec, anchor_distance));
  bind_spec<ModalSpec>(
      m, "ModalSpec",
      "How the Fourier-Lagrange modal model is discretised and which modes are "
      "kept.",
      PANTOSIM_MEMBER(ModalSpec, sine_terms), PANTOSIM_MEMBER(ModalSpec, num_modes),
      PANTOSIM_MEMBER(ModalSpec, cutoff_frequency), PANTOSIM_MEMBER(ModalSpec, damping_ratio),
      PANTOSIM_MEMBER(ModalSpec, tolerance), PANTOSIM_MEMBER(ModalSpec, unconverged_on_purpose));
  bind_spec<FeSpec>(
      m, "FeSpec",
      "How the finite-element model is meshed, loaded and damped (method \"fe\", "
      "docs/fe-model.md); its time integration is RunConfig.integrator.",
      PANTOSIM_MEMBER(FeSpec, element_length), PANTOSIM_MEMBER(FeSpec, mass_matrix),
      PANTOSIM_MEMBER(FeSpec, rayleigh_mass), PANTOSIM_MEMBER(FeSpec, rayleigh_stiffness),
      PANTOSIM_MEMBER(FeSpec, damping_ratio), PANTOSIM_MEMBER(FeSpec, damping_frequencies),
      PANTOSIM_MEMBER(FeSpec, gravity), PANTOSIM_MEMBER(FeSpec, presag),
      PANTOSIM_MEMBER(FeSpec, line_ends), PANTOSIM_MEMBER(FeSpec, moving_window_ahead),
      PANTOSIM_MEMBER(FeSpec, moving_window_behind),
      PANTOSIM_MEMBER(FeSpec, moving_window_absorbing));
  bind_spec<SpanSpec>(m, "SpanSpec",
                      "The spans from x = 0: either count x length, or a list of lengths.",
                      PANTOSIM_MEMBER(SpanSpec, count), PANTOSIM_MEMBER(SpanSpec, length),
                      PANTOSIM_MEMBER(SpanSpec, lengths));
  bind_spec_list<WireSpec>(m, "WireSpecList", "WireSpec");
  bind_spec_list<SupportSpec>(m, "SupportSpecList", "SupportSpec");
  bind_spec_list<DropperSpec>(m, "DropperSpecList", "DropperSpec");
  bind_spec_list<PointMassSpec>(m, "PointMassSpecList", "PointMassSpec");
  bind_spec_list<SteadyArmSpec>(m, "SteadyArmSpecList", "SteadyArmSpec");
  bind_spec_list<StaggerSpec>(m, "StaggerSpecList", "StaggerSpec");
  bind_spec_list<IrregularitySpec>(m, "IrregularitySpecList", "IrregularitySpec");
  bind_spec_list<WearSpec>(m, "WearSpecList", "WearSpec");
  bind_spec_list<StitchSpec>(m, "StitchSpecList", "StitchSpec");
  bind_spec_list<OverlapSpec>(m, "OverlapSpecList", "OverlapSpec");
  bind_spec<CatenarySpec>(
      m, "CatenarySpec",
      "The editable description of an overhead line ([catenary] of a case "
      "file); build_catenary() checks and compiles it.",
      PANTOSIM_MEMBER(CatenarySpec, name), PANTOSIM_MEMBER(CatenarySpec, method),
      PANTOSIM_MEMBER(CatenarySpec, shared_methods), PANTOSIM_MEMBER(CatenarySpec, spans),
      PANTOSIM_MEMBER(CatenarySpec, wires), PANTOSIM_MEMBER(CatenarySpec, contact_wire),
      PANTOSIM_MEMBER(CatenarySpec, supports), PANTOSIM_MEMBER(CatenarySpec, droppers),
      PANTOSIM_MEMBER(CatenarySpec, point_masses), PANTOSIM_MEMBER(CatenarySpec, steady_arms),
      PANTOSIM_MEMBER(CatenarySpec, stagger), PANTOSIM_MEMBER(CatenarySpec, irregularities),
      PANTOSIM_MEMBER(CatenarySpec, wear), PANTOSIM_MEMBER(CatenarySpec, stitch_wires),
      PANTOSIM_MEMBER(CatenarySpec, overlaps), PANTOSIM_MEMBER(CatenarySpec, modal),
      PANTOSIM_MEMBER(CatenarySpec, fe));

  // Pantographs.
  bind_spec<PantographStageSpec>(
      m, "PantographStageSpec",
      "One mass of the pantograph chain and the link to the stage below (the base for the "
      "first stage); relative travel is y_this - y_below.",
      PANTOSIM_MEMBER(PantographStageSpec, name), PANTOSIM_MEMBER(PantographStageSpec, mass),
      PANTOSIM_MEMBER(PantographStageSpec, stiffness),
      PANTOSIM_MEMBER(PantographStageSpec, damping),
      PANTOSIM_MEMBER(PantographStageSpec, one_way_damping),
      PANTOSIM_MEMBER(PantographStageSpec, stop_min),
      PANTOSIM_MEMBER(PantographStageSpec, stop_max),
      PANTOSIM_MEMBER(PantographStageSpec, friction),
      PANTOSIM_MEMBER(PantographStageSpec, friction_velocity),
      PANTOSIM_MEMBER(PantographStageSpec, spring_travels),
      PANTOSIM_MEMBER(PantographStageSpec, spring_forces));
  bind_spec_list<PantographStageSpec>(m, "PantographStageSpecList", "PantographStageSpec");
  bind_spec<AerodynamicSpec>(
      m, "AerodynamicSpec",
      "The aerodynamic uplift added to the static uplift: none, quadratic "
      "F0 + c1 v + c2 v^2, or a table of (speed, force).",
      PANTOSIM_MEMBER(AerodynamicSpec, law), PANTOSIM_MEMBER(AerodynamicSpec, c1),
      PANTOSIM_MEMBER(AerodynamicSpec, c2), PANTOSIM_MEMBER(AerodynamicSpec, speeds),
      PANTOSIM_MEMBER(AerodynamicSpec, forces));
  bind_spec<StripSpec>(m, "StripSpec", "One collector strip on the head.",
                       PANTOSIM_MEMBER(StripSpec, name), PANTOSIM_MEMBER(StripSpec, offset),
                       PANTOSIM_MEMBER(StripSpec, contact_stiffness),
                       PANTOSIM_MEMBER(StripSpec, mass_share));
  bind_spec_list<StripSpec>(m, "StripSpecList", "StripSpec");
  bind_spec<HeadSpec>(m, "HeadSpec", "The head's motion: level, or pitching (rigid).",
                      PANTOSIM_MEMBER(HeadSpec, pitch), PANTOSIM_MEMBER(HeadSpec, pitch_inertia),
                      PANTOSIM_MEMBER(HeadSpec, pitch_stiffness),
                      PANTOSIM_MEMBER(HeadSpec, pitch_damping),
                      PANTOSIM_MEMBER(HeadSpec, working_width));
  bind_spec<ControlSpec>(
      m, "ControlSpec", "An actuator and its controller (an active pantograph).",
      PANTOSIM_MEMBER(ControlSpec, controller), PANTOSIM_MEMBER(ControlSpec, actuator),
      PANTOSIM_MEMBER(ControlSpec, rate), PANTOSIM_MEMBER(ControlSpec, delay),
      PANTOSIM_MEMBER(ControlSpec, time_constant), PANTOSIM_MEMBER(ControlSpec, max_force),
      PANTOSIM_MEMBER(ControlSpec, sensor_cutoff), PANTOSIM_MEMBER(ControlSpec, target_force),
      PANTOSIM_MEMBER(ControlSpec, kp), PANTOSIM_MEMBER(ControlSpec, ki),
      PANTOSIM_MEMBER(ControlSpec, kd), PANTOSIM_MEMBER(ControlSpec, skyhook_damping));
  bind_spec<PantographSpec>(
      m, "PantographSpec",
      "A lumped-mass pantograph: stages from the base to the head, its "
      "strips, uplift (static and aerodynamic), head, controller and its "
      "place behind the leading position.",
      PANTOSIM_MEMBER(PantographSpec, name), PANTOSIM_MEMBER(PantographSpec, static_uplift),
      PANTOSIM_MEMBER(PantographSpec, contact_stiffness),
      PANTOSIM_MEMBER(PantographSpec, stop_stiffness), PANTOSIM_MEMBER(PantographSpec, offset),
      PANTOSIM_MEMBER(PantographSpec, direction), PANTOSIM_MEMBER(PantographSpec, aerodynamic),
      PANTOSIM_MEMBER(PantographSpec, aerodynamic_trailing),
      PANTOSIM_MEMBER(PantographSpec, aerodynamic_shares), PANTOSIM_MEMBER(PantographSpec, stages),
      PANTOSIM_MEMBER(PantographSpec, strips), PANTOSIM_MEMBER(PantographSpec, head),
      PANTOSIM_MEMBER(PantographSpec, control));
  bind_spec_list<PantographSpec>(m, "PantographSpecList", "PantographSpec");
  m.def("thesis_prototype_1", &thesis_prototype_1,
        "Thesis Table 4.2: Prototype #1 (an August Stemmann pantograph).");
  m.def("thesis_prototype_2", &thesis_prototype_2,
        "Thesis Table 4.3: Prototype #2 (a Faiveley pantograph).");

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
