#include "pantosim/pantograph/pantograph_spec.hpp"

namespace pantosim {

// Thesis Table 4.2 (August Stemmann pantograph). Frame-base stiffness is zero.
PantographSpec thesis_prototype_1() {
  PantographSpec p;
  p.name = "Prototype #1 (thesis Table 4.2)";
  p.static_uplift = 90.0;
  p.contact_stiffness = 82.3e3;
  p.stages = {{.name = "frame", .mass = 25.0, .stiffness = 0.0, .damping = 1.0},
              {.name = "head", .mass = 13.1, .stiffness = 9.58e3, .damping = 300.0}};
  return p;
}

// Thesis Table 4.3 (Faiveley pantograph).
PantographSpec thesis_prototype_2() {
  PantographSpec p;
  p.name = "Prototype #2 (thesis Table 4.3)";
  p.static_uplift = 90.0;
  p.contact_stiffness = 82.3e3;
  p.stages = {{.name = "frame", .mass = 17.2, .stiffness = 0.0, .damping = 30.0},
              {.name = "head", .mass = 9.1, .stiffness = 7.0e3, .damping = 130.0}};
  return p;
}

}  // namespace pantosim
