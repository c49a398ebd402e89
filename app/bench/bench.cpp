#include "bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/image_compare.hpp"
#include "core/output_file.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::bench {

namespace {

[[noreturn]] void usage_error(const std::string& option, const std::string& what, const std::string& fix) {
    throw Error(ExitCode::Usage, option + ": " + what + "; " + fix);
}

std::vector<std::string> split_list(const std::string& option, const std::string& text, const std::string& fix) {
    std::vector<std::string> items;
    std::string item;
    std::istringstream in(text);
    while (std::getline(in, item, ',')) {
        const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
        if (b == std::string::npos) usage_error(option, "'" + text + "' has an empty entry", fix);
        items.push_back(item.substr(b, e - b + 1));
    }
    if (items.empty() || text.back() == ',') usage_error(option, "'" + text + "' has an empty entry", fix);
    return items;
}

template <class T>
bool parse_whole(const std::string& s, T& value) {
    const char* end = s.data() + s.size();
    auto [ptr, ec] = std::from_chars(s.data(), end, value);
    return ec == std::errc() && ptr == end;
}

std::string format_number(double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// 1/255 reads better than 0.00392157 in labels.
std::string weight_label(double w) {
    if (w <= 0.0) return "0";
    const double inv = 1.0 / w, k = std::round(inv);
    if (k >= 2 && std::abs(inv - k) < 1e-3 * inv) return "1/" + std::to_string(static_cast<long long>(k));
    return format_number(w);
}

std::string point_label(const Point& p) {
    return "d" + std::to_string(p.depth) + " aa" + std::to_string(p.aa) + " w" + weight_label(p.min_weight) +
           (p.specialize ? "" : " generic") + (p.bvh ? " bvh" : "");
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

// Distinct, colour-blind-friendly (Okabe-Ito).
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000"};
const char* colour(std::size_t i) { return kColours[i % (sizeof kColours / sizeof kColours[0])]; }

struct Axis {
    double lo, hi;  // in transformed units
    double px0, px1;
    double map(double v) const { return px0 + (v - lo) / (hi - lo) * (px1 - px0); }
};

// Symmetric log for errors that can be exactly 0: linear up to kLinear
// levels, logarithmic above.
constexpr double kLinear = 0.01;
double symlog(double e) { return e <= kLinear ? e / kLinear : 1.0 + std::log10(e / kLinear); }

std::string fmt(double v, int precision = 1) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

void log_ticks(std::ostringstream& svg, const Axis& x, bool vertical_grid, double y0, double y1, const char* unit) {
    for (int e = static_cast<int>(std::floor(x.lo)); e <= static_cast<int>(std::ceil(x.hi)); ++e)
        for (int m : {1, 2, 5}) {
            const double v = std::log10(m) + e;
            if (v < x.lo - 1e-9 || v > x.hi + 1e-9) continue;
            const double px = x.map(v);
            if (vertical_grid)
                svg << "<line x1='" << fmt(px) << "' y1='" << fmt(y0) << "' x2='" << fmt(px) << "' y2='" << fmt(y1)
                    << "' stroke='#ddd'/>\n";
            const double value = m * std::pow(10.0, e);
            svg << "<text x='" << fmt(px) << "' y='" << fmt(y0 + 16) << "' text-anchor='middle'>" << format_number(value)
                << unit << "</text>\n";
        }
}

}  // namespace

std::vector<int> parse_int_list(const std::string& option, const std::string& text, int lo, int hi) {
    const std::string fix = "give a comma-separated list of integers from " + std::to_string(lo) + " to " +
                            std::to_string(hi) + ", e.g. " + option + " " + std::to_string(lo) + "," + std::to_string(std::min(hi, lo + 1));
    std::vector<int> values;
    for (const std::string& item : split_list(option, text, fix)) {
        int v = 0;
        if (!parse_whole(item, v)) usage_error(option, "'" + item + "' is not an integer", fix);
        if (v < lo || v > hi) usage_error(option, item + " is out of range", fix);
        values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

std::vector<double> parse_number_list(const std::string& option, const std::string& text, double lo, double hi) {
    const std::string fix = "give a comma-separated list of numbers or fractions from " + format_number(lo) + " to " +
                            format_number(hi) + ", e.g. " + option + " 0,1/255,1/64";
    std::vector<double> values;
    for (const std::string& item : split_list(option, text, fix)) {
        double v = 0.0;
        const auto slash = item.find('/');
        if (slash == std::string::npos) {
            if (!parse_whole(item, v)) usage_error(option, "'" + item + "' is not a number", fix);
        } else {
            double num = 0.0, den = 0.0;
            if (!parse_whole(item.substr(0, slash), num) || !parse_whole(item.substr(slash + 1), den) || den == 0.0)
                usage_error(option, "'" + item + "' is not a number or a fraction", fix);
            v = num / den;
        }
        if (!std::isfinite(v) || v < lo || v > hi) usage_error(option, item + " is out of range", fix);
        values.push_back(v);
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    return values;
}

std::vector<bool> parse_on_off_list(const std::string& option, const std::string& text) {
    const std::string fix = "give on, off or both, e.g. " + option + " on,off";
    std::vector<bool> values;
    for (const std::string& item : split_list(option, text, fix)) {
        if (item != "on" && item != "off") usage_error(option, "'" + item + "' is neither on nor off", fix);
        const bool v = item == "on";
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
    return values;
}

std::vector<gl::BvhMode> parse_bvh_list(const std::string& option, const std::string& text) {
    const std::string fix = "give auto, on, off or several, e.g. " + option + " on,off";
    std::vector<gl::BvhMode> values;
    for (const std::string& item : split_list(option, text, fix)) {
        if (item != "auto" && item != "on" && item != "off") usage_error(option, "'" + item + "' is not auto, on or off", fix);
        const gl::BvhMode v = item == "on" ? gl::BvhMode::On : item == "off" ? gl::BvhMode::Off : gl::BvhMode::Auto;
        if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
    }
    return values;
}

std::vector<Size> parse_size_list(const std::string& option, const std::string& text) {
    const std::string fix = "give a comma-separated list of WIDTHxHEIGHT, each side from 1 to " + std::to_string(kMaxImageSide) +
                            ", e.g. " + option + " 160x120,320x240,640x480";
    std::vector<Size> values;
    for (const std::string& item : split_list(option, text, fix)) {
        const auto x = item.find('x');
        Size s;
        if (x == std::string::npos || !parse_whole(item.substr(0, x), s.width) || !parse_whole(item.substr(x + 1), s.height))
            usage_error(option, "'" + item + "' is not WIDTHxHEIGHT", fix);
        if (s.width < 1 || s.height < 1 || s.width > kMaxImageSide || s.height > kMaxImageSide)
            usage_error(option, item + " is out of range", fix);
        values.push_back(s);
    }
    return values;
}

Scene sphere_grid_scene(int n) {
    Scene s;
    s.file = "spheres-" + std::to_string(n);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const double half = 0.5 * (side - 1);  // grid spacing 1
    const double radius = 0.35;
    // Far enough back and up that the whole grid is in the 45 degree view.
    s.camera.position = {0.0, 1.0 + 0.9 * side, -1.5 - 1.1 * side};
    s.camera.look_at = {0.0, 0.0, 0.15 * side};
    s.camera.vfov_degrees = 45.0;
    s.background = {0.2, 0.3, 0.8};
    s.ambient = {1.0, 1.0, 1.0};
    s.lights.push_back({{-0.6 * side - 2.0, 1.5 * side + 4.0, -0.8 * side - 2.0}, {1.0, 1.0, 1.0}});

    Material matte{.name = "matte", .ka = {0.02, 0.04, 0.1}, .kd = {0.2, 0.4, 0.9}, .ks = Color{0.3}, .shininess = 30};
    Material mirror{.name = "mirror", .ka = Color{0.1}, .kd = Color{0.2}, .ks = Color{0.6}, .shininess = 50, .kr = Color{0.8}};
    Material glass{.name = "glass", .kd = Color{0.02}, .ks = Color{0.5}, .shininess = 100, .kr = Color{0.1}, .kt = Color{0.9}, .ior = 1.5};
    Material red{.name = "red", .ka = {0.1, 0.0, 0.0}, .kd = {0.8, 0.0, 0.0}};
    Material yellow{.name = "yellow", .ka = {0.1, 0.1, 0.0}, .kd = {0.8, 0.8, 0.0}};
    s.materials = {matte, mirror, glass, red, yellow};

    for (int i = 0; i < n; ++i) {
        const int row = i / side, col = i % side;
        Sphere sp;
        sp.center = {col - half, radius, row - half};
        sp.radius = radius;
        sp.material = i % 3;  // matte, mirror, glass in turn
        s.spheres.push_back(sp);
    }
    Checkerboard board;
    board.height = 0.0;
    board.size = 1.0;
    board.materials[0] = 3;
    board.materials[1] = 4;
    s.checkerboard = board;
    return s;
}

std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& pts) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < pts.size() && !dominated; ++j)
            dominated = j != i && pts[j].first <= pts[i].first && pts[j].second <= pts[i].second &&
                        (pts[j].first < pts[i].first || pts[j].second < pts[i].second);
        if (!dominated) front.push_back(i);
    }
    return front;
}

void mark_pareto(std::vector<Point>& points) {
    std::map<std::tuple<std::string, int, int>, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i].pareto = false;
        if (points[i].ok()) groups[{points[i].scene, points[i].width, points[i].height}].push_back(i);
    }
    for (const auto& [key, members] : groups) {
        std::vector<std::pair<double, double>> te;
        for (std::size_t i : members) te.emplace_back(points[i].frame_ms, points[i].mean_error_8bit);
        for (std::size_t k : pareto_front(te)) points[members[k]].pareto = true;
    }
}

