#include "driver_threads.hpp"

#include <sched.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <vector>

namespace whitted::gl {

int spread_driver_threads(const std::string& renderer) {
    if (renderer.find("llvmpipe") == std::string::npos) return 0;
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return 0;
    std::vector<int> cores;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &allowed)) cores.push_back(c);
    if (cores.size() < 2) return 0;
    int pinned = 0;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream in(task.path() / "comm");
        std::string comm;
        if (!std::getline(in, comm) || comm.rfind("llvmpipe-", 0) != 0) continue;
        int k = 0, tid = 0;
        const std::string tid_text = task.path().filename().string();
        if (std::from_chars(comm.data() + 9, comm.data() + comm.size(), k).ec != std::errc{} ||
            std::from_chars(tid_text.data(), tid_text.data() + tid_text.size(), tid).ec != std::errc{} || k < 0)
            continue;
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cores[static_cast<std::size_t>(k) % cores.size()], &one);
        if (sched_setaffinity(tid, sizeof one, &one) == 0) ++pinned;
    }
    return pinned;
}

}  // namespace whitted::gl
