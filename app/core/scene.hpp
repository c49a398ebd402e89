// The scene model: what a scene file says, in double precision, with every
// default of docs/scene-format.md applied. Shared by the GL path, the CPU
// reference and the viewer; it knows nothing of OpenGL.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

namespace whitted {

using Color = glm::dvec3;  // linear, per channel, non-negative

struct Camera {
    glm::dvec3 position{0.0};
    glm::dvec3 look_at{0.0, 0.0, 1.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double vfov_degrees = 45.0;
};

// Which shading model the frame follows (docs/model.md).
enum class Model { Whitted, Course };

// The course model's three simplifications (docs/course-mode.md). A scene's
// "model": "course" takes all three; the CLI's --course-only picks some, to
// show what each one costs.
struct CourseSimplifications {
    bool shadow = true;  // a shadowed light keeps 0.2 of its term, whatever is in the way
    bool index = true;   // the index toggles between 1 and the material's, with the normal flipped
    bool tir = true;     // a totally reflected transmitted ray is dropped
};

struct TraceSettings {
    int max_depth = 8;
    int aa = 1;              // aa x aa regular grid per pixel
    double min_weight = 0.0; // adaptive depth threshold (POV-Ray's adc_bailout)
    Model model = Model::Whitted;
    CourseSimplifications course;  // which apply when model is Course

    bool course_shadow() const { return model == Model::Course && course.shadow; }
    bool course_index() const { return model == Model::Course && course.index; }
    bool course_drops_tir() const { return model == Model::Course && course.tir; }

    // "whitted", "course", or "course (index, tir)" when only some apply.
    std::string model_label() const {
        if (model == Model::Whitted) return "whitted";
        if (course.shadow && course.index && course.tir) return "course";
        std::string parts;
        for (auto [on, name] : {std::pair{course.shadow, "shadow"}, {course.index, "index"}, {course.tir, "tir"}})
            if (on) parts += (parts.empty() ? "" : ", ") + std::string(name);
        return "course (" + (parts.empty() ? std::string("none") : parts) + ")";
    }
};

struct Material {
    std::string name;
    Color ka{0.0}, kd{0.0}, ks{0.0};
    double shininess = 1.0;
    Color kr{0.0}, kt{0.0};
    double ior = 1.0;

    bool reflective() const { return kr.x > 0.0 || kr.y > 0.0 || kr.z > 0.0; }
    bool transparent() const { return kt.x > 0.0 || kt.y > 0.0 || kt.z > 0.0; }
};

struct Light {
    glm::dvec3 position{0.0};
    Color color{1.0};
};

struct Sphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
    double thickness = 0.0;  // 0: solid; otherwise a hollow shell, inner radius = radius - thickness
    int material = 0;        // index into Scene::materials

    bool hollow() const { return thickness > 0.0; }
    double inner_radius() const { return radius - thickness; }
};

struct Checkerboard {
    double height = 0.0;
    double size = 1.0;
    std::optional<double> extent{};  // board covers |x| <= E and |z| <= E; nullopt: infinite
    int materials[2] = {0, 0};
};

// An equirectangular image, RGB float, row 0 at the top (v = 0).
struct Panorama {
    std::filesystem::path path;
    int width = 0, height = 0;
    std::vector<float> texels;  // width * height * 3
};

struct Scene {
    std::filesystem::path file;  // where it was loaded from (for messages)
    Camera camera;
    int width = 640, height = 480;
    TraceSettings trace;
    Color background{0.0};
    Color ambient{0.0};
    std::optional<Panorama> panorama;
    std::vector<Light> lights;
    std::vector<Material> materials;
    std::vector<Sphere> spheres;
    std::optional<Checkerboard> checkerboard;
};

// The range of a setting that a scene file, a command-line flag and a viewer
// script command can each set: all three check against this one table, and
// their help texts are made from it.
template <class T>
struct Range {
    T lo, hi;
    bool contains(T v) const { return v >= lo && v <= hi; }
    std::string text() const { return number(lo) + " to " + number(hi); }             // "0 to 64"
    std::string between() const { return "between " + number(lo) + " and " + number(hi); }  // for "must be ..."
    static std::string number(T v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
        return buf;
    }
};

// Larger images are rendered in tiles, so the side's bound is about memory,
// not the GL viewport.
inline constexpr Range<int> kImageSide{1, 16384};
inline constexpr Range<int> kDepthRange{0, 64};
inline constexpr Range<int> kAARange{1, 16};
inline constexpr Range<double> kMinWeightRange{0.0, 1.0};
inline constexpr int kMaxImageSide = kImageSide.hi;
inline constexpr int kMaxDepth = kDepthRange.hi;
inline constexpr int kMaxAA = kAARange.hi;

}  // namespace whitted
