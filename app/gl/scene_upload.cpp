#include "scene_upload.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>

#include "core/camera.hpp"
#include "core/glsl_text.hpp"
#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/printable.hpp"
#include "scene_layout.hpp"
#include "sphere_bvh.hpp"

namespace whitted::gl {
namespace {

Vec4 vec4(const glm::dvec3& v, double w = 0.0) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z), static_cast<float>(w)};
}

void put3(float (&out)[3], const glm::dvec3& v) {
    out[0] = static_cast<float>(v.x), out[1] = static_cast<float>(v.y), out[2] = static_cast<float>(v.z);
}

// x mod m in [0, m), in double: the checker's parity survives the shift.
double positive_mod(double x, double m) {
    double r = std::fmod(x, m);
    return r < 0.0 ? r + m : r;
}

}  // namespace

std::vector<std::byte> scene_block_bytes(const Scene& scene, const ProgramFeatures& f) {
    // Camera-relative coordinates: the subtraction happens here, in double.
    // The textbook variant keeps world coordinates, to show what that costs.
    const glm::dvec3 eye = f.naive ? glm::dvec3(0.0) : scene.camera.position;
    const CameraBasis cam = camera_basis(scene.camera, scene.width, scene.height);
    GpuHeader h;
    h.cam_origin = vec4(scene.camera.position - eye);
    h.cam_forward = vec4(cam.forward);
    h.cam_right = vec4(cam.right * (cam.tan_half_vfov * cam.aspect));
    h.cam_up = vec4(cam.up * cam.tan_half_vfov);
    h.background = vec4(scene.background, scene.panorama ? 1.0 : 0.0);
    h.ambient = vec4(scene.ambient);
    if (const auto& c = scene.checkerboard) {
        h.checker = {static_cast<float>(c->height - eye.y), static_cast<float>(c->size), c->extent ? 1.0f : 0.0f, 1.0f};
        if (c->extent) {
            const double e = *c->extent;
            h.checker_bounds = {static_cast<float>(-e - eye.x), static_cast<float>(e - eye.x),
                                static_cast<float>(-e - eye.z), static_cast<float>(e - eye.z)};
        }
        h.checker_phase = {static_cast<float>(positive_mod(eye.x, 2.0 * c->size)), 0.0f,
                           static_cast<float>(positive_mod(eye.z, 2.0 * c->size)), 0.0f};
        h.checker_materials = {c->materials[0], c->materials[1], 0, 0};
    }
    h.counts = {static_cast<std::int32_t>(scene.spheres.size()), static_cast<std::int32_t>(scene.lights.size()), 0, 0};
    h.trace_params = {static_cast<float>(scene.trace.min_weight), 0, 0, 0};

    std::vector<GpuLight> lights(static_cast<std::size_t>(f.light_capacity));
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        lights[i] = {vec4(scene.lights[i].position - eye), vec4(scene.lights[i].color)};
    std::vector<GpuMaterial> mats(static_cast<std::size_t>(f.material_capacity));
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        GpuMaterial& g = mats[i];
        put3(g.ka, m.ka), put3(g.kd, m.kd), put3(g.ks, m.ks), put3(g.kr, m.kr), put3(g.kt, m.kt);
        g.shininess = static_cast<float>(m.shininess);
        g.ior = static_cast<float>(m.ior);
    }
    std::vector<GpuSphere> spheres(static_cast<std::size_t>(f.sphere_capacity));
    for (std::size_t i = 0; !f.bvh && i < scene.spheres.size(); ++i) {  // with the hierarchy they live in a buffer texture
        const Sphere& s = scene.spheres[i];
        GpuSphere& g = spheres[i];
        put3(g.center, s.center - eye);
        g.radius = static_cast<float>(s.radius);
        g.inner_radius = static_cast<float>(s.hollow() ? s.inner_radius() : 0.0);
        g.material = static_cast<std::int32_t>(s.material);
    }
    std::vector<std::byte> bytes(sizeof(GpuHeader) + lights.size() * sizeof(GpuLight) + mats.size() * sizeof(GpuMaterial) +
                                 spheres.size() * sizeof(GpuSphere));
    std::byte* p = bytes.data();
    auto put = [&p](const void* src, std::size_t n) {
        std::memcpy(p, src, n);
        p += n;
    };
    put(&h, sizeof h);
    put(lights.data(), lights.size() * sizeof(GpuLight));
    put(mats.data(), mats.size() * sizeof(GpuMaterial));
    put(spheres.data(), spheres.size() * sizeof(GpuSphere));
    return bytes;
}

