#pragma once
/// \file
/// What every translation unit of the pantosim._pantosim extension shares: the pybind11
/// includes, the opaque vector types (which must be declared identically everywhere), and the
/// small helpers that turn library values into NumPy arrays and Python callbacks into library
/// callbacks. No physics here: every number comes from the library.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <pybind11/stl_bind.h>

#include <string>
#include <vector>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/case/case.hpp"
#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/catenary_spec.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/pantograph/pantograph_spec.hpp"
#include "pantosim/simulation/history.hpp"
#include "pantosim/simulation/simulation.hpp"
#include "pantosim/study/sweep.hpp"

// Vectors of structs that Python edits in place (case.catenary.wires[0].tension = ...) or that
// are too large to copy on each access (histories, snapshots) are bound as opaque list types.
// Vectors of numbers and strings convert to and from Python lists.
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::WireSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::SupportSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::DropperSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::PointMassSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::PantographStageSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::StripSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::PantographSpec>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::MovingPantograph>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::PantographHistory>)
PYBIND11_MAKE_OPAQUE(std::vector<pantosim::WireSnapshot>)

namespace pantosim::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_specs(py::module_& m);
// Parts of bind_specs(), in files of their own (it calls them first, in this order).
void bind_line_specs(py::module_& m);
void bind_line_spec_lists(py::module_& m);
void bind_catenary_specs(py::module_& m);
void bind_pantograph_specs(py::module_& m);
void bind_catenary(py::module_& m);
void bind_simulation(py::module_& m);
void bind_study(py::module_& m);

/// A read-only 1-D NumPy view of `values`, kept alive by `owner` (the Python object holding
/// the vector).
py::array_t<double> array_view(const std::vector<double>& values, py::handle owner);

/// A 2-D NumPy copy of rows of equal length ([row][column]); rows of other lengths are an error.
py::array_t<double> array_2d(const std::vector<std::vector<double>>& rows);

/// A library progress callback that calls `callback(fraction)` (when not None) with the GIL
/// held and turns a pending KeyboardInterrupt into an exception that stops the run. The
/// returned function holds `callback` without a reference: the caller keeps it alive.
ProgressCallback progress_callback(py::handle callback);

/// Overrides from Python: None, a dict {key: value}, one "KEY=VALUE" text, or a sequence of
/// Override objects, "KEY=VALUE" texts and (key, value) pairs. Values that are not strings are
/// written as TOML value text (toml_value); strings are TOML value text already.
std::vector<Override> to_overrides(py::handle overrides);

/// TOML value text of a Python value: bool, int, float, str (as given) or a sequence of them.
std::string toml_value(py::handle value);

/// A controller written in Python: `callable(sensors) -> float` (N, the actuator force
/// demand), called with the GIL held at every control instant.
class PythonController final : public Controller {
 public:
  explicit PythonController(py::object callable);
  ~PythonController() override;
  std::unique_ptr<Controller> clone() const override;
  void reset() override;
  double command(const ControllerSensors& sensors) override;

 private:
  py::object callable_;
};

/// The controllers a Python caller gives: None, a dict {pantograph index: callable} or a list
/// (None entries keep the case's). `owned` keeps them alive; the pointers are for the library.
std::vector<const Controller*> to_controllers(const py::object& controllers,
                                              std::vector<std::unique_ptr<Controller>>& owned);

}  // namespace pantosim::python
