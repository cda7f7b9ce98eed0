#pragma once
/// The scenario's `operator:` section as the virtual operator's timeline.
#include <memory>

#include "clever/operator/virtual_operator.h"
#include "clever/scenario/scenario.h"

namespace clever::runner {

std::unique_ptr<op::VirtualOperator> BuildOperator(const scenario::Scenario& s, double dt_s);

}  // namespace clever::runner