std::string scene_constants_glsl(const Scene& scene, const ProgramFeatures& f) {
    std::vector<std::byte> bytes = scene_block_bytes(scene, f);
    const BlockArrays at = block_arrays(f.light_capacity, f.material_capacity, f.sphere_capacity);
    if (at.end != bytes.size()) throw std::logic_error("scene_constants_glsl: the block's layout changed");
    // What the shader's copy_scene() takes from the block instead (lib/scene.glsl):
    // the camera, the board's plane, bounds and phase, min_weight, the
    // lights' positions and the spheres, but for each sphere's material and
    // whether it is hollow (its inner radius, which the shader only compares
    // with 0: the value it computes with is the block's).
    auto clear = [&](std::size_t offset, std::size_t n) { std::memset(bytes.data() + offset, 0, n); };
    for (std::size_t offset : {offsetof(GpuHeader, cam_origin), offsetof(GpuHeader, cam_forward), offsetof(GpuHeader, cam_right),
                               offsetof(GpuHeader, cam_up), offsetof(GpuHeader, checker), offsetof(GpuHeader, checker_bounds),
                               offsetof(GpuHeader, checker_phase), offsetof(GpuHeader, trace_params)})
        clear(offset, sizeof(Vec4));
    for (std::size_t i = 0; i < static_cast<std::size_t>(f.light_capacity); ++i) clear(at.lights + i * sizeof(GpuLight), 16);
    for (std::size_t i = 0; i < static_cast<std::size_t>(f.sphere_capacity); ++i) {
        const std::size_t sphere = at.spheres + i * sizeof(GpuSphere);
        clear(sphere + offsetof(GpuSphere, center), sizeof(GpuSphere::center) + sizeof(GpuSphere::radius));
    }
    // The viewer's program: the values its sliders edit stay in the block
    // too. Of a material's kr and kt the constant keeps only whether each is
    // zero (1 marks one that is not): the program then drops the secondary
    // rays a zero weight would cost, as the fully baked one does (a fifth of
    // a deep frame), and an edit changes its text only when a surface starts
    // or stops reflecting or transmitting.
    if (f.live_materials) {
        clear(offsetof(GpuHeader, background), sizeof(Vec4));
        clear(offsetof(GpuHeader, ambient), sizeof(Vec4));
        for (std::size_t i = 0; i < static_cast<std::size_t>(f.light_capacity); ++i)
            clear(at.lights + i * sizeof(GpuLight) + offsetof(GpuLight, color), 12);
        for (std::size_t i = 0; i < static_cast<std::size_t>(f.material_capacity); ++i) {
            std::byte* at_material = bytes.data() + at.materials + i * sizeof(GpuMaterial);
            GpuMaterial m;
            std::memcpy(&m, at_material, sizeof m);
            GpuMaterial marks{};
            for (auto [from, to] : {std::pair{m.kr, marks.kr}, std::pair{m.kt, marks.kt}})
                std::fill_n(to, 3, from[0] != 0.0f || from[1] != 0.0f || from[2] != 0.0f ? 1.0f : 0.0f);
            std::memcpy(at_material, &marks, sizeof marks);
        }
    }

    // One member, read at `offset` as the table says it is laid out.
    auto member = [&](const BlockMember& m, std::size_t offset) -> std::string {
        // Only the member's own bytes: a float at the end of the block has
        // no 12 more after it.
        const bool ints = m.type == GlslType::Int || m.type == GlslType::IVec4;
        const std::size_t n = m.type == GlslType::Float || m.type == GlslType::Int ? 1 : m.type == GlslType::Vec3 ? 3 : 4;
        float x[4] = {};
        std::int32_t k[4] = {};
        std::memcpy(x, bytes.data() + offset, 4 * n);
        std::memcpy(k, bytes.data() + offset, 4 * n);
        std::vector<std::string> parts;
        for (std::size_t i = 0; i < n; ++i) parts.push_back(ints ? std::to_string(k[i]) : float_literal(x[i]));
        return n == 1 ? parts[0] : std::string(ints ? "ivec" : "vec") + std::to_string(n) + "(" + joined(parts, ", ") + ")";
    };
    auto value = [&](const char* type, std::span<const BlockMember> members, std::size_t base) {
        std::string t = std::string(type) + "(";
        for (std::size_t i = 0; i < members.size(); ++i) t += (i ? ", " : "") + member(members[i], base + members[i].offset);
        return t + ")";
    };
    auto array = [&](const char* type, std::span<const BlockMember> members, std::size_t first, int count, std::size_t stride) {
        std::string t = std::string(type) + "[](";
        for (int i = 0; i < count; ++i) t += (i ? ", " : "") + value(type, members, first + static_cast<std::size_t>(i) * stride);
        return t + ")";
    };
    std::string s = "Scene(";
    for (const auto& m : kHeaderMembers) s += member(m, m.offset) + ", ";
    s += array("Light", kLightMembers, at.lights, f.light_capacity, sizeof(GpuLight)) + ", " +
         array("Material", kMaterialMembers, at.materials, f.material_capacity, sizeof(GpuMaterial)) + ", " +
         array("Sphere", kSphereMembers, at.spheres, f.sphere_capacity, sizeof(GpuSphere)) + ")";
    return s;
}

