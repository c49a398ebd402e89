// The viewer's errors: the last one (shown in the panel, cleared when its
// source works again), the latest hundred (the summary's `errors`), each
// also on stderr as it happens.
#pragma once

#include <iostream>
#include <string>
#include <vector>

#include "core/printable.hpp"

namespace whitted::viewer {

class ErrorLog {
public:
    void report(const std::string& source, const std::string& message) {
        source_ = source;
        last_ = message;
        all_.push_back(message);
        if (all_.size() > 100) all_.erase(all_.begin());  // a long session keeps the latest
        std::cerr << "whitted: " << printable(message, /*keep_newlines=*/true) << "\n";
    }
    // The last error is gone when it came from one of these sources.
    void clear(std::initializer_list<const char*> sources) {
        for (const char* s : sources)
            if (source_ == s) last_.clear();
    }
    const std::string& last() const { return last_; }
    const std::vector<std::string>& all() const { return all_; }

private:
    std::string last_, source_;
    std::vector<std::string> all_;
};

}  // namespace whitted::viewer
