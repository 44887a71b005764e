#include "pantosim/catenary/line.hpp"

#include <utility>

namespace pantosim {

const CatenaryModel& CatenaryLine::catenary() const {
  if (const FeLine* line = fe()) return line->model.catenary;
  return std::get<ModalLine>(method).model;
}

std::string CatenaryLine::method_name() const { return is_fe() ? "fe" : "modal"; }

CatenaryLine build_line(const CatenarySpec& spec) {
  if (spec.method == "fe") {
    FeModel model = build_fe_model(spec);
    FeStatics statics = solve_fe_statics(model);
    FeLine line;
    line.model = std::move(model);
    line.statics = std::move(statics);
    return {std::move(line)};
  }
  CatenaryModel model = build_catenary(spec);
  ModalBasis modes = compute_modes(model);
  return {ModalLine{std::move(model), std::move(modes)}};
}

}  // namespace pantosim
