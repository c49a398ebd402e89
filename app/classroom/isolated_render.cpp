#include "isolated_render.hpp"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include <sys/resource.h>

#include "core/child_processes.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "gl/render_pass.hpp"

namespace whitted::classroom {

namespace {

namespace fs = std::filesystem;

// Small tiles: the child reads its deadline between tiles, so it stops
// (with a message) close to the limit whenever the driver lets it.
constexpr int kTileSize = 64;

// The child's result descriptor, and what it says there: records of a tag
// byte and fixed-size fields, in the order they happen, so that a child that
// dies still leaves the job it was on. No file: nothing to leave behind.
constexpr int kResultFd = 4;
constexpr int kTimedOut = 4;  // the child's status when its deadline passed
enum : char { kStarted = 'J', kImage = 'I', kFailed = 'E' };

template <class T>
void put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
bool take(std::string_view& in, T& v) {
    if (in.size() < sizeof v) return false;
    std::memcpy(&v, in.data(), sizeof v);
    in.remove_prefix(sizeof v);
    return true;
}

void send(std::string record) { write_all(kResultFd, record); }

// The child: renders every job, saying on its result descriptor which one
// it starts, then its image; or why it failed. Returns its exit status.
int child_main(const std::vector<RenderJob>& jobs, gl::Backend backend, std::chrono::steady_clock::time_point deadline) {
    const std::size_t memory = render_memory_mib();
    if (memory > 0) {
        const rlim_t bytes = static_cast<rlim_t>(memory) << 20;
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_DATA, &limit);
    }
    std::string message;
    // This process writes no file, so what it reads (the shaders again) need
    // not reach the parent's inputs, which recorded them when it checked them.
    Inputs inputs;
    try {
        auto context = gl::create_headless_context(backend);
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            std::string started(1, kStarted);
            put(started, static_cast<std::uint32_t>(k));
            send(std::move(started));
            gl::PassOptions options;
            options.fragment_shader = jobs[k].shader;
            options.toggles = jobs[k].toggles;
            options.extra_defines = jobs[k].extra_defines;
            options.appended_shaders = jobs[k].appended;
            options.appended_text = jobs[k].appended_text;
            options.include_root = jobs[k].include_root;
            options.undefined_checks = jobs[k].undefined_checks;
            gl::RenderPass pass(jobs[k].scene, options, inputs);
            gl::Frame frame = gl::render_offscreen(pass, kTileSize, deadline);
            if (!frame.complete) return kTimedOut;
            if (jobs[k].trusted) gl::require_complete(frame, context->info().renderer);
            std::string image(1, kImage);
            for (const std::uint64_t v : {std::uint64_t(frame.image.width), std::uint64_t(frame.image.height),
                                          std::uint64_t(frame.truncated_pixels), std::uint64_t(frame.undefined.pixels),
                                          std::uint64_t(frame.undefined.kinds)})
                put(image, v);
            image.append(reinterpret_cast<const char*>(frame.image.rgb.data()), frame.image.rgb.size() * sizeof(float));
            send(std::move(image));
        }
        return 0;
    } catch (const std::bad_alloc&) {
        message = "the render process ran out of the " + std::to_string(memory) +
                  " MiB of memory a check may take (a shader far too big to compile, or a loop that keeps allocating)";
    } catch (const std::exception& e) {
        message = e.what();
        // An allocation the limit refused, as the driver words it.
        if (memory > 0)
            for (const char* sign : {"BAD_ALLOC", "cannot map", "Cannot allocate memory", "out of memory", "OUT_OF_MEMORY"})
                if (message.find(sign) != std::string::npos) {
                    message += " (a render process may take " + std::to_string(memory) + " MiB of memory: did the shader need more?)";
                    break;
                }
    }
    send(std::string(1, kFailed) + message);
    return 1;
}

}  // namespace

