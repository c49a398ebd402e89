#include "image_plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

#include "error.hpp"

namespace whitted {

namespace {

std::vector<std::filesystem::path> candidates() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    const std::filesystem::path dir = exe.parent_path();
    return {dir.parent_path() / "lib" / kImagePluginName, dir / kImagePluginName};
}

struct Loaded {
    const whitted_image_plugin* plugin = nullptr;
    std::string failure;  // why it could not be loaded, with the paths tried
};

Loaded load() {
    Loaded l;
    std::string tried;
    for (const auto& path : candidates()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += (tried.empty() ? "" : ", ") + path.string() + " (missing)";
            continue;
        }
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = ::dlerror();
            tried += (tried.empty() ? "" : ", ") + path.string() + " (" + (why ? why : "cannot be opened") + ")";
            continue;
        }
        auto entry = reinterpret_cast<whitted_image_plugin_fn>(::dlsym(handle, WHITTED_IMAGE_PLUGIN_SYMBOL));
        const whitted_image_plugin* p = entry ? entry() : nullptr;
        if (!p || p->abi != WHITTED_IMAGE_PLUGIN_ABI) {
            tried += (tried.empty() ? "" : ", ") + path.string() + " (not a plugin of this whitted version)";
            ::dlclose(handle);
            continue;
        }
        l.plugin = p;  // stays open for the life of the process
        return l;
    }
    l.failure = tried.empty() ? std::string("the executable's directory is unknown") : tried;
    return l;
}

}  // namespace

const whitted_image_plugin& image_plugin(const std::string& need) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    if (!loaded.plugin)
        throw EnvironmentError({.reason = need + " needs whitted's OpenImageIO plugin " + kImagePluginName + ", which cannot be loaded: " + loaded.failure,
                                .fix = "build it (cmake --build build --target whitted_oiio) or install OpenImageIO (Debian: libopenimageio-dev), "
                                       "or use a .png or .exr file"});
    return *loaded.plugin;
}

}  // namespace whitted
