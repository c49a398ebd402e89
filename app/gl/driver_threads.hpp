// llvmpipe's rasterizer threads (one a core), each kept on a core of its
// own. Linux wakes a sleeping thread on the core of the thread that wakes
// it, so after a compile (a second or more on the main thread's core) both
// threads run on that one core until the balancer parts them, about 100 ms
// later: the viewer's start-up pass of the seed scene took 13.5 ms at depth
// 0 against 7.0 ms once they were parted, and `render`'s one frame 5 or 9
// ms from run to run. The cores are those the process may use (taskset
// chooses them).
#pragma once

#include <string>

namespace whitted::gl {

// For the current context's renderer: pins each thread named llvmpipe-K to
// the K-th allowed core (modulo their number). Returns the threads pinned
// (0 for another driver, or with one core allowed).
int spread_driver_threads(const std::string& renderer);

}  // namespace whitted::gl
