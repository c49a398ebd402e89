#include "bench/result_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>

#include "bench/pareto.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/output_tree.hpp"

namespace whitted::bench {

namespace {

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

std::string to_csv(const SweepResult& r) {
    std::ostringstream csv;
    csv << "scene,spheres,width,height,depth,aa,min_weight,specialize,frames,frame_ms,frame_ms_min,frame_ms_max,timing,rays,"
           "rays_per_second,mean_error_8bit,over_2,truncated_pixels,pareto,bvh,setup_ms,failure\n";
    csv << std::setprecision(9);
    for (const Point& p : r.points) {
        const double lo = p.frames_ms.empty() ? 0.0 : *std::min_element(p.frames_ms.begin(), p.frames_ms.end());
        const double hi = p.frames_ms.empty() ? 0.0 : *std::max_element(p.frames_ms.begin(), p.frames_ms.end());
        csv << csv_field(p.scene) << ',' << p.spheres << ',' << p.width << ',' << p.height << ',' << p.depth << ',' << p.aa << ','
            << p.min_weight << ',' << (p.specialize ? "on" : "off") << ',' << p.frames_ms.size() << ',' << p.frame_ms << ','
            << lo << ',' << hi << ',' << r.timing << ',' << p.rays << ',' << p.rays_per_second << ',' << p.mean_error_8bit
            << ',' << p.over_2 << ',' << p.truncated_pixels << ',' << (p.pareto ? 1 : 0) << ',' << (p.bvh ? "on" : "off") << ',' << p.setup_ms << ',' << csv_field(p.failure) << '\n';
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

SweepResult from_json(const nlohmann::json& j, const std::string& file) {
    SweepResult r;
    std::string where = "(top level)";
    try {
        r.renderer = j.value("renderer", "");
        r.backend = j.value("backend", "");
        r.date = j.value("date", "");
        r.gl_version = j.value("gl_version", "");
        r.timing = j.value("timing", "");
        r.frames = j.value("frames", 0);
        r.warmup = j.value("warmup", 0);
        r.startup_ms = j.value("startup_ms", 0.0);
        r.process_ms = j.value("process_ms", 0.0);
        if (j.contains("calibration")) r.calibration = j.at("calibration");
        where = "points";
        for (const auto& q : j.at("points")) {
            where = "points[" + std::to_string(r.points.size()) + "]";
            Point p;
            p.scene = q.at("scene").get<std::string>();
            p.spheres = q.value("spheres", 0);
            p.width = q.at("width").get<int>();
            p.height = q.at("height").get<int>();
            p.depth = q.at("depth").get<int>();
            p.aa = q.at("aa").get<int>();
            p.min_weight = q.at("min_weight").get<double>();
            p.specialize = q.at("specialize").get<bool>();
            p.bvh = q.value("bvh", false);
            p.frames_ms = q.value("frames_ms", std::vector<double>{});
            p.frame_ms = q.at("frame_ms").get<double>();
            p.setup_ms = q.value("setup_ms", 0.0);
            p.wall_ms = q.value("wall_ms", 0.0);
            p.reference_ms = q.value("reference_ms", 0.0);
            p.rays = q.value("rays", std::uint64_t{0});
            p.rays_per_second = q.value("rays_per_second", 0.0);
            p.mean_error_8bit = q.at("mean_error_8bit").get<double>();
            p.over_2 = q.value("over_2", 0.0);
            p.truncated_pixels = q.value("truncated_pixels", std::size_t{0});
            p.failure = q.value("failure", "");
            r.points.push_back(std::move(p));
        }
    } catch (const nlohmann::json::exception& e) {
        // nlohmann's text after its "[json.exception.type_error.302] " tag.
        std::string why = e.what();
        if (const auto tag = why.find("] "); tag != std::string::npos) why = why.substr(tag + 2);
        throw InputError(file + ": " + where + ": " + why + " (give a bench.json that whitted bench --out wrote)");
    }
    mark_pareto(r.points);
    return r;
}

void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    // Every file is staged before any is renamed: each is then either old or
    // whole; a link planted in the folder is replaced, never written through.
    OutputTree::open(dir, "--out").write_files(files, "bench file");
}

}  // namespace whitted::bench