SweepResult sweep(const SweepOptions& o, const std::function<void(const std::string&)>& progress) {
    SweepResult result;
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "");
    };
    result.renderer = str(GL_RENDERER);
    result.gl_version = str(GL_VERSION);
    result.frames = o.frames;
    result.warmup = o.warmup;

    for (const SceneSource& source : o.scenes) {
        for (const Size& size : o.sizes) {
            Scene base = source.scene;
            if (size.width > 0) base.width = size.width;
            if (size.height > 0) base.height = size.height;
            for (int aa : o.aas) {
                // Computed once per scene, size and aa, and only once a point needs it.
                std::optional<Image> converged;
                for (int depth : o.depths)
                    for (double mw : o.min_weights)
                        for (bool spec : o.specialize)
                        for (gl::BvhMode bvh : o.bvh) {
                            Point p;
                            p.scene = source.name;
                            p.spheres = static_cast<int>(base.spheres.size());
                            p.width = base.width, p.height = base.height;
                            p.depth = depth, p.aa = aa, p.min_weight = mw, p.specialize = spec;
                            Scene s = base;
                            s.trace.max_depth = depth;
                            s.trace.aa = aa;
                            s.trace.min_weight = mw;
                            try {
                                gl::PassOptions po;
                                po.specialize = spec;
                                po.bvh = bvh;
                                Image image;
                                {
                                    gl::RenderPass pass(s, po);
                                    p.bvh = pass.features().bvh;
                                    for (int i = 0; i < o.warmup; ++i) gl::render_offscreen(pass, o.tile);
                                    for (int i = 0; i < o.frames; ++i) {
                                        gl::Frame f = gl::render_offscreen(pass, o.tile);
                                        p.frames_ms.push_back(f.frame_ms);
                                        result.timing = f.timing;
                                        if (i == 0) {
                                            p.truncated_pixels = f.truncated_pixels;
                                            image = std::move(f.image);
                                        }
                                    }
                                }
                                p.frame_ms = median(p.frames_ms);
                                if (o.count_rays) {
                                    // Counters slow the frame: a separate, untimed one.
                                    po.count_rays = true;
                                    gl::RenderPass counted(s, po);
                                    p.rays = gl::render_offscreen(counted, o.tile).rays.total();
                                    p.rays_per_second = p.frame_ms > 0 ? static_cast<double>(p.rays) / (p.frame_ms * 1e-3) : 0.0;
                                }
                                if (!converged) {
                                    Scene c = base;
                                    c.trace.aa = aa;
                                    c.trace.max_depth = kConvergedDepth;
                                    c.trace.min_weight = kConvergedMinWeight;
                                    converged = reference::render(c).image;
                                }
                                const CompareResult cr = compare_images(image, *converged);
                                p.mean_error_8bit = cr.mean_abs_8bit;
                                p.over_2 = cr.over_2;
                            } catch (const Error& e) {
                                p.failure = e.what();
                            }
                            if (progress) {
                                std::ostringstream line;
                                line << p.scene << " " << p.width << "x" << p.height << " " << point_label(p) << ": ";
                                if (p.ok())
                                    line << fmt(p.frame_ms, 2) << " ms, error " << fmt(p.mean_error_8bit, 4) << " levels";
                                else
                                    line << "failed: " << p.failure;
                                progress(line.str());
                            }
                            result.points.push_back(std::move(p));
                        }
            }
        }
    }
    mark_pareto(result.points);
    return result;
}

