#pragma once
/// \file
/// run_case(): the whole data flow for one case, case -> model -> modes -> simulation ->
/// statistics, with every InputError located in the case file.

#include <vector>

#include "pantosim/analysis/contact_statistics.hpp"
#include "pantosim/catenary/catenary_model.hpp"
#include "pantosim/catenary/modes.hpp"
#include "pantosim/io/case.hpp"
#include "pantosim/simulation/simulate.hpp"

namespace pantosim {

struct CaseResult {
  CatenaryModel model;                ///< compiled catenary
  ModalBasis modes;                   ///< kept modes
  SimulationResult simulation;        ///< histories and snapshots
  std::vector<ContactStatistics> statistics;  ///< one per pantograph, over run.window
};

/// Build and check everything a case names without running it (pantosim check).
void check_case(const Case& c);

/// Run one case. Throws InputError (located in the case) or SimulationError.
CaseResult run_case(const Case& c, const ProgressCallback& progress = {});

}  // namespace pantosim
