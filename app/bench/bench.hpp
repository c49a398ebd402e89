// `whitted bench`, one header for its front end: the sweep (sweep.hpp), the
// option lists (list_parsing.hpp), the generated scenes
// (scene_generator.hpp), the Pareto front (pareto.hpp), the CSV and JSON
// files (result_files.hpp) and the SVG plots (plots.hpp).
#pragma once

#include "bench/list_parsing.hpp"
#include "bench/pareto.hpp"
#include "bench/plots.hpp"
#include "bench/result_files.hpp"
#include "bench/scene_generator.hpp"
#include "bench/sweep.hpp"
#include "bench/time_model.hpp"
