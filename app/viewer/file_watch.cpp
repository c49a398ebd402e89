#include "file_watch.hpp"

namespace whitted::viewer {

FileWatch::Entry FileWatch::stat(const std::filesystem::path& p) {
    Entry e;
    e.path = p;
    std::error_code ec;
    e.time = std::filesystem::last_write_time(p, ec);
    if (ec) return e;
    e.size = std::filesystem::file_size(p, ec);
    e.exists = !ec;
    return e;
}

void FileWatch::watch(const std::vector<std::filesystem::path>& files) {
    entries_.clear();
    for (const auto& f : files) entries_.push_back(stat(f));
}

bool FileWatch::changed() {
    bool any = false;
    for (auto& e : entries_) {
        Entry now = stat(e.path);
        if (now.exists != e.exists || now.time != e.time || now.size != e.size) {
            e = now;
            any = true;
        }
    }
    return any;
}

}  // namespace whitted::viewer
