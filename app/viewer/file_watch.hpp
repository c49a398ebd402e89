// Hot reload: notices when files change on disk (by modification time and
// size, polled; cheap enough to do every frame).
#pragma once

#include <filesystem>
#include <vector>

namespace whitted::viewer {

class FileWatch {
public:
    // Starts watching exactly these files (their current state is "seen").
    void watch(const std::vector<std::filesystem::path>& files);
    // True once per change since the last call.
    bool changed();

private:
    struct Entry {
        std::filesystem::path path;
        std::filesystem::file_time_type time;
        std::uintmax_t size = 0;
        bool exists = false;
    };
    static Entry stat(const std::filesystem::path& p);
    std::vector<Entry> entries_;
};

}  // namespace whitted::viewer
