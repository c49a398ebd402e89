// libFuzzer target: arbitrary bytes as a scene file. A whitted::Error is the
// expected answer to bad input; any other exception escaping, a crash, a hang
// or a sanitizer report is a bug in the loader (docs/hardening.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include <glm/geometric.hpp>

#include "core/camera.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/scene_loader.hpp"

namespace {

// The scene "lives" in an empty private directory, so relative panorama
// paths resolve to nothing; absolute ones still reach the file system, which
// is what the loader's own checks (regular files only) must cope with.
std::filesystem::path g_dir;

void remove_dir() {
    std::error_code ec;
    std::filesystem::remove_all(g_dir, ec);
}

[[noreturn]] void invariant_failed(const char* what) {
    std::fprintf(stderr, "scene_fuzzer: accepted scene breaks an invariant: %s\n", what);
    std::abort();
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// What every accepted scene must satisfy (docs/scene-format.md).
void check(const whitted::Scene& s) {
    if (!finite3(s.camera.position) || !finite3(s.camera.look_at) || !finite3(s.camera.up))
        invariant_failed("camera vector not finite");
    if (!(s.camera.vfov_degrees > 0.0 && s.camera.vfov_degrees < 180.0)) invariant_failed("vfov out of range");
    // Every renderer starts from this basis: it must be three unit vectors.
    const whitted::CameraBasis b = whitted::camera_basis(s.camera, s.width, s.height);
    for (const glm::dvec3& v : {b.forward, b.right, b.up})
        if (!finite3(v) || std::abs(glm::length(v) - 1.0) > 1e-6) invariant_failed("camera basis not orthonormal");
    for (const auto& sp : s.spheres) {
        if (!finite3(sp.center) || !(sp.radius > 0.0) || !std::isfinite(sp.radius)) invariant_failed("bad sphere");
        if (sp.material < 0 || static_cast<std::size_t>(sp.material) >= s.materials.size())
            invariant_failed("sphere material index out of range");
    }
    if (s.checkerboard)
        for (int m : s.checkerboard->materials)
            if (m < 0 || static_cast<std::size_t>(m) >= s.materials.size())
                invariant_failed("checkerboard material index out of range");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "whitted-fuzz-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) {
        std::perror("scene_fuzzer: mkdtemp");
        std::abort();
    }
    g_dir = tmpl;
    std::atexit(remove_dir);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    whitted::Inputs inputs;  // one run each: nothing carries over between inputs
    try {
        check(whitted::parse_scene(text, g_dir / "scene.json", inputs));
    } catch (const whitted::Error&) {
        // Rejected with a message: the expected outcome for bad input.
    }
    return 0;
}