std::string to_csv(const SweepResult& r) {
    std::ostringstream csv;
    csv << "scene,spheres,width,height,depth,aa,min_weight,specialize,frames,frame_ms,frame_ms_min,frame_ms_max,timing,rays,"
           "rays_per_second,mean_error_8bit,over_2,truncated_pixels,pareto,bvh,failure\n";
    csv << std::setprecision(9);
    for (const Point& p : r.points) {
        const double lo = p.frames_ms.empty() ? 0.0 : *std::min_element(p.frames_ms.begin(), p.frames_ms.end());
        const double hi = p.frames_ms.empty() ? 0.0 : *std::max_element(p.frames_ms.begin(), p.frames_ms.end());
        csv << csv_field(p.scene) << ',' << p.spheres << ',' << p.width << ',' << p.height << ',' << p.depth << ',' << p.aa << ','
            << p.min_weight << ',' << (p.specialize ? "on" : "off") << ',' << p.frames_ms.size() << ',' << p.frame_ms << ','
            << lo << ',' << hi << ',' << r.timing << ',' << p.rays << ',' << p.rays_per_second << ',' << p.mean_error_8bit
            << ',' << p.over_2 << ',' << p.truncated_pixels << ',' << (p.pareto ? 1 : 0) << ',' << (p.bvh ? "on" : "off") << ',' << csv_field(p.failure) << '\n';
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
                            {"bvh", p.bvh}};
        if (!p.ok()) j["failure"] = p.failure;
        points.push_back(std::move(j));
    }
    return {{"renderer", r.renderer}, {"backend", r.backend}, {"gl_version", r.gl_version}, {"timing", r.timing}, {"frames", r.frames},
            {"warmup", r.warmup}, {"converged", {{"max_depth", kConvergedDepth}, {"min_weight", kConvergedMinWeight}}},
            {"points", points}};
}

