#include "bench/plots.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "bench/format.hpp"

namespace whitted::bench {

namespace {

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

// The 1, 2, 5 ticks of each decade on the log axis `x`, each with its grid line from y0 to y1.
void log_ticks(std::ostringstream& svg, const Axis& x, double y0, double y1) {
    for (int e = static_cast<int>(std::floor(x.lo)); e <= static_cast<int>(std::ceil(x.hi)); ++e)
        for (int m : {1, 2, 5}) {
            const double v = std::log10(m) + e;
            if (v < x.lo - 1e-9 || v > x.hi + 1e-9) continue;
            const double px = x.map(v);
            svg << "<line x1='" << fmt(px) << "' y1='" << fmt(y0) << "' x2='" << fmt(px) << "' y2='" << fmt(y1)
                << "' stroke='#ddd'/>\n<text x='" << fmt(px) << "' y='" << fmt(y0 + 16) << "' text-anchor='middle'>"
                << format_number(m * std::pow(10.0, e)) << "</text>\n";
        }
}

}  // namespace

std::string pareto_svg(const SweepResult& r, const std::string& title) {
    constexpr double W = 900, H = 560, L = 80, R = 220, T = 50, B = 60;
    std::vector<const Point*> ok;
    for (const Point& p : r.points)
        if (p.ok() && p.frame_ms > 0) ok.push_back(&p);
    std::ostringstream svg;
    svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
        << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
    // The title, and under it what was measured where and when.
    std::set<std::string> sizes;
    for (const Point& p : r.points) sizes.insert(std::to_string(p.width) + "x" + std::to_string(p.height));
    std::string subtitle;
    for (const auto& size : sizes) subtitle += (subtitle.empty() ? "" : ", ") + size;
    if (!r.renderer.empty()) subtitle += (subtitle.empty() ? "" : "; ") + r.renderer.substr(0, 60);
    if (!r.date.empty()) subtitle += (subtitle.empty() ? "" : "; ") + r.date;
    svg << "<text x='" << L << "' y='22' font-size='15'>" << xml_escape(title) << "</text>\n"
        << "<text x='" << L << "' y='40' font-size='11' fill='#444'>" << xml_escape(subtitle) << "</text>\n";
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
    log_ticks(svg, x, H - B, T);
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
    std::vector<std::array<double, 2>> dots;  // every point drawn, of every scene: labels keep off them
    for (const Point* p : ok) dots.push_back({px(p), py(p)});
    // Every front of every scene and size, fastest first, and the segments
    // of their staircases (horizontal and vertical): labels keep off them too.
    std::vector<std::pair<std::size_t, std::vector<const Point*>>> fronts;  // scene index, front
    for (std::size_t si = 0; si < scenes.size(); ++si) {
        std::map<std::pair<int, int>, std::vector<const Point*>> by_size;
        for (const Point* p : ok)
            if (p->scene == scenes[si] && p->pareto) by_size[{p->width, p->height}].push_back(p);
        for (auto& [size, front] : by_size) {
            std::sort(front.begin(), front.end(), [](const Point* a, const Point* b) { return a->frame_ms < b->frame_ms; });
            fronts.emplace_back(si, front);
        }
    }
    std::vector<std::array<double, 4>> segments;  // x0, y0, x1, y1
    for (const auto& [si, front] : fronts)
        for (std::size_t i = 1; i < front.size(); ++i) {
            segments.push_back({px(front[i - 1]), py(front[i - 1]), px(front[i]), py(front[i - 1])});
            segments.push_back({px(front[i]), py(front[i - 1]), px(front[i]), py(front[i])});
        }
    auto tooltip = [](const Point* p) {
        std::string t = p->scene + " " + std::to_string(p->width) + "x" + std::to_string(p->height) + " " + point_label(*p) + ": " +
                        fmt(p->frame_ms, 2) + " ms, " + fmt(p->mean_error_8bit, 4) + " levels";
        if (p->truncated_pixels)
            t += "; CUT SHORT by the driver in " + std::to_string(p->truncated_pixels) +
                 " pixels (its loop limit): neither its time nor its error is the whole ray tree's";
        return t;
    };
    bool any_cut = false;
    for (std::size_t si = 0; si < scenes.size(); ++si) {
        const char* c = colour(si);
        // Every point: filled for the specialised program, hollow for the
        // generic one; a point the driver cut short is a cross.
        for (const Point* p : ok) {
            if (p->scene != scenes[si]) continue;
            const double cx = px(p), cy = py(p);
            if (p->truncated_pixels) {
                any_cut = true;
                svg << "<path d='M" << fmt(cx - 4) << ',' << fmt(cy - 4) << " L" << fmt(cx + 4) << ',' << fmt(cy + 4) << " M"
                    << fmt(cx - 4) << ',' << fmt(cy + 4) << " L" << fmt(cx + 4) << ',' << fmt(cy - 4) << "' stroke='" << c
                    << "' stroke-width='" << (p->specialize ? "2.2" : "1.2") << "'><title>" << xml_escape(tooltip(p))
                    << "</title></path>\n";
                continue;
            }
            svg << "<circle cx='" << fmt(cx) << "' cy='" << fmt(cy) << "' r='3.5' "
                << (p->specialize ? std::string("fill='") + c + "' fill-opacity='0.45'" : std::string("fill='none' stroke='") + c + "'")
                << "><title>" << xml_escape(tooltip(p)) << "</title></circle>\n";
        }
        // The front of each resolution as a staircase, its points labelled.
        for (const auto& [front_scene, front] : fronts) {
            if (front_scene != si) continue;
            svg << "<polyline fill='none' stroke='" << c << "' stroke-width='1.8' points='";
            for (std::size_t i = 0; i < front.size(); ++i) {
                if (i > 0) svg << fmt(px(front[i])) << ',' << fmt(py(front[i - 1])) << ' ';
                svg << fmt(px(front[i])) << ',' << fmt(py(front[i])) << ' ';
            }
            svg << "'/>\n";
            for (const Point* p : front) {
                svg << "<circle cx='" << fmt(px(p)) << "' cy='" << fmt(py(p)) << "' r='4.5' fill='" << c
                    << "' stroke='black' stroke-width='0.8'><title>" << xml_escape(tooltip(p)) << "</title></circle>\n";
                // The first of eight places around the point whose box (10 px
                // text, 5.5 px a character, 1.5 px of margin) covers no other
                // label, no point of any scene, no line of any front and
                // stays inside the plot; else no label: a label over a point
                // or a line hides what it is not about.
                const std::string label = point_label(*p) + (p->truncated_pixels ? " cut" : "");
                const double w = 5.5 * static_cast<double>(label.size());
                const double cx = px(p), cy = py(p);
                const std::array<std::array<double, 2>, 8> offsets = {{{7, -5}, {7, 13}, {-7 - w, -5}, {-7 - w, 13},
                                                                       {7, 4}, {-7 - w, 4}, {-w / 2, -9}, {-w / 2, 19}}};
                for (const auto& [dx, dy] : offsets) {
                    const double lx = cx + dx, ly = cy + dy;  // text's left end and baseline
                    const double top = ly - 8.0, bottom = ly + 2.0;
                    if (lx < L + 2 || lx + w > W - R - 2 || top < T + 2 || bottom > H - B - 2) continue;
                    const bool on_label = std::any_of(labels.begin(), labels.end(), [&](const auto& b) {
                        return lx < b[0] + b[2] && b[0] < lx + w && top < b[1] + 2.0 && b[1] - 8.0 < bottom;
                    });
                    const bool on_point = std::any_of(dots.begin(), dots.end(), [&](const auto& d) {
                        const double nx = std::clamp(d[0], lx, lx + w), ny = std::clamp(d[1], top, bottom);
                        return (nx - d[0]) * (nx - d[0]) + (ny - d[1]) * (ny - d[1]) < 5.0 * 5.0;
                    });
                    const bool on_line = std::any_of(segments.begin(), segments.end(), [&](const auto& g) {
                        const double x0 = std::min(g[0], g[2]) - 1.5, x1 = std::max(g[0], g[2]) + 1.5;
                        const double y0 = std::min(g[1], g[3]) - 1.5, y1 = std::max(g[1], g[3]) + 1.5;
                        return x0 < lx + w && lx < x1 && y0 < bottom && top < y1;
                    });
                    if (on_label || on_point || on_line) continue;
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
        << "<text x='" << (W - R + 14) << "' y='" << fmt(ly + 32) << "'>line: Pareto front</text>\n";
    if (any_cut)
        svg << "<text x='" << (W - R + 14) << "' y='" << fmt(ly + 48) << "'>cross: cut short by the</text>\n<text x='"
            << (W - R + 14) << "' y='" << fmt(ly + 62) << "'>driver (time, error not</text>\n<text x='" << (W - R + 14)
            << "' y='" << fmt(ly + 76) << "'>the whole tree's)</text>\n";
    svg << "</svg>\n";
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

}  // namespace whitted::bench
