#include "bench/result_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "bench/pareto.hpp"
#include "core/error.hpp"
#include "core/output_tree.hpp"
#include "core/printable.hpp"
#include "core/scene.hpp"

namespace whitted::bench {

std::string to_csv(const SweepResult& r) {
    std::ostringstream csv;
    csv << "scene,spheres,width,height,depth,aa,min_weight,specialize,frames,frame_ms,frame_ms_min,frame_ms_max,timing,rays,"
           "rays_per_second,mean_error_8bit,over_2,truncated_pixels,pareto,bvh,setup_ms,failure\n";
    csv << std::setprecision(9);
    for (const Point& p : r.points) {
        const double lo = p.frames_ms.empty() ? 0.0 : *std::min_element(p.frames_ms.begin(), p.frames_ms.end());
        const double hi = p.frames_ms.empty() ? 0.0 : *std::max_element(p.frames_ms.begin(), p.frames_ms.end());
        csv << csv_cell(p.scene) << ',' << p.spheres << ',' << p.width << ',' << p.height << ',' << p.depth << ',' << p.aa << ','
            << p.min_weight << ',' << (p.specialize ? "on" : "off") << ',' << p.frames_ms.size() << ',' << p.frame_ms << ','
            << lo << ',' << hi << ',' << r.timing << ',' << p.rays << ',' << p.rays_per_second << ',' << p.mean_error_8bit
            << ',' << p.over_2 << ',' << p.truncated_pixels << ',' << (p.pareto ? 1 : 0) << ',' << (p.bvh ? "on" : "off") << ',' << p.setup_ms
            << ',' << csv_cell(p.failure) << '\n';
    }
    return csv.str();
}

nlohmann::json to_json(const SweepResult& r) {
    nlohmann::json points = nlohmann::json::array();
    for (const Point& p : r.points) {
        nlohmann::json j = {{"scene", p.scene}, {"width", p.width}, {"height", p.height}, {"spheres", p.spheres}, {"depth", p.depth},
                            {"aa", p.aa}, {"min_weight", p.min_weight}, {"specialize", p.specialize},
                            {"frames_ms", p.frames_ms}, {"frame_ms", p.frame_ms}, {"rays", p.rays},
                            {"rays_per_second", p.rays_per_second}, {"mean_error_8bit", p.mean_error_8bit},
                            {"over_2", p.over_2}, {"truncated_pixels", p.truncated_pixels}, {"pareto", p.pareto},
                            {"bvh", p.bvh}, {"setup_ms", p.setup_ms},
                            {"wall_ms", p.wall_ms}, {"reference_ms", p.reference_ms}};
        if (!p.ok()) j["failure"] = p.failure;
        points.push_back(std::move(j));
    }
    return {{"renderer", r.renderer}, {"backend", r.backend}, {"date", r.date}, {"gl_version", r.gl_version}, {"timing", r.timing}, {"frames", r.frames},
            {"warmup", r.warmup}, {"startup_ms", r.startup_ms}, {"process_ms", r.process_ms}, {"converged", {{"max_depth", kConvergedDepth}, {"min_weight", kConvergedMinWeight}}},
            {"points", points}, {"calibration", r.calibration}};
}

SweepResult from_json(JsonFile file) {
    file.set_fix("give a bench.json that whitted bench --out wrote");
    const JsonValue j = file.root().object();
    // Fields a file lacks take their defaults.
    const auto text = [](const JsonValue& o, const char* key) { return o.string(key, ""); };
    const auto number = [](const JsonValue& o, const char* key) { return o.has(key) ? o.at(key).number() : 0.0; };
    const auto count = [](const JsonValue& o, const char* key) { return o.has(key) ? o.at(key).integer(0, 1LL << 62) : 0; };
    SweepResult r;
    r.renderer = text(j, "renderer");
    r.backend = text(j, "backend");
    r.date = text(j, "date");
    r.gl_version = text(j, "gl_version");
    r.timing = text(j, "timing");
    r.frames = static_cast<int>(count(j, "frames"));
    r.warmup = static_cast<int>(count(j, "warmup"));
    r.startup_ms = number(j, "startup_ms");
    r.process_ms = number(j, "process_ms");
    if (j.has("calibration")) r.calibration = j.at("calibration").json();
    for (const JsonValue& q : j.at("points").items()) {
        q.object();
        Point p;
        p.scene = q.at("scene").string();
        p.spheres = static_cast<int>(count(q, "spheres"));
        p.width = static_cast<int>(q.at("width").integer(1, kMaxImageSide));
        p.height = static_cast<int>(q.at("height").integer(1, kMaxImageSide));
        p.depth = static_cast<int>(q.at("depth").integer(0, kMaxDepth));
        p.aa = static_cast<int>(q.at("aa").integer(1, kMaxAA));
        p.min_weight = q.at("min_weight").number();
        p.specialize = q.at("specialize").boolean();
        p.bvh = q.has("bvh") && q.at("bvh").boolean();
        if (q.has("frames_ms"))
            for (const JsonValue& ms : q.at("frames_ms").items()) p.frames_ms.push_back(ms.number());
        p.frame_ms = q.at("frame_ms").number();
        p.setup_ms = number(q, "setup_ms");
        p.wall_ms = number(q, "wall_ms");
        p.reference_ms = number(q, "reference_ms");
        p.rays = static_cast<std::uint64_t>(count(q, "rays"));
        p.rays_per_second = number(q, "rays_per_second");
        p.mean_error_8bit = q.at("mean_error_8bit").number();
        p.over_2 = number(q, "over_2");
        p.truncated_pixels = static_cast<std::size_t>(count(q, "truncated_pixels"));
        p.failure = text(q, "failure");
        r.points.push_back(std::move(p));
    }
    mark_pareto(r.points);
    return r;
}

void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files,
                            const Inputs& inputs) {
    // Every file is staged before any is renamed: each is then either old or
    // whole; a link planted in the folder is replaced, never written through.
    OutputTree::open(dir, "--out", inputs).write_files(files, "bench file");
}

}  // namespace whitted::bench
