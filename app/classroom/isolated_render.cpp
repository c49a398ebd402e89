#include "isolated_render.hpp"

#include <cerrno>
#include <chrono>
#include <sstream>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <sys/resource.h>
#include <unistd.h>

#include "core/child_processes.hpp"
#include "core/error.hpp"
#include "core/signal_cleanup.hpp"
#include "gl/offscreen.hpp"
#include "gl/render_pass.hpp"

namespace whitted::classroom {

namespace {

namespace fs = std::filesystem;

// Small tiles: the child reads its deadline between tiles, so it stops
// (with a message) close to the limit whenever the driver lets it.
constexpr int kTileSize = 64;

void write_text(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary);
    out << text;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

void write_raw(const fs::path& file, const Image& image) {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(&image.width), sizeof image.width);
    out.write(reinterpret_cast<const char*>(&image.height), sizeof image.height);
    out.write(reinterpret_cast<const char*>(image.rgb.data()), static_cast<std::streamsize>(image.rgb.size() * sizeof(float)));
}

bool read_raw(const fs::path& file, Image& image) {
    std::ifstream in(file, std::ios::binary);
    int w = 0, h = 0;
    if (!in.read(reinterpret_cast<char*>(&w), sizeof w) || !in.read(reinterpret_cast<char*>(&h), sizeof h)) return false;
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide) return false;
    image = Image(w, h);
    return static_cast<bool>(in.read(reinterpret_cast<char*>(image.rgb.data()), static_cast<std::streamsize>(image.rgb.size() * sizeof(float))));
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

// The child: render every job, leaving job_K.raw, or error.txt naming the
// job in `progress` when one fails. Returns its exit status.
int child_main(const std::vector<RenderJob>& jobs, gl::Backend backend, const fs::path& dir,
                             std::chrono::steady_clock::time_point deadline) {
    int code = 0;
    const std::size_t memory = render_memory_mib();
    if (memory > 0) {
        const rlim_t bytes = static_cast<rlim_t>(memory) << 20;
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_DATA, &limit);
    }
    try {
        auto context = gl::create_headless_context(backend);
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            write_text(dir / "progress", std::to_string(k));
            gl::PassOptions options;
            options.fragment_shader = jobs[k].shader;
            options.toggles = jobs[k].toggles;
            options.extra_defines = jobs[k].extra_defines;
            options.appended_shaders = jobs[k].appended;
            options.include_root = jobs[k].include_root;
            options.undefined_checks = jobs[k].undefined_checks;
            gl::RenderPass pass(jobs[k].scene, options);
            gl::Frame frame = gl::render_offscreen(pass, kTileSize, deadline);
            if (!frame.complete) {
                write_text(dir / "timeout", "1");
                return 4;
            }
            if (jobs[k].trusted) gl::require_complete(frame, context->info().renderer);
            write_raw(dir / ("job_" + std::to_string(k) + ".raw"), frame.image);
            write_text(dir / ("job_" + std::to_string(k) + ".cut"), std::to_string(frame.truncated_pixels));
            write_text(dir / ("job_" + std::to_string(k) + ".ub"),
                       std::to_string(frame.undefined.pixels) + " " + std::to_string(frame.undefined.kinds));
        }
    } catch (const std::bad_alloc&) {
        write_text(dir / "error.txt", "the render process ran out of the " + std::to_string(memory) +
                                          " MiB of memory a check may take (a shader far too big to compile, or a loop that "
                                          "keeps allocating)");
        code = 1;
    } catch (const std::exception& e) {
        std::string message = e.what();
        // An allocation the limit refused, as the driver words it.
        if (memory > 0)
            for (const char* sign : {"BAD_ALLOC", "cannot map", "Cannot allocate memory", "out of memory", "OUT_OF_MEMORY"})
                if (message.find(sign) != std::string::npos) {
                    message += " (a render process may take " + std::to_string(memory) + " MiB of memory: did the shader need more?)";
                    break;
                }
        write_text(dir / "error.txt", message);
        code = 1;
    }
    return code;
}

}  // namespace

std::size_t render_memory_mib() {
    if (kSanitized) return 0;
    if (const char* env = std::getenv("WHITTED_CHECK_MEMORY_MB"); env && *env) {
        char* end = nullptr;
        const unsigned long long v = std::strtoull(env, &end, 10);
        if (end && *end == '\0' && v >= 16 && v <= (1ull << 24)) return static_cast<std::size_t>(v);
    }
    return kRenderMemoryMiB;
}

IsolatedResult render_isolated(const std::vector<RenderJob>& jobs, gl::Backend backend, double timeout_seconds) {
    // $TMPDIR when set (temp_directory_path), else /tmp.
    std::error_code tmp_ec;
    fs::path tmp = fs::temp_directory_path(tmp_ec);
    if (tmp_ec) tmp = "/tmp";
    std::string pattern = (tmp / "whitted-check-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
        throw EnvironmentError("cannot create a temporary directory in " + tmp.string() + ": " + std::strerror(errno));
    const fs::path dir = pattern;
    // Everything the child may leave in the directory, and the directory:
    // removed if a signal ends the check before the cleanup at the end.
    std::vector<int> slots;
    for (const char* name : {"progress", "timeout", "error.txt"}) slots.push_back(remove_on_signal(dir / name));
    for (std::size_t k = 0; k < jobs.size(); ++k)
        for (const char* ext : {".raw", ".cut", ".ub"}) slots.push_back(remove_on_signal(dir / ("job_" + std::to_string(k) + ext)));
    slots.push_back(remove_on_signal(dir, /*directory=*/true));
    struct Forget {
        std::vector<int>& slots;
        ~Forget() {
            for (int s : slots) forget_on_signal(s);
        }
    } forget{slots};
    // The child stops itself at the deadline between tiles; a draw the driver
    // cannot interrupt (an endless loop on a real GPU) gets a few seconds more,
    // then the kill.
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_seconds));
    ChildCommand command;
    command.run = [&] { return child_main(jobs, backend, dir, deadline); };
    command.limit_seconds = timeout_seconds + 5.0;
    command.grace_seconds = 0.0;
    command.capture = false;  // the driver's own warnings reach the terminal as they would in render
    ChildOutcome ended;
    run_child_commands({command}, 1, [&](std::size_t, const ChildOutcome& o) { ended = o; });

    IsolatedResult result;
    std::string progress = read_text(dir / "progress");
    result.failed_job = progress.empty() ? 0 : std::stoi(progress);
    if (ended.end == ChildOutcome::End::NotStarted) {
        throw EnvironmentError("cannot start a render process: " + ended.start_error);
    } else if (ended.end == ChildOutcome::End::TimedOut || fs::exists(dir / "timeout")) {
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
        result.message = read_text(dir / "error.txt");
        if (result.message.empty()) result.message = "the render process " + how_it_ended(ended, command.limit_seconds);
    } else {
        result.failed_job = -1;
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            Image image;
            if (!read_raw(dir / ("job_" + std::to_string(k) + ".raw"), image))
                throw EnvironmentError("the render process left no image for frame " + std::to_string(k));
            result.images.push_back(std::move(image));
            const std::string cut = read_text(dir / ("job_" + std::to_string(k) + ".cut"));
            result.cut_short.push_back(cut.empty() ? 0 : std::stoul(cut));
            std::istringstream ub(read_text(dir / ("job_" + std::to_string(k) + ".ub")));
            gl::UndefinedFlags flags;
            ub >> flags.pixels >> flags.kinds;
            result.undefined.push_back(flags);
        }
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
    return result;
}

}  // namespace whitted::classroom
