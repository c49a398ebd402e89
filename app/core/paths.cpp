#include "paths.hpp"

#include "printable.hpp"

namespace whitted {

bool is_within(const std::filesystem::path& inner, const std::filesystem::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
        if (o->empty() && std::next(o) == outer.end()) break;  // a trailing '/'
        if (i == inner.end() || *i != *o) return false;
    }
    return true;
}

std::filesystem::path resolved(const std::filesystem::path& p) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(p, ec);
    if (ec) return p.lexically_normal();
    std::filesystem::path r = std::filesystem::weakly_canonical(absolute, ec);
    return ec ? absolute.lexically_normal() : r;
}

std::string display_path(const std::filesystem::path& p) {
    std::error_code ec;
    auto rel = std::filesystem::proximate(p, ec);
    if (ec || rel.empty()) return printable(p.string());
    std::string r = rel.string();
    return printable(r.size() < p.string().size() ? r : p.string());
}

}  // namespace whitted
