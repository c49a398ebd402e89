#include "data_files.hpp"

#include <cstdlib>
#include <string>
#include <vector>

#include "error.hpp"
#include "paths.hpp"
#include "printable.hpp"

namespace whitted {

std::filesystem::path shader_dir() {
    // The tracer and its library: a folder without lib/ is a broken
    // installation, not a shader directory.
    auto ok = [](const std::filesystem::path& d) {
        std::error_code ec;
        return std::filesystem::is_regular_file(d / "whitted.frag.glsl", ec) && std::filesystem::is_regular_file(d / "lib" / "prelude.glsl", ec);
    };
    if (const char* env = std::getenv("WHITTED_SHADER_DIR"); env && *env) {
        if (ok(env)) return env;
        throw EnvironmentError({.reason = "WHITTED_SHADER_DIR=" + printable(env) + " holds no whitted.frag.glsl with its lib/ folder"});
    }
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        auto installed = exe.parent_path().parent_path() / "share" / "whitted" / "shaders";
        if (ok(installed)) return installed;
        std::error_code e2;
        if (std::filesystem::is_regular_file(installed / "whitted.frag.glsl", e2))
            throw EnvironmentError({.reason = display_path(installed) + " holds whitted.frag.glsl without its lib/ folder: the installation is incomplete",
                                    .fix = "install whitted again (cmake --install) or set WHITTED_SHADER_DIR to a whole shaders/ folder"});
    }
    std::filesystem::path source_tree = WHITTED_SOURCE_SHADER_DIR;
    if (ok(source_tree)) return source_tree;
    throw EnvironmentError({.reason = "cannot find the shaders (whitted.frag.glsl and its lib/ folder; the installation is incomplete?)",
                            .fix = "reinstall whitted or set WHITTED_SHADER_DIR to the shaders/ directory"});
}

std::filesystem::path data_file(const std::filesystem::path& relative) {
    std::vector<std::filesystem::path> roots;
    try {
        roots.push_back(shader_dir().parent_path());
    } catch (const Error&) {
        // No shaders: the other places may still hold the data.
    }
    std::error_code ec;
    if (auto exe = std::filesystem::read_symlink("/proc/self/exe", ec); !ec)
        roots.push_back(exe.parent_path().parent_path() / "share" / "whitted");
    roots.push_back(std::filesystem::path(WHITTED_SOURCE_SHADER_DIR).parent_path());
    for (const auto& root : roots)
        if (std::filesystem::exists(root / relative, ec)) return root / relative;
    return roots.front() / relative;
}

}  // namespace whitted
