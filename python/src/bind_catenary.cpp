/// \file
/// The compiled catenary and its modes.

#include "bindings.hpp"

#include "pantosim/catenary/fe_modes.hpp"
#include "pantosim/catenary/layout.hpp"
#include "pantosim/catenary/line.hpp"

namespace pantosim::python {

namespace {

void check_index(int i, int size, const char* what) {
  if (i < 0 || i >= size) {
    throw py::index_error(std::string(what) + " " + std::to_string(i) + " is out of range [0, " +
                          std::to_string(size) + ")");
  }
}

/// The sample points of mode shapes: 16 per half-wave of the highest sine term, ends included
/// (the points of modes-shapes.csv).
py::array_t<double> shape_positions(const ModalBasis& b) {
  const int intervals = 16 * b.sine_terms;
  py::array_t<double> x(intervals + 1);
  auto out = x.mutable_unchecked<1>();
  for (int k = 0; k <= intervals; ++k) out(k) = b.length * k / intervals;
  return x;
}

}  // namespace

void bind_catenary(py::module_& m) {
  py::class_<PointSpring>(m, "PointSpring",
                          "A linear spring at one point: wire to wire, or wire to ground.")
      .def_readonly("wire_a", &PointSpring::wire_a, "index of the first (upper) wire")
      .def_readonly("wire_b", &PointSpring::wire_b, "index of the second (lower) wire; -1 = ground")
      .def_readonly("position", &PointSpring::position, "m, along the line")
      .def_readonly("stiffness", &PointSpring::stiffness, "N/m");
  py::class_<PointMass>(m, "PointMass", "A point mass fixed to one wire.")
      .def_readonly("wire", &PointMass::wire, "index of the wire")
      .def_readonly("position", &PointMass::position, "m")
      .def_readonly("mass", &PointMass::mass, "kg");

  py::class_<CatenaryModel>(m, "CatenaryModel",
                            "The checked, compiled, read-only line made by build_catenary(). "
                            "Wires are pinned at x = 0 and x = length.")
      .def_readonly("name", &CatenaryModel::name, "free text from the spec")
      .def_readonly("length", &CatenaryModel::length, "m, L = sum of the spans")
      .def_readonly("span_boundaries", &CatenaryModel::span_boundaries,
                    "m, num_spans + 1 values from 0 to L")
      .def_readonly("wires", &CatenaryModel::wires, "the wires, top first")
      .def_readonly("contact_wire", &CatenaryModel::contact_wire,
                    "index of the wire the pantographs touch")
      .def_readonly("supports", &CatenaryModel::supports, "wire-to-ground springs, by position")
      .def_readonly("droppers", &CatenaryModel::droppers, "wire-to-wire springs, by position")
      .def_readonly("point_masses", &CatenaryModel::point_masses, "by position")
      .def(
          "surface_offset",
          [](const CatenaryModel& c, int wire, const std::vector<double>& x) {
            const WireGeometry& g = c.geometry.at(static_cast<size_t>(wire));
            std::vector<double> out;
            out.reserve(x.size());
            for (double at : x) out.push_back(g.surface_offset(at));
            return out;
          },
          py::arg("wire"), py::arg("x"),
          "m, the wire's surface offset from its static height (irregularities, + up) at each x")
      .def(
          "lateral_position",
          [](const CatenaryModel& c, int wire, const std::vector<double>& x) {
            const WireGeometry& g = c.geometry.at(static_cast<size_t>(wire));
            std::vector<double> out;
            out.reserve(x.size());
            for (double at : x) out.push_back(g.lateral_position(at));
            return out;
          },
          py::arg("wire"), py::arg("x"), "m, the wire's lateral position (stagger) at each x")
      .def_readonly("modal", &CatenaryModel::modal, "discretisation and kept modes")
      .def("num_wires", &CatenaryModel::num_wires)
      .def("num_spans", &CatenaryModel::num_spans)
      .def("wire_index", &CatenaryModel::wire_index, py::arg("name"),
           "Index of the wire called `name`, or -1.")
      .def("contact_wave_speed", &CatenaryModel::contact_wave_speed,
           "m/s, wave speed sqrt(T / rho) of the contact wire.")
      .def("__repr__", [](const CatenaryModel& c) {
        return "<pantosim.CatenaryModel " + std::string(py::repr(py::str(c.name))) + ": " +
               std::to_string(c.length) + " m, " + std::to_string(c.num_spans()) + " spans, " +
               std::to_string(c.num_wires()) + " wires>";
      });
  m.def("build_catenary", &build_catenary, py::arg("spec"),
        "Check a CatenarySpec and compile it. Raises InputError naming the case key (e.g. "
        "\"catenary.wires[1].tension_n\") for every invalid value.");
  m.def("place_points", &place_points, py::arg("placement"), py::arg("span_boundaries"),
        py::arg("key"),
        "Positions (m, sorted) that a placement gives on a line with these span boundaries; "
        "`key` names the placement in errors.");

  py::class_<FourierLagrangeMatrices>(m, "FourierLagrangeMatrices",
                                      "Mass and stiffness matrices in sine-amplitude "
                                      "coordinates; wire w, term m (1-based) is index "
                                      "w * sine_terms + (m - 1).")
      .def_readonly("sine_terms", &FourierLagrangeMatrices::sine_terms, "M")
      .def_readonly("mass", &FourierLagrangeMatrices::mass,
                    "kg, (W M) x (W M), symmetric positive definite")
      .def_readonly("stiffness", &FourierLagrangeMatrices::stiffness,
                    "N/m, (W M) x (W M), symmetric positive semi-definite");
  m.def("assemble_fourier_lagrange", &assemble_fourier_lagrange, py::arg("model"),
        py::arg("sine_terms"), "Assemble M and K (thesis A.15, A.44).");

  py::class_<ModalBasis>(m, "ModalBasis",
                         "The kept natural modes of a catenary. Shapes are scaled so that their "
                         "largest displacement over all wires is 1; modal masses refer to that "
                         "scaling. Arrays are read-only views.")
      .def_readonly("length", &ModalBasis::length, "m, L")
      .def_readonly("num_wires", &ModalBasis::num_wires, "W")
      .def_readonly("sine_terms", &ModalBasis::sine_terms, "M")
      .def_readonly("contact_wire", &ModalBasis::contact_wire, "wire touched by the pantographs")
      .def_readonly("omega", &ModalBasis::omega,
                    "rad/s, (N,) natural circular frequencies, ascending")
      .def_readonly("modal_mass", &ModalBasis::modal_mass, "kg, (N,), phi_i^T M phi_i")
      .def_readonly("damping_ratio", &ModalBasis::damping_ratio, "(N,), zeta of each mode")
      .def_readonly("coefficients", &ModalBasis::coefficients,
                    "(W M, N); column i = sine amplitudes of mode i")
      .def_readonly("num_candidates", &ModalBasis::num_candidates,
                    "W M, eigenpairs of the full problem")
      .def_readonly("num_physical", &ModalBasis::num_physical,
                    "candidates below the spurious-mode threshold")
      .def_readonly("sine_terms_chosen", &ModalBasis::sine_terms_chosen,
                    "True: M was chosen by doubling (catenary.modal.sine_terms = 0)")
      .def_readonly("reference_sine_terms", &ModalBasis::reference_sine_terms,
                    "M/2, the level the error is estimated against; 0 = none")
      .def_readonly("estimated_error", &ModalBasis::estimated_error,
                    "largest relative change of a kept frequency from M/2 to M (nan: none)")
      .def_readonly("error_mode", &ModalBasis::error_mode,
                    "0-based kept mode with that change; -1 = none")
      .def_readonly("tolerance", &ModalBasis::tolerance, "catenary.modal.tolerance")
      .def_property_readonly("converged", &ModalBasis::converged,
                             "the estimated error is known and within the tolerance")
      .def_readonly("spurious_threshold", &ModalBasis::spurious_threshold,
                    "Hz; candidates above are discarded (docs/model.md)")
      .def("num_modes", &ModalBasis::num_modes, "N, modes kept")
      .def(
          "frequency_hz",
          [](const ModalBasis& b, int i) {
            check_index(i, b.num_modes(), "mode");
            return b.frequency_hz(i);
          },
          py::arg("i"), "Hz, natural frequency of mode i (0-based).")
      .def_property_readonly(
          "frequencies_hz",
          [](const ModalBasis& b) {
            py::array_t<double> f(b.num_modes());
            auto out = f.mutable_unchecked<1>();
            for (int i = 0; i < b.num_modes(); ++i) out(i) = b.frequency_hz(i);
            return f;
          },
          "Hz, (N,): frequency_hz(i) of every kept mode.")
      .def(
          "shape",
          [](const ModalBasis& b, int mode, int wire,
             const py::array_t<double, py::array::forcecast>& x) {
            check_index(mode, b.num_modes(), "mode");
            check_index(wire, b.num_wires, "wire");
            py::array_t<double> y(x.request().shape);
            const double* in = x.data();
            double* out = y.mutable_data();
            for (py::ssize_t k = 0; k < x.size(); ++k) out[k] = b.shape(mode, wire, in[k]);
            return y;
          },
          py::arg("mode"), py::arg("wire"), py::arg("x"),
          "Displacement of mode `mode` on wire `wire` at x (m; a number or an array); 0 "
          "outside [0, L].")
      .def("shape_positions", &shape_positions,
           "m, the default sample points of shapes(): 16 per half-wave of the highest sine "
           "term, ends included (as modes-shapes.csv).")
      .def(
          "shapes",
          [](const ModalBasis& b, const py::object& x_arg) {
            const py::array_t<double, py::array::forcecast> x =
                x_arg.is_none() ? shape_positions(b)
                                : py::array_t<double, py::array::forcecast>::ensure(x_arg);
            if (!x || x.ndim() != 1)
              throw py::value_error("x must be a 1-D array of positions (m)");
            const auto n = x.shape(0);
            py::array_t<double> y({static_cast<py::ssize_t>(b.num_modes()),
                                   static_cast<py::ssize_t>(b.num_wires), n});
            auto out = y.mutable_unchecked<3>();
            const double* in = x.data();
            for (int i = 0; i < b.num_modes(); ++i) {
              for (int w = 0; w < b.num_wires; ++w) {
                for (py::ssize_t k = 0; k < n; ++k) out(i, w, k) = b.shape(i, w, in[k]);
              }
            }
            return y;
          },
          py::arg("x") = py::none(),
          "Sampled shapes of every kept mode on every wire: array (N, W, len(x)); x (m) "
          "defaults to shape_positions().")
      .def(
          "wire_coefficients",
          [](const ModalBasis& b, int wire) -> Eigen::MatrixXd {
            check_index(wire, b.num_wires, "wire");
            return b.wire_coefficients(wire);
          },
          py::arg("wire"), "Sine coefficients of the mode shapes on one wire: (M, N).")
      .def("__repr__", [](const ModalBasis& b) {
        return "<pantosim.ModalBasis " + std::to_string(b.num_modes()) +
               " modes, M = " + std::to_string(b.sine_terms) + ">";
      });
  m.def("compute_modes", py::overload_cast<const CatenaryModel&>(&compute_modes), py::arg("model"),
        "Solve K phi = omega^2 M phi and keep the physical modes the model's modal spec asks "
        "for. Raises InputError (\"catenary.modal.num_modes\") when fewer exist.",
        py::call_guard<py::gil_scoped_release>());
  m.def("compute_modes", py::overload_cast<const CatenaryModel&, const ModalSpec&>(&compute_modes),
        py::arg("model"), py::arg("modal"), "Same, with another ModalSpec.",
        py::call_guard<py::gil_scoped_release>());
  m.def("bare_wire_frequency_hz", &bare_wire_frequency_hz, py::arg("wire"), py::arg("length"),
        py::arg("m"),
        "Hz, frequency of sine term m on one wire alone: (m / 2L) sqrt(T/rho + EI (m pi / L)^2 / "
        "rho).");

  // ---- finite elements ------------------------------------------------------------------------
  py::class_<RayleighDamping>(m, "RayleighDamping", "Rayleigh damping C = alpha M + beta K.")
      .def_readonly("alpha", &RayleighDamping::alpha, "1/s, the mass coefficient")
      .def_readonly("beta", &RayleighDamping::beta, "s, the stiffness coefficient")
      .def_readonly("from_ratio", &RayleighDamping::from_ratio,
                    "True: from damping_ratio at damping_frequencies");
  m.def("rayleigh_damping", &rayleigh_damping, py::arg("fe"),
        "The Rayleigh alpha and beta of an FeSpec: as given, or from damping_ratio at the two "
        "damping_frequencies.");
  m.def("rayleigh_damping_ratio", &rayleigh_damping_ratio, py::arg("alpha"), py::arg("beta"),
        py::arg("frequency_hz"), "zeta(f) = alpha / (2 w) + beta w / 2, w = 2 pi f.");

  py::class_<FeModel>(m, "FeModel",
                      "The meshed and assembled FE catenary (catenary.method = \"fe\"), from "
                      "build_fe_model(); read-only.")
      .def_readonly("catenary", &FeModel::catenary, "the checked line (CatenaryModel)")
      .def_readonly("fe", &FeModel::fe, "the FeSpec it was meshed with")
      .def_readonly("num_dofs", &FeModel::num_dofs, "n, degrees of freedom")
      .def_readonly("bandwidth", &FeModel::bandwidth, "half-bandwidth of the matrices")
      .def_readonly("contact_wires", &FeModel::contact_wires, "wires the pantographs touch")
      .def_property_readonly(
          "dof_position",
          [](const py::object& self) {
            return array_view(self.cast<const FeModel&>().dof_position, self);
          },
          "m, (n,), x of each DOF's node")
      .def_readonly("dof_wire", &FeModel::dof_wire, "wire of each DOF")
      .def_property_readonly(
          "dof_is_rotation",
          [](const FeModel& f) {
            py::array_t<bool> a(static_cast<py::ssize_t>(f.dof_is_rotation.size()));
            bool* out = a.mutable_data();
            for (std::size_t i = 0; i < f.dof_is_rotation.size(); ++i)
              out[i] = f.dof_is_rotation[i] != 0;
            return a;
          },
          "bool, (n,): True for a rotation DOF (a copy)")
      .def("__repr__", [](const FeModel& f) {
        return "<pantosim.FeModel " + std::to_string(f.num_dofs) + " DOFs, bandwidth " +
               std::to_string(f.bandwidth) + ">";
      });
  m.def("build_fe_model", &build_fe_model, py::arg("spec"),
        "Check a CatenarySpec by the FE rules and mesh and assemble it (docs/fe-model.md).",
        py::call_guard<py::gil_scoped_release>());

  py::class_<FeDropperStatics>(m, "FeDropperStatics", "One dropper at static equilibrium.")
      .def_readonly("position", &FeDropperStatics::position, "m")
      .def_readonly("force", &FeDropperStatics::force, "N, tension from the full static solve")
      .def_readonly("design_force", &FeDropperStatics::design_force,
                    "N, tension form-finding asked of it")
      .def_readonly("length", &FeDropperStatics::length, "m, upper minus lower static height")
      .def_readonly("unstretched_length", &FeDropperStatics::unstretched_length, "m")
      .def_readonly("stiffness", &FeDropperStatics::stiffness, "N/m in tension")
      .def_readonly("mass", &FeDropperStatics::mass, "kg")
      .def_readonly("elongation", &FeDropperStatics::elongation, "m")
      .def_readonly("taut", &FeDropperStatics::taut, "carries tension at static equilibrium");
  py::class_<FeRegistrationStatics>(m, "FeRegistrationStatics",
                                    "One steady arm at static equilibrium.")
      .def_readonly("position", &FeRegistrationStatics::position, "m")
      .def_readonly("reaction", &FeRegistrationStatics::reaction, "N, upward on the wire")
      .def_readonly("angle", &FeRegistrationStatics::angle, "rad, arm below the horizontal")
      .def_readonly("stiffness", &FeRegistrationStatics::stiffness, "N/m, vertical at the wire")
      .def_readonly("mass", &FeRegistrationStatics::mass, "kg, the arm's mass at the wire")
      .def_readonly("height", &FeRegistrationStatics::height, "m, static height of the wire");
  py::class_<FeStatics>(m, "FeStatics", "The static state of the FE line under gravity.")
      .def_readonly("displacement", &FeStatics::displacement,
                    "m / rad, (n,): static w from each wire's design line")
      .def_readonly("droppers", &FeStatics::droppers, "FeDropperStatics per dropper")
      .def_readonly("registrations", &FeStatics::registrations,
                    "FeRegistrationStatics per steady arm")
      .def_readonly("support_reactions", &FeStatics::support_reactions,
                    "N, upward on the wire, per support")
      .def_readonly("profile_error", &FeStatics::profile_error,
                    "m, max |static - design| lower-wire height at the droppers")
      .def_readonly("iterations", &FeStatics::iterations, "dropper-state iterations")
      .def_readonly("num_slack", &FeStatics::num_slack, "droppers slack at static equilibrium")
      .def("height", &FeStatics::height, py::arg("model"), py::arg("wire"), py::arg("x"),
           "m, static height of wire `wire` at x.");
  m.def("solve_fe_statics", &solve_fe_statics, py::arg("model"),
        "Form-find the droppers and solve the statics under gravity.",
        py::call_guard<py::gil_scoped_release>());
  py::class_<FeModes>(m, "FeModes", "The lowest natural modes of the FE line, every dropper taut.")
      .def_readonly("omega", &FeModes::omega, "rad/s, ascending")
      .def_readonly("shapes", &FeModes::shapes, "(n, N), M-orthonormal")
      .def_readonly("iterations", &FeModes::iterations,
                    "Lanczos restarts, summed over the slices (0: solved dense)")
      .def_readonly("max_hz", &FeModes::max_hz, "compute_fe_modes_below(): its max_hz (else inf)")
      .def_readonly("modes_below", &FeModes::modes_below,
                    "the modes up to max_hz, counted (more than listed when max_modes capped them)")
      .def_property_readonly(
          "frequencies_hz",
          [](const FeModes& f) {
            py::array_t<double> out(f.omega.size());
            auto o = out.mutable_unchecked<1>();
            for (Eigen::Index i = 0; i < f.omega.size(); ++i)
              o(i) = f.frequency_hz(static_cast<int>(i));
            return out;
          },
          "Hz, (N,)")
      .def("frequency_hz", &FeModes::frequency_hz, py::arg("i"), "Hz, mode i (0-based)");
  m.def("compute_fe_modes", &compute_fe_modes, py::arg("model"), py::arg("statics"),
        py::arg("num_modes"), py::arg("tolerance") = 1e-10,
        "The num_modes lowest modes of the FE line about its statics (shift-and-invert Lanczos "
        "on counted slices of the spectrum; tolerance: its relative residual).",
        py::call_guard<py::gil_scoped_release>());

  m.def("compute_fe_modes_below", &compute_fe_modes_below, py::arg("model"), py::arg("statics"),
        py::arg("max_hz"), py::arg("max_modes") = 1000,
        "Every mode of the FE line up to max_hz (as pantosim modes for an FE case).",
        py::call_guard<py::gil_scoped_release>());
  m.def("expand_layout", &expand_layout, py::arg("spec"),
        "The CatenarySpec with its layout helpers (overlaps, stitch wires) expanded into "
        "wires, droppers, supports, steady arms and point masses.");

  // ---- a line by either method ----------------------------------------------------------------
  py::class_<ModalLine>(m, "ModalLine",
                        "catenary.method = \"modal\": the compiled line and its kept modes.")
      .def_readonly("model", &ModalLine::model, "CatenaryModel")
      .def_readonly("modes", &ModalLine::modes, "ModalBasis");
  py::class_<FeLine>(m, "FeLine", "catenary.method = \"fe\": the mesh and its static equilibrium.")
      .def_readonly("model", &FeLine::model, "FeModel")
      .def_readonly("statics", &FeLine::statics, "FeStatics");
  py::class_<CatenaryLine>(m, "CatenaryLine",
                           "A catenary built by the method its spec names, ready to run "
                           "(build_line()).")
      .def_property_readonly("method", &CatenaryLine::method_name, "\"modal\" or \"fe\"")
      .def_property_readonly("catenary", &CatenaryLine::catenary,
                             py::return_value_policy::reference_internal,
                             "the checked line (CatenaryModel), whatever the method")
      .def_property_readonly("modal", &CatenaryLine::modal,
                             py::return_value_policy::reference_internal,
                             "the ModalLine, or None for an FE line")
      .def_property_readonly("fe", &CatenaryLine::fe, py::return_value_policy::reference_internal,
                             "the FeLine, or None for a modal line")
      .def("is_fe", &CatenaryLine::is_fe)
      .def("__repr__", [](const CatenaryLine& l) {
        return "<pantosim.CatenaryLine " + l.method_name() + ": " +
               std::string(py::repr(py::str(l.catenary().name))) + ">";
      });
  m.def("build_line", &build_line, py::arg("spec"),
        "Check a CatenarySpec and build it by its method: the modal line and its modes, or the "
        "FE mesh and its statics. The one entry point for runs of either method.",
        py::call_guard<py::gil_scoped_release>());
}

}  // namespace pantosim::python