SweepResult from_json(const nlohmann::json& j, const std::string& file) {
    SweepResult r;
    std::string where = "(top level)";
    try {
        r.renderer = j.value("renderer", "");
        r.backend = j.value("backend", "");
        r.gl_version = j.value("gl_version", "");
        r.timing = j.value("timing", "");
        r.frames = j.value("frames", 0);
        r.warmup = j.value("warmup", 0);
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

std::string pareto_svg(const SweepResult& r, const std::string& title) {
    constexpr double W = 900, H = 560, L = 80, R = 220, T = 50, B = 60;
    std::vector<const Point*> ok;
    for (const Point& p : r.points)
        if (p.ok() && p.frame_ms > 0) ok.push_back(&p);
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
        << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
    svg << "<text x='" << L << "' y='24' font-size='15'>" << xml_escape(title) << "</text>\n";
    if (ok.empty()) return svg.str() + "<text x='100' y='100'>no point rendered</text>\n</svg>\n";

    double tmin = 1e300, tmax = 0, emax = 0;
    for (const Point* p : ok) {
        tmin = std::min(tmin, p->frame_ms);
        tmax = std::max(tmax, p->frame_ms);
        emax = std::max(emax, p->mean_error_8bit);
    }
    Axis x{std::log10(tmin) - 0.1, std::log10(tmax) + 0.1, L, W - R};
    Axis y{0.0, std::max(2.0, std::ceil(symlog(emax) + 0.05)), H - B, T};
    // Axes, grid and ticks.
    svg << "<rect x='" << L << "' y='" << T << "' width='" << (W - R - L) << "' height='" << (H - B - T)
        << "' fill='none' stroke='#888'/>\n";
    log_ticks(svg, x, true, H - B, T, "");
    for (int k = 0; k <= static_cast<int>(y.hi); ++k) {
        const double py = y.map(k);
        const double value = k == 0 ? 0.0 : kLinear * std::pow(10.0, k - 1);
        svg << "<line x1='" << L << "' y1='" << fmt(py) << "' x2='" << (W - R) << "' y2='" << fmt(py) << "' stroke='#ddd'/>\n"
            << "<text x='" << (L - 6) << "' y='" << fmt(py + 4) << "' text-anchor='end'>" << format_number(value) << "</text>\n";
    }
    svg << "<text x='" << ((L + W - R) / 2) << "' y='" << (H - 18) << "' text-anchor='middle'>frame time, ms (log; median of "
        << r.frames << " frames, " << xml_escape(r.timing) << ")</text>\n"
        << "<text transform='translate(22 " << ((T + H - B) / 2) << ") rotate(-90)' text-anchor='middle'>mean error "
           "against the converged image, 8-bit levels (symlog)</text>\n";

    std::vector<std::string> scenes;
    for (const Point* p : ok)
        if (std::find(scenes.begin(), scenes.end(), p->scene) == scenes.end()) scenes.push_back(p->scene);
    auto px = [&](const Point* p) { return x.map(std::log10(p->frame_ms)); };
    std::vector<std::array<double, 3>> labels;  // x, baseline y, width of each label drawn
    auto py = [&](const Point* p) { return y.map(symlog(p->mean_error_8bit)); };
    for (std::size_t si = 0; si < scenes.size(); ++si) {
        const char* c = colour(si);
        // Every point: filled for the specialised program, hollow for the generic one.
        for (const Point* p : ok) {
            if (p->scene != scenes[si]) continue;
            svg << "<circle cx='" << fmt(px(p)) << "' cy='" << fmt(py(p)) << "' r='3.5' "
                << (p->specialize ? std::string("fill='") + c + "' fill-opacity='0.45'" : std::string("fill='none' stroke='") + c + "'")
                << "><title>" << xml_escape(p->scene + " " + std::to_string(p->width) + "x" + std::to_string(p->height) + " " +
                                            point_label(*p) + ": " + fmt(p->frame_ms, 2) + " ms, " +
                                            fmt(p->mean_error_8bit, 4) + " levels")
                << "</title></circle>\n";
        }
        // The front of each resolution as a staircase, its points labelled.
        std::map<std::pair<int, int>, std::vector<const Point*>> fronts;
        for (const Point* p : ok)
            if (p->scene == scenes[si] && p->pareto) fronts[{p->width, p->height}].push_back(p);
        for (auto& [size, front] : fronts) {
            std::sort(front.begin(), front.end(), [](const Point* a, const Point* b) { return a->frame_ms < b->frame_ms; });
            svg << "<polyline fill='none' stroke='" << c << "' stroke-width='1.8' points='";
            for (std::size_t i = 0; i < front.size(); ++i) {
                if (i > 0) svg << fmt(px(front[i])) << ',' << fmt(py(front[i - 1])) << ' ';
                svg << fmt(px(front[i])) << ',' << fmt(py(front[i])) << ' ';
            }
            svg << "'/>\n";
            for (const Point* p : front) {
                svg << "<circle cx='" << fmt(px(p)) << "' cy='" << fmt(py(p)) << "' r='4.5' fill='" << c
                    << "' stroke='black' stroke-width='0.8'/>\n";
                // Above-right, else below-right, else nothing: overlapping labels help nobody.
                const std::string label = point_label(*p);
                const double w = 5.5 * static_cast<double>(label.size());
                for (double dy : {-6.0, 14.0}) {
                    const double lx = px(p) + 6, ly = py(p) + dy;
                    const bool clash = std::any_of(labels.begin(), labels.end(), [&](const auto& b) {
                        return lx < b[0] + b[2] && b[0] < lx + w && std::abs(ly - b[1]) < 11;
                    });
                    if (clash) continue;
                    labels.push_back({lx, ly, w});
                    svg << "<text x='" << fmt(lx) << "' y='" << fmt(ly) << "' font-size='10' fill='" << c << "'>"
                        << xml_escape(label) << "</text>\n";
                    break;
                }
            }
        }
        const double ly = T + 10 + 20.0 * static_cast<double>(si);
        svg << "<circle cx='" << (W - R + 20) << "' cy='" << fmt(ly) << "' r='5' fill='" << c << "'/>\n<text x='"
            << (W - R + 32) << "' y='" << fmt(ly + 4) << "'>" << xml_escape(scenes[si]) << "</text>\n";
    }
    const double ly = T + 20 + 20.0 * static_cast<double>(scenes.size());
    svg << "<text x='" << (W - R + 14) << "' y='" << fmt(ly) << "'>filled: specialised</text>\n"
        << "<text x='" << (W - R + 14) << "' y='" << fmt(ly + 16) << "'>hollow: generic program</text>\n"
        << "<text x='" << (W - R + 14) << "' y='" << fmt(ly + 32) << "'>line: Pareto front</text>\n"
        << "<text x='" << (W - R + 14) << "' y='" << fmt(ly + 52) << "' font-size='10'>" << xml_escape(r.renderer.substr(0, 34))
        << "</text>\n</svg>\n";
    return svg.str();
}

std::string scaling_svg(const SweepResult& r) {
    // Series: the points of the generated scenes that share every setting but N.
    struct Series {
        std::string label;
        std::vector<std::pair<int, double>> n_ms;
    };
    std::map<std::string, Series> series;
    std::set<int> counts;
    for (const Point& p : r.points) {
        // Only the generated scenes, named for their count.
        const int n = p.spheres;
        if (!p.ok() || p.scene != "spheres-" + std::to_string(n)) continue;
        counts.insert(n);
        const std::string label = std::to_string(p.width) + "x" + std::to_string(p.height) + " " + point_label(p);
        series[label].label = label;
        series[label].n_ms.emplace_back(n, p.frame_ms);
    }
    if (counts.size() < 2) return "";
    double tmin = 1e300, tmax = 0;
    for (const auto& [k, s] : series)
        for (auto [n, ms] : s.n_ms) tmin = std::min(tmin, ms), tmax = std::max(tmax, ms);
    constexpr double W = 900, H = 520, L = 80, R = 240, T = 50, B = 60;
    Axis x{std::log10(*counts.begin()) - 0.1, std::log10(*counts.rbegin()) + 0.1, L, W - R};
    Axis y{std::log10(tmin) - 0.1, std::log10(tmax) + 0.1, H - B, T};
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
        << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
        << "<text x='" << L << "' y='24' font-size='15'>frame time against the number of spheres ("
        << xml_escape(r.renderer.substr(0, 40)) << ")</text>\n"
        << "<rect x='" << L << "' y='" << T << "' width='" << (W - R - L) << "' height='" << (H - B - T)
        << "' fill='none' stroke='#888'/>\n";
    for (int n : counts) {
        const double p = x.map(std::log10(n));
        svg << "<line x1='" << fmt(p) << "' y1='" << T << "' x2='" << fmt(p) << "' y2='" << (H - B) << "' stroke='#ddd'/>\n"
            << "<text x='" << fmt(p) << "' y='" << (H - B + 16) << "' text-anchor='middle'>" << n << "</text>\n";
    }
    for (int e = static_cast<int>(std::floor(y.lo)); e <= static_cast<int>(std::ceil(y.hi)); ++e)
        for (int m : {1, 2, 5}) {
            const double v = std::log10(m) + e;
            if (v < y.lo || v > y.hi) continue;
            svg << "<line x1='" << L << "' y1='" << fmt(y.map(v)) << "' x2='" << (W - R) << "' y2='" << fmt(y.map(v))
                << "' stroke='#ddd'/>\n<text x='" << (L - 6) << "' y='" << fmt(y.map(v) + 4) << "' text-anchor='end'>"
                << format_number(m * std::pow(10.0, e)) << "</text>\n";
        }
    svg << "<text x='" << ((L + W - R) / 2) << "' y='" << (H - 18) << "' text-anchor='middle'>spheres (log)</text>\n"
        << "<text transform='translate(22 " << ((T + H - B) / 2) << ") rotate(-90)' text-anchor='middle'>frame time, ms (log)</text>\n";
    std::size_t i = 0;
    for (auto& [k, s] : series) {
        std::sort(s.n_ms.begin(), s.n_ms.end());
        const char* c = colour(i);
        svg << "<polyline fill='none' stroke='" << c << "' stroke-width='1.8' points='";
        for (auto [n, ms] : s.n_ms) svg << fmt(x.map(std::log10(n))) << ',' << fmt(y.map(std::log10(ms))) << ' ';
        svg << "'/>\n";
        for (auto [n, ms] : s.n_ms)
            svg << "<circle cx='" << fmt(x.map(std::log10(n))) << "' cy='" << fmt(y.map(std::log10(ms))) << "' r='3.5' fill='" << c
                << "'><title>" << n << " spheres: " << fmt(ms, 2) << " ms</title></circle>\n";
        const double ly = T + 10 + 20.0 * static_cast<double>(i);
        svg << "<line x1='" << (W - R + 10) << "' y1='" << fmt(ly) << "' x2='" << (W - R + 28) << "' y2='" << fmt(ly)
            << "' stroke='" << c << "' stroke-width='2'/>\n<text x='" << (W - R + 34) << "' y='" << fmt(ly + 4) << "'>"
            << xml_escape(s.label) << "</text>\n";
        ++i;
    }
    return svg.str() + "</svg>\n";
}

void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    ensure_output_directory(dir, "--out");
    // Every file is staged before any is renamed: each is then either old or whole.
    std::vector<std::unique_ptr<OutputFile>> staged;
    for (const auto& [name, contents] : files) {
        staged.push_back(std::make_unique<OutputFile>(dir / name, "bench file"));
        staged.back()->write(contents);
    }
    for (auto& out : staged) out->commit();
}

}  // namespace whitted::bench