void SceneResources::upload_bvh(const Scene& scene, const ProgramFeatures& features) {
    const glm::dvec3 eye = features.naive ? glm::dvec3(0.0) : scene.camera.position;
    const SphereBvh bvh = build_sphere_bvh(scene.spheres, eye);
    if (bvh.depth > kBvhMaxDepth)
        throw EnvironmentError({.reason = "the sphere hierarchy is " + std::to_string(bvh.depth) + " levels deep, more than the shader's stack holds"});
    GLint max_texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &max_texels);
    const std::size_t texels = std::max(bvh.nodes.size(), bvh.spheres.size()) / 4;
    if (texels > static_cast<std::size_t>(max_texels))
        throw InputError({.subject = display_path(scene.file), .key = "spheres", .reason = "the sphere hierarchy needs " + std::to_string(texels) +
                          " texels, more than this GL's GL_MAX_TEXTURE_BUFFER_SIZE of " + std::to_string(max_texels) + " (" +
                          std::to_string(scene.spheres.size()) + " spheres)", .fix = "use fewer spheres"});
    const std::pair<const std::vector<float>*, int> parts[2] = {{&bvh.nodes, 0}, {&bvh.spheres, 1}};
    for (auto [data, i] : parts) {
        if (!bvh_buffers_[i]) glGenBuffers(1, &bvh_buffers_[i]);
        if (!bvh_textures_[i]) glGenTextures(1, &bvh_textures_[i]);
        glBindBuffer(GL_TEXTURE_BUFFER, bvh_buffers_[i]);
        glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(data->size() * sizeof(float)), data->data(), GL_STATIC_DRAW);
        glBindTexture(GL_TEXTURE_BUFFER, bvh_textures_[i]);
        glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, bvh_buffers_[i]);
    }
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
    check_errors("uploading the sphere hierarchy");
}

