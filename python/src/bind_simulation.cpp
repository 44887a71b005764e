/// \file
/// Pantographs, the coupled simulation, histories and contact statistics.

#include "bindings.hpp"

namespace pantosim::python {

namespace {

// ---- contact statistics, named as in the JSON of pantosim run ---------------------------------
//
// The Python names of these two structs are the keys of the "contact" object that
// summary_json() writes (src/io/writers.cpp), in the same order, so that to_dict() equals that
// object; the tests compare them with the command line's output.

template <class V>
void visit_event(V& v) {
  v("start_time_s", &LossOfContactEvent::start_time, "s, first sample without contact");
  v("start_position_m", &LossOfContactEvent::start_position, "m, pantograph position then");
  v("duration_s", &LossOfContactEvent::duration, "s, until the first sample back in contact");
}

template <class V>
void visit_statistics(V& v) {
  v("max_n", &ContactStatistics::max, "N, highest contact force in the window");
  v("min_n", &ContactStatistics::min, "N, lowest contact force in the window");
  v("mean_n", &ContactStatistics::mean, "N, mean contact force");
  v("std_n", &ContactStatistics::std, "N, population standard deviation of the contact force");
  v("percent_variation", &ContactStatistics::percent_variation,
    "%, thesis measure 100 max(F_max - F0, F0 - F_min) / F0");
  v("t_max_s", &ContactStatistics::t_max, "s, time of the highest force");
  v("t_min_s", &ContactStatistics::t_min, "s, time of the lowest force");
  v("x_max_m", &ContactStatistics::x_max, "m, pantograph position at the highest force");
  v("x_min_m", &ContactStatistics::x_min, "m, pantograph position at the lowest force");
  v("loss_of_contact", &ContactStatistics::loss_of_contact,
    "True when any sample in the window has no contact");
  v("loss_fraction", &ContactStatistics::loss_fraction,
    "fraction of window samples without contact, in [0, 1]");
  v("loss_events", &ContactStatistics::loss_events,
    "list of LossOfContactEvent overlapping the window");
  v("window_start_s", &ContactStatistics::window_start_time, "s, first sample in the window");
  v("window_end_s", &ContactStatistics::window_end_time, "s, last sample in the window");
  v("num_samples", &ContactStatistics::num_samples, "samples in the window");
  v("static_uplift_n", &ContactStatistics::static_uplift, "N, static uplift F0");
}

template <class T>
struct Binder {
  py::class_<T>& cls;
  template <class M>
  void operator()(const char* name, M T::*p, const char* doc) {
    cls.def_readwrite(name, p, doc);
  }
};

py::dict event_to_dict(const LossOfContactEvent& e);
LossOfContactEvent event_from_dict(py::handle d);

py::object to_py(const std::vector<LossOfContactEvent>& events) {
  py::list out;
  for (const auto& e : events) out.append(event_to_dict(e));
  return out;
}
template <class M>
py::object to_py(const M& value) {
  return py::cast(value);
}

void from_py(py::handle v, std::vector<LossOfContactEvent>& out) {
  out.clear();
  for (const auto& item : v) {
    out.push_back(py::isinstance<LossOfContactEvent>(item) ? item.cast<LossOfContactEvent>()
                                                           : event_from_dict(item));
  }
}
template <class M>
void from_py(py::handle v, M& out) {
  out = v.cast<M>();
}

template <class T>
struct ToDict {
  const T& value;
  py::dict out;
  template <class M>
  void operator()(const char* name, M T::*p, const char*) {
    out[name] = to_py(value.*p);
  }
};

template <class T>
struct FromDict {
  py::handle d;
  T value{};
  template <class M>
  void operator()(const char* name, M T::*p, const char*) {
    from_py(d[py::str(name)], value.*p);
  }
};

bool operator_equal(const LossOfContactEvent& a, const LossOfContactEvent& b);

template <class T>
struct Equal {
  const T& a;
  const T& b;
  bool same = true;
  template <class M>
  void operator()(const char*, M T::*p, const char*) {
    if constexpr (std::is_same_v<M, std::vector<LossOfContactEvent>>) {
      same = same && (a.*p).size() == (b.*p).size() &&
             std::equal((a.*p).begin(), (a.*p).end(), (b.*p).begin(), operator_equal);
    } else {
      same = same && a.*p == b.*p;
    }
  }
};

py::dict event_to_dict(const LossOfContactEvent& e) {
  ToDict<LossOfContactEvent> v{e, {}};
  visit_event(v);
  return v.out;
}
LossOfContactEvent event_from_dict(py::handle d) {
  FromDict<LossOfContactEvent> v{d};
  visit_event(v);
  return v.value;
}
bool operator_equal(const LossOfContactEvent& a, const LossOfContactEvent& b) {
  Equal<LossOfContactEvent> v{a, b};
  visit_event(v);
  return v.same;
}

py::dict statistics_to_dict(const ContactStatistics& s) {
  ToDict<ContactStatistics> v{s, {}};
  visit_statistics(v);
  return v.out;
}
ContactStatistics statistics_from_dict(const py::dict& d) {
  FromDict<ContactStatistics> v{d};
  visit_statistics(v);
  return v.value;
}

/// repr() of a struct from its dict: Name(key=value, ...).
std::string repr_of(const char* name, const py::dict& d) {
  std::string out = std::string(name) + "(";
  bool first = true;
  for (const auto& [k, v] : d) {
    out +=
        std::string(first ? "" : ", ") + std::string(py::str(k)) + "=" + std::string(py::repr(v));
    first = false;
  }
  return out + ")";
}

// ---- simulation -----------------------------------------------------------------------------

/// The Python object of `self` (for the base of array views).
template <class T>
py::array_t<double> view_of(const py::object& self, std::vector<double> T::*p) {
  return array_view(self.cast<const T&>().*p, self);
}

/// The pantographs of a run from Python: a list of PantographSpec, or one PantographSpec.
std::vector<PantographSpec> to_specs(const py::handle& pantographs) {
  if (py::isinstance<PantographSpec>(pantographs)) return {pantographs.cast<PantographSpec>()};
  return pantographs.cast<std::vector<PantographSpec>>();
}

}  // namespace

// ---- helpers shared with the other files -----------------------------------------------------

PythonController::PythonController(py::object callable) : callable_(std::move(callable)) {}

PythonController::~PythonController() {
  // Runs may end with the GIL released; the reference is dropped with it held.
  py::gil_scoped_acquire gil;
  callable_ = py::object();
}

std::unique_ptr<Controller> PythonController::clone() const {
  py::gil_scoped_acquire gil;
  return std::make_unique<PythonController>(callable_);
}

void PythonController::reset() {
  py::gil_scoped_acquire gil;
  if (py::hasattr(callable_, "reset")) callable_.attr("reset")();
}

double PythonController::command(const ControllerSensors& sensors) {
  py::gil_scoped_acquire gil;
  return callable_(sensors).cast<double>();
}

std::vector<const Controller*> to_controllers(const py::object& controllers,
                                              std::vector<std::unique_ptr<Controller>>& owned) {
  std::vector<const Controller*> out;
  if (controllers.is_none()) return out;
  const auto add = [&](std::size_t index, const py::handle& fn) {
    if (fn.is_none()) return;
    if (!PyCallable_Check(fn.ptr())) {
      throw py::type_error("a controller is a callable sensors -> force (N), not " +
                           std::string(py::repr(fn)));
    }
    if (out.size() <= index) out.resize(index + 1, nullptr);
    owned.push_back(std::make_unique<PythonController>(py::reinterpret_borrow<py::object>(fn)));
    out[index] = owned.back().get();
  };
  if (py::isinstance<py::dict>(controllers)) {
    for (const auto& [k, v] : controllers.cast<py::dict>()) add(k.cast<std::size_t>(), v);
  } else if (PyCallable_Check(controllers.ptr())) {
    add(0, controllers);
  } else {
    std::size_t i = 0;
    for (const auto& v : controllers) add(i++, v);
  }
  return out;
}

py::array_t<double> array_view(const std::vector<double>& values, py::handle owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(values.size())},
                        {static_cast<py::ssize_t>(sizeof(double))}, values.data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array_t<double> array_2d(const std::vector<std::vector<double>>& rows) {
  const auto num_rows = static_cast<py::ssize_t>(rows.size());
  const auto num_cols =
      rows.empty() ? py::ssize_t{0} : static_cast<py::ssize_t>(rows.front().size());
  py::array_t<double> a({num_rows, num_cols});
  auto out = a.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < num_rows; ++r) {
    const auto& row = rows[static_cast<std::size_t>(r)];
    if (static_cast<py::ssize_t>(row.size()) != num_cols) {
      throw std::logic_error("rows of different lengths");
    }
    for (py::ssize_t c = 0; c < num_cols; ++c) out(r, c) = row[static_cast<std::size_t>(c)];
  }
  return a;
}