std::size_t render_memory_mib() {
#ifdef WHITTED_ASAN
    return 0;
#endif
    if (const char* env = std::getenv("WHITTED_CHECK_MEMORY_MB"); env && *env) {
        char* end = nullptr;
        const unsigned long long v = std::strtoull(env, &end, 10);
        if (end && *end == '\0' && v >= 16 && v <= (1ull << 24)) return static_cast<std::size_t>(v);
    }
    return kRenderMemoryMiB;
}

IsolatedResult render_isolated(const std::vector<RenderJob>& jobs, gl::Backend backend, double timeout_seconds) {
    // The child stops itself at the deadline between tiles; a draw the driver
    // cannot interrupt (an endless loop on a real GPU) gets a few seconds more,
    // then the kill.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_seconds));
    const ChildCommand command{.run = [&] { return child_main(jobs, backend, deadline); }, .limit_seconds = timeout_seconds + 5.0,
                               .grace_seconds = 0.0,
                               .capture = false,  // the driver's own warnings reach the terminal as they would in render
                               .result_fd = kResultFd};
    ChildOutcome ended;
    std::size_t bytes = 0;  // what the images may take on the pipe, with room for the records
    for (const RenderJob& j : jobs) bytes += static_cast<std::size_t>(j.scene.width) * j.scene.height * 3 * sizeof(float) + 64;
    run_child_commands({command}, 1, [&](std::size_t, const ChildOutcome& o) { ended = o; }, bytes + 65536);
    if (ended.end == ChildOutcome::End::NotStarted) throw EnvironmentError({.reason = "cannot start a render process: " + ended.start_error});

    IsolatedResult result;
    std::string_view in = ended.result;
    while (!in.empty()) {
        const char tag = in.front();
        in.remove_prefix(1);
        std::uint32_t k = 0;
        std::uint64_t f[5] = {};
        if (tag == kStarted && take(in, k)) {
            result.failed_job = static_cast<int>(k);
        } else if (tag == kImage && take(in, f[0]) && take(in, f[1]) && take(in, f[2]) && take(in, f[3]) && take(in, f[4]) &&
                   f[0] > 0 && f[1] > 0 && f[0] <= kMaxImageSide && f[1] <= kMaxImageSide &&
                   in.size() >= f[0] * f[1] * 3 * sizeof(float)) {
            Image image(static_cast<int>(f[0]), static_cast<int>(f[1]));
            std::memcpy(image.rgb.data(), in.data(), image.rgb.size() * sizeof(float));
            in.remove_prefix(image.rgb.size() * sizeof(float));
            result.images.push_back(std::move(image));
            result.cut_short.push_back(static_cast<std::size_t>(f[2]));
            result.undefined.push_back({static_cast<std::size_t>(f[3]), static_cast<int>(f[4])});
        } else if (tag == kFailed) {
            result.message = std::string(in);
            in = {};
        } else {
            break;  // cut short: the process died while it wrote
        }
    }
    if (ended.end == ChildOutcome::End::TimedOut || (ended.end == ChildOutcome::End::Exited && ended.exit_status == kTimedOut)) {
        result.status = IsolatedResult::Status::TimedOut;
    } else if (ended.end == ChildOutcome::End::Signalled) {
        result.status = IsolatedResult::Status::Crashed;
        result.message = "the render process " + how_it_ended(ended, command.limit_seconds);
        // The driver does not survive an allocation the limit refuses.
        if (const std::size_t memory = render_memory_mib(); memory > 0)
            result.message += "; a render process may take " + std::to_string(memory) +
                              " MiB of memory, and a shader that needs more to compile or draw ends it this way";
    } else if (ended.exit_status != 0) {
        result.status = IsolatedResult::Status::Error;
        if (result.message.empty()) result.message = "the render process " + how_it_ended(ended, command.limit_seconds);
    } else if (result.images.size() != jobs.size()) {
        throw EnvironmentError({.reason = "the render process left no image for frame " + std::to_string(result.images.size())});
    } else {
        result.failed_job = -1;
    }
    if (result.status != IsolatedResult::Status::Ok) {
        result.images.clear(), result.cut_short.clear(), result.undefined.clear();
        result.failed_job = std::max(result.failed_job, 0);
    }
    return result;
}

}  // namespace whitted::classroom