SceneResources::SceneResources(const Scene& scene, const ProgramFeatures& features) {
    GLint max_block = 0;
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &max_block);
    auto bytes = scene_block_bytes(scene, features);
    if (bytes.size() > static_cast<std::size_t>(max_block)) {
        // Blame the section that takes the most room, with its own fix.
        const std::size_t sphere_bytes = static_cast<std::size_t>(features.sphere_capacity) * sizeof(GpuSphere);
        const std::size_t light_bytes = static_cast<std::size_t>(features.light_capacity) * sizeof(GpuLight);
        const std::size_t material_bytes = static_cast<std::size_t>(features.material_capacity) * sizeof(GpuMaterial);
        std::string key = "spheres", fix = "use fewer spheres, or the sphere hierarchy (--bvh auto or on), which keeps them out of the block";
        if (material_bytes >= sphere_bytes && material_bytes >= light_bytes)
            key = "materials", fix = "use fewer materials (spheres can share one)";
        else if (light_bytes >= sphere_bytes)
            key = "lights", fix = "use fewer lights";
        throw InputError({.subject = display_path(scene.file), .key = key, .reason = "the scene needs " + std::to_string(bytes.size()) +
                          " bytes of uniforms, more than this GL's GL_MAX_UNIFORM_BLOCK_SIZE of " + std::to_string(max_block) + " (" +
                          std::to_string(scene.spheres.size()) + " spheres, " + std::to_string(scene.lights.size()) + " lights, " +
                          std::to_string(scene.materials.size()) + " materials)", .fix = fix});
    }
    size_ = bytes.size();
    if (features.bvh) upload_bvh(scene, features);
    glGenBuffers(1, &ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo_);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_DYNAMIC_DRAW);

    glGenTextures(1, &panorama_);
    glBindTexture(GL_TEXTURE_2D, panorama_);
    // The shader filters by hand with texelFetch; no sampler state matters.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (scene.panorama) {
        GLint max_tex = 0;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
        const Panorama& pano = *scene.panorama;
        if (pano.width > max_tex || pano.height > max_tex)
            throw InputError({.subject = display_path(scene.file), .key = "panorama", .reason = display_path(pano.path) + " is " + std::to_string(pano.width) +
                              "x" + std::to_string(pano.height) + ", beyond this GL's GL_MAX_TEXTURE_SIZE of " + std::to_string(max_tex),
                              .fix = "scale it down"});
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, pano.width, pano.height, 0, GL_RGB, GL_FLOAT, pano.texels.data());
    } else {
        const float black[3] = {0, 0, 0};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, 1, 1, 0, GL_RGB, GL_FLOAT, black);
    }
    check_errors("uploading the scene");
}

SceneResources::~SceneResources() {
    if (ubo_) glDeleteBuffers(1, &ubo_);
    if (panorama_) glDeleteTextures(1, &panorama_);
    glDeleteBuffers(2, bvh_buffers_);  // names of 0 are ignored
    glDeleteTextures(2, bvh_textures_);
}

void SceneResources::update(const Scene& scene, const ProgramFeatures& features) {
    auto bytes = scene_block_bytes(scene, features);
    if (features.bvh) upload_bvh(scene, features);
    glBindBuffer(GL_UNIFORM_BUFFER, ubo_);
    if (bytes.size() == size_) {
        glBufferSubData(GL_UNIFORM_BUFFER, 0, static_cast<GLsizeiptr>(bytes.size()), bytes.data());
    } else {
        glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(bytes.size()), bytes.data(), GL_DYNAMIC_DRAW);
        size_ = bytes.size();
    }
}

void SceneResources::bind(GLuint program) const {
    GLuint block = glGetUniformBlockIndex(program, "SceneBlock");
    if (block == GL_INVALID_INDEX)
        throw InputError({.reason = "the shader declares no SceneBlock uniform block (include lib/scene.glsl and use it)"});
    GLint data_size = 0;
    glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_DATA_SIZE, &data_size);
    if (static_cast<std::size_t>(data_size) != size_)
        throw InputError({.reason = "the shader's SceneBlock is " + std::to_string(data_size) + " bytes but the host uploads " +
                                    std::to_string(size_) + ": the shader's copy of shaders/lib/scene.glsl differs from app/gl/scene_upload.cpp"});
    glUniformBlockBinding(program, block, 0);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubo_);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, panorama_);
    GLint loc = glGetUniformLocation(program, "u_panorama");
    if (loc >= 0) glUniform1i(loc, 0);
    // The hierarchy on units 1 and 2, when the program has one.
    const char* names[2] = {"u_bvh_nodes", "u_bvh_spheres"};
    for (int i = 0; i < 2; ++i) {
        loc = glGetUniformLocation(program, names[i]);
        if (loc < 0 || !bvh_textures_[i]) continue;
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE1 + i));
        glBindTexture(GL_TEXTURE_BUFFER, bvh_textures_[i]);
        glUniform1i(loc, 1 + i);
    }
    glActiveTexture(GL_TEXTURE0);
}

}  // namespace whitted::gl