ProgressCallback progress_callback(py::handle callback) {
  return [callback](double fraction) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none()) callback(fraction);
  };
}

void bind_simulation(py::module_& m) {
  // ---- pantographs ---------------------------------------------------------------------------
  py::class_<Pantograph>(m, "Pantograph",
                         "Pantograph dynamics as the integrator sees them (read-only here).")
      .def("num_states", &Pantograph::num_states, "length of the state vector")
      .def("num_bodies", &Pantograph::num_bodies, "bodies whose displacement is recorded")
      .def(
          "body_name",
          [](const Pantograph& p, int i) {
            if (i < 0 || i >= p.num_bodies()) throw py::index_error("body index out of range");
            return p.body_name(i);
          },
          py::arg("i"), "name of body i (base to head)")
      .def("static_uplift", &Pantograph::static_uplift, "N, static contact force F0")
      .def("max_rate", &Pantograph::max_rate,
           "1/s, upper bound of |eigenvalue| with every element engaged")
      .def("contact_stiffness", &Pantograph::contact_stiffness, "N/m, head to wire in contact")
      .def("head_mass", &Pantograph::head_mass, "kg, mass of the body in contact")
      .def("num_strips", &Pantograph::num_strips, "collector strips")
      .def("strip_offset", &Pantograph::strip_offset, py::arg("strip"),
           "m, along the track from the head's centre")
      .def("strip_name", &Pantograph::strip_name, py::arg("strip"))
      .def("static_strip_force", &Pantograph::static_strip_force, py::arg("strip"),
           "N, the strip's share of the static uplift");
  m.def("make_pantograph", &make_pantograph, py::arg("spec"), py::arg("key") = "pantographs[0]",
        py::arg("speed") = 0.0,
        "Check a PantographSpec (InputError names `key`) and build its dynamics for a run at "
        "`speed` (m/s).");

  py::class_<MovingPantograph>(m, "MovingPantograph",
                               "One pantograph on the line: its dynamics and its distance behind "
                               "the leading position.")
      .def_property_readonly(
          "dynamics", [](const MovingPantograph& p) -> const Pantograph& { return *p.dynamics; },
          py::return_value_policy::reference_internal, "the model")
      .def_readonly("name", &MovingPantograph::name, "for the history")
      .def_readonly("offset", &MovingPantograph::offset, "m, behind the leading position");
  py::bind_vector<std::vector<MovingPantograph>>(
      m, "MovingPantographList", "The pantographs of a run, from make_pantographs().");
  m.def("make_pantographs", &make_pantographs, py::arg("specs"), py::arg("speed") = 0.0,
        "Build the pantographs of a run at `speed` (m/s) from a list of PantographSpec "
        "(InputError keys \"pantographs[i]\").");

  py::class_<StepCheck>(m, "StepCheck",
                        "Largest rate of the coupled system and the RK4 step limit.")
      .def_readonly("max_rate", &StepCheck::max_rate,
                    "1/s, max |lambda| over modes and pantographs")
      .def_readonly("max_stable_step", &StepCheck::max_stable_step,
                    "s, kRk4StabilityLimit / max_rate");
  m.def("check_step", &check_step, py::arg("modes"), py::arg("pantographs"),
        "Largest rates of the coupled modal system and the RK4 step limit they give.");
  m.def(
      "check_step",
      [](const ModalBasis& modes, const std::vector<PantographSpec>& specs) {
        return check_step(modes, make_pantographs(specs));
      },
      py::arg("modes"), py::arg("pantographs"));
  m.attr("kRk4StabilityLimit") = kRk4StabilityLimit;

  // ---- active control ------------------------------------------------------------------------
  py::class_<ControllerSensors>(m, "ControllerSensors",
                                "What a controller reads at a control instant (SI units).")
      .def(py::init<>())
      .def_readwrite("time", &ControllerSensors::time, "s")
      .def_readwrite("position", &ControllerSensors::position, "m, along the line")
      .def_readwrite("speed", &ControllerSensors::speed, "m/s")
      .def_readwrite("frame_displacement", &ControllerSensors::frame_displacement, "m")
      .def_readwrite("frame_velocity", &ControllerSensors::frame_velocity, "m/s")
      .def_readwrite("head_displacement", &ControllerSensors::head_displacement, "m")
      .def_readwrite("head_velocity", &ControllerSensors::head_velocity, "m/s")
      .def_readwrite("contact_force", &ControllerSensors::contact_force,
                     "N, total, as the force sensor reads it")
      .def_readwrite("interval", &ControllerSensors::interval, "s, since the previous instant");

  // ---- what a run records --------------------------------------------------------------------
  py::class_<UpliftRecord>(m, "UpliftRecord", "The uplift a pantograph applied during a run.")
      .def_readonly("static_force", &UpliftRecord::static_force, "N, at standstill")
      .def_readonly("aerodynamic_force", &UpliftRecord::aerodynamic_force, "N, at the run's speed")
      .def_readonly("law", &UpliftRecord::law, "\"none\", \"quadratic\" or \"table\"")
      .def_readonly("direction", &UpliftRecord::direction, "knuckle-leading or knuckle-trailing");
  py::class_<PantographHistory>(m, "PantographHistory",
                                "Sampled history of one pantograph; arrays are read-only views "
                                "(num_samples,) except body_displacement (num_bodies, "
                                "num_samples).")
      .def_readonly("name", &PantographHistory::name, "pantograph name")
      .def_readonly("static_uplift", &PantographHistory::static_uplift,
                    "N, the applied uplift (static contact force) at the run's speed")
      .def_readonly("uplift", &PantographHistory::uplift,
                    "how the uplift is made up (UpliftRecord)")
      .def_readonly("strip_names", &PantographHistory::strip_names,
                    "collector strips (empty for a pantograph with one)")
      .def_readonly("strip_static_force", &PantographHistory::strip_static_force,
                    "N, each strip's static contact force")
      .def_property_readonly(
          "strip_force", [](const PantographHistory& h) { return array_2d(h.strip_force); },
          "N, (num_strips, num_samples), each strip's contact force (a copy; empty for one strip)")
      .def_property_readonly(
          "actuator_force",
          [](const py::object& s) { return view_of(s, &PantographHistory::actuator_force); },
          "N, the actuator force of an active pantograph (empty for a passive one)")
      .def_readonly("wire_names", &PantographHistory::wire_names,
                    "contact wires (several: overlaps; empty with one)")
      .def_property_readonly(
          "wire_force", [](const PantographHistory& h) { return array_2d(h.wire_force); },
          "N, (num_contact_wires, num_samples), the force on each contact wire (a copy; empty "
          "with one)")
      .def_property_readonly(
          "lateral_position",
          [](const PantographHistory& h) { return array_2d(h.lateral_position); },
          "m, (num_strips, num_samples), lateral position of the contact on each strip on a "
          "staggered line (a copy; empty otherwise)")
      .def_readonly("working_width", &PantographHistory::working_width,
                    "m, the strips' working width (0 = not given)")
      .def_readonly("body_names", &PantographHistory::body_names, "base to head")
      .def_property_readonly(
          "time", [](const py::object& s) { return view_of(s, &PantographHistory::time); }, "s")
      .def_property_readonly(
          "position", [](const py::object& s) { return view_of(s, &PantographHistory::position); },
          "m, x of the contact point")
      .def_property_readonly(
          "contact_force",
          [](const py::object& s) { return view_of(s, &PantographHistory::contact_force); }, "N")
      .def_property_readonly(
          "wire_height",
          [](const py::object& s) { return view_of(s, &PantographHistory::wire_height); },
          "m, contact wire displacement at the contact point, upward positive")
      .def_property_readonly(
          "body_displacement",
          [](const PantographHistory& h) { return array_2d(h.body_displacement); },
          "m, (num_bodies, num_samples), displacement of each body from static equilibrium "
          "(a copy)")
      .def_property_readonly(
          "in_contact",
          [](const PantographHistory& h) {
            py::array_t<bool> a(static_cast<py::ssize_t>(h.in_contact.size()));
            bool* out = a.mutable_data();
            for (std::size_t i = 0; i < h.in_contact.size(); ++i) out[i] = h.in_contact[i] != 0;
            return a;
          },
          "bool, (num_samples,), True while the contact force is positive (a copy)")
      .def("num_samples", &PantographHistory::num_samples)
      .def("__repr__", [](const PantographHistory& h) {
        return "<pantosim.PantographHistory " + std::string(py::repr(py::str(h.name))) + ": " +
               std::to_string(h.num_samples()) + " samples>";
      });
  py::bind_vector<std::vector<PantographHistory>>(m, "PantographHistoryList");

  py::class_<WireSnapshot>(m, "WireSnapshot",
                           "Displacement of every wire along the line at one time.")
      .def_readonly("time", &WireSnapshot::time, "s")
      .def_property_readonly(
          "pantograph_positions",
          [](const py::object& s) { return view_of(s, &WireSnapshot::pantograph_positions); },
          "m, each pantograph's x at that time")
      .def_property_readonly(
          "wire_displacement", [](const WireSnapshot& s) { return array_2d(s.wire_displacement); },
          "m, (num_wires, num_points), at SimulationResult.snapshot_positions (a copy)");
  py::bind_vector<std::vector<WireSnapshot>>(m, "WireSnapshotList");

  py::class_<SimulationResult>(m, "SimulationResult", "Histories and snapshots of one run.")
      .def_readonly("pantographs", &SimulationResult::pantographs,
                    "one PantographHistory per pantograph, in input order")
      .def_property_readonly(
          "snapshot_positions",
          [](const py::object& s) { return view_of(s, &SimulationResult::snapshot_positions); },
          "m, sample points of the snapshots")
      .def_readonly("wire_names", &SimulationResult::wire_names, "rows of wire_displacement")
      .def_readonly("snapshots", &SimulationResult::snapshots, "WireSnapshot list, in time order")
      .def_readonly("time_step", &SimulationResult::time_step, "s")
      .def_readonly("num_steps", &SimulationResult::num_steps, "steps taken")
      .def_readonly("duration", &SimulationResult::duration, "s");

  // ---- the run (one API for every catenary method) -------------------------------------------
  py::class_<RunStatistics>(m, "RunStatistics",
                            "What the integrator did over a run; implicit methods (fe) fill every "
                            "counter, the modal RK4 only steps.")
      .def_readonly("steps", &RunStatistics::steps)
      .def_readonly("factorizations", &RunStatistics::factorizations)
      .def_readonly("solver_updates", &RunStatistics::solver_updates)
      .def_readonly("solves", &RunStatistics::solves)
      .def_readonly("dropper_iterations", &RunStatistics::dropper_iterations)
      .def_readonly("newton_iterations", &RunStatistics::newton_iterations)
      .def_readonly("contact_jacobians", &RunStatistics::contact_jacobians)
      .def_readonly("window_moves", &RunStatistics::window_moves)
      .def_readonly("unconverged_steps", &RunStatistics::unconverged_steps)
      .def_readonly("team_steps", &RunStatistics::team_steps,
                    "FE with run.threads > 1: steps shared with the second thread")
      .def_readonly("max_slack", &RunStatistics::max_slack);

  py::class_<RunModel>(m, "RunModel",
                       "The read-only constants of one run, from prepare_run(); it keeps its "
                       "CatenaryLine alive.")
      .def_property_readonly(
          "method", [](const RunModel& r) { return r.line->method_name(); }, "\"modal\" or \"fe\"")
      .def_property_readonly(
          "integrator", [](const RunModel& r) { return r.integrator; },
          "the IntegratorConfig in use (defaults resolved)")
      .def_property_readonly(
          "num_steps", [](const RunModel& r) { return r.schedule.num_steps; },
          "steps of the whole run")
      .def_property_readonly(
          "time_step", [](const RunModel& r) { return r.schedule.time_step; }, "s")
      .def_property_readonly(
          "num_contact_points", [](const RunModel& r) { return r.contacts.num_points(); },
          "contact points (one per collector strip of every pantograph)")
      .def_property_readonly(
          "pantographs", [](const RunModel& r) { return &r.pantographs; },
          py::return_value_policy::reference_internal, "the MovingPantograph list of the run")
      .def("__repr__", [](const RunModel& r) {
        return "<pantosim.RunModel " + r.line->method_name() + ", " +
               std::to_string(r.pantographs.size()) + " pantograph(s), " +
               std::to_string(r.schedule.num_steps) + " steps>";
      });

  py::class_<RunData>(m, "RunData",
                      "The mutable part of one run, from make_run_data(model); advance it with "
                      "step(model, data).")
      .def_readonly("step_index", &RunData::step_index, "steps taken")
      .def_readonly("state", &RunData::state,
                    "modal: [modal coordinates z (N), dz/dt (N), pantograph states...]; fe: the "
                    "pantograph states (the wire's state is the method's own)")
      .def_readonly("contact_force", &RunData::contact_force,
                    "N per contact point, at the current time")
      .def_readonly("wire_height", &RunData::wire_height,
                    "m per contact point, the wire's displacement there")
      .def_readonly("statistics", &RunData::statistics, "RunStatistics so far")
      .def_readonly("result", &RunData::result, "the SimulationResult recorded so far");

  m.def(
      "prepare_run",
      [](const CatenaryLine& line, const py::object& pantographs, const RunConfig& run,
         const py::object& controllers) {
        std::vector<std::unique_ptr<Controller>> owned;
        return prepare_run(line, to_specs(pantographs), run, to_controllers(controllers, owned));
      },
      py::arg("line"), py::arg("pantographs"), py::arg("run"), py::arg("controllers") = py::none(),
      py::keep_alive<0, 1>(),
      "Check `run` against the line and the pantographs (a list of PantographSpec, or one) and "
      "build the read-only RunModel; InputError names the \"run.*\" or \"pantographs\" key. "
      "controllers: {pantograph index: callable(ControllerSensors) -> N} (or a list, or one "
      "callable for pantograph 0) replacing the case's controllers.");
  m.def("make_run_data", &make_run_data, py::arg("model"), py::keep_alive<0, 1>(),
        "The state at t = 0 (static equilibrium), every buffer sized, t = 0 recorded.");
  m.def("step", &step, py::arg("model"), py::arg("data"),
        "Advance one step (raises SimulationError if the state stops being finite).",
        py::call_guard<py::gil_scoped_release>());
  m.def("run_time", &run_time, py::arg("model"), py::arg("data"), "s, time of the current state");
  m.def("run_done", &run_done, py::arg("model"), py::arg("data"),
        "True when every step of the run is taken");
  m.def(
      "simulate",
      [](const CatenaryLine& line, const py::object& pantographs, const RunConfig& run,
         const py::object& progress, const py::object& controllers) {
        const std::vector<PantographSpec> specs = to_specs(pantographs);
        const ProgressCallback callback = progress_callback(progress);
        std::vector<std::unique_ptr<Controller>> owned;
        const std::vector<const Controller*> given = to_controllers(controllers, owned);
        py::gil_scoped_release release;
        return simulate(line, specs, run, callback, nullptr, given);
      },
      py::arg("line"), py::arg("pantographs"), py::arg("run"), py::arg("progress") = py::none(),
      py::arg("controllers") = py::none(),
      "Run pantographs (a list of PantographSpec, or one) on a CatenaryLine of either method "
      "and return the SimulationResult. progress(fraction) is called now and then with the "
      "GIL held; the run itself releases the GIL, so runs in other threads proceed in "
      "parallel. Ctrl-C stops it.");

  // ---- statistics ----------------------------------------------------------------------------
  py::class_<LossOfContactEvent> event(m, "LossOfContactEvent",
                                       "One loss of contact: an uninterrupted run of samples "
                                       "with zero contact force.");
  event.def(py::init<>());
  Binder<LossOfContactEvent> event_binder{event};
  visit_event(event_binder);
  event.def("to_dict", &event_to_dict, "The event as in the JSON of pantosim run.")
      .def_static("from_dict", &event_from_dict, py::arg("d"))
      .def("__eq__", &operator_equal, py::is_operator())
      .def("__repr__",
           [](const LossOfContactEvent& e) {
             return repr_of("LossOfContactEvent", event_to_dict(e));
           })
      .def(py::pickle([](const LossOfContactEvent& e) { return event_to_dict(e); },
                      [](const py::dict& d) { return event_from_dict(d); }));
  event.attr("__hash__") = py::none();

  py::class_<ContactStatistics> stats(m, "ContactStatistics",
                                      "Contact-force statistics of one pantograph over the "
                                      "statistics window. Attributes are named as the keys of "
                                      "the \"contact\" object in the JSON of `pantosim run` "
                                      "(the C++ member is the name without its unit suffix), "
                                      "and to_dict() equals that object.");
  stats.def(py::init<>());
  Binder<ContactStatistics> stats_binder{stats};
  visit_statistics(stats_binder);
  stats
      .def("to_dict", &statistics_to_dict,
           "A dict equal to the \"contact\" object of the JSON of `pantosim run`, keys in the "
           "same order.")
      .def_static("from_dict", &statistics_from_dict, py::arg("d"),
                  "From a dict such as the \"contact\" object of the JSON.")
      .def(
          "__eq__",
          [](const ContactStatistics& a, const ContactStatistics& b) {
            Equal<ContactStatistics> v{a, b};
            visit_statistics(v);
            return v.same;
          },
          py::is_operator())
      .def("__repr__",
           [](const ContactStatistics& s) {
             py::dict d = statistics_to_dict(s);
             return repr_of("ContactStatistics", d);
           })
      .def(py::pickle([](const ContactStatistics& s) { return statistics_to_dict(s); },
                      [](const py::dict& d) { return statistics_from_dict(d); }));
  stats.attr("__hash__") = py::none();
  m.def("contact_statistics", &contact_statistics, py::arg("history"), py::arg("window"),
        "Statistics of one PantographHistory over a StatisticsWindow (unset bounds = the whole "
        "history). Raises InputError (\"run.window\") when the window holds no sample.");
}

}  // namespace pantosim::python
