// The sweep as SVG plots.
#pragma once

#include <string>

#include "bench/sweep.hpp"

namespace whitted::bench {

// Frame time (log x) against mean error (symlog y), one colour per scene,
// the Pareto front drawn and labelled.
std::string pareto_svg(const SweepResult& result, const std::string& title);
// Frame time against the number of spheres (log-log), one line per resolution
// and program; empty when the sweep has a single sphere count.
std::string scaling_svg(const SweepResult& result);

}  // namespace whitted::bench
