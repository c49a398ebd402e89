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
    const std::filesystem::path normal = p.lexically_normal();
    std::error_code ec;
    const std::filesystem::path cwd = std::filesystem::current_path(ec);
    const bool inside = !ec && cwd.has_relative_path() && normal != cwd && is_within(normal, cwd);
    if (normal.is_relative() || !inside) return printable(normal.string());
    return printable(normal.lexically_relative(cwd).string());
}

}  // namespace whitted
