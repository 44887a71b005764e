/// \file
/// The list types of the line's element specs (WireSpecList, ...), for bind_specs()
/// (bind_specs.cpp).

#include "spec_binding.hpp"

namespace pantosim::python {

void bind_line_spec_lists(py::module_& m) {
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
}

}  // namespace pantosim::python
