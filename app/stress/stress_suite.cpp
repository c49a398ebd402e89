#include "stress_suite.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/image_compare.hpp"
#include "core/image_io.hpp"
#include "core/scene_loader.hpp"
#include "gl/offscreen.hpp"
#include "reference/reference_tracer.hpp"

namespace whitted::stress {
namespace {

// The shader's image; pixels the driver cut short are counted in `truncated`.
Image render_gl(const Scene& scene, bool naive, std::size_t& truncated, Inputs& inputs) {
    gl::PassOptions options;
    options.naive = naive;
    gl::RenderPass pass(scene, options, inputs);
    gl::Frame frame = gl::render_offscreen(pass);
    truncated += frame.truncated_pixels;
    return std::move(frame.image);
}

std::size_t non_finite(const Image& img) {
    return static_cast<std::size_t>(std::count_if(img.rgb.begin(), img.rgb.end(), [](float v) { return !std::isfinite(v); }));
}

Outcome run_compare(const Case& c, const RunOptions& o, Inputs& inputs) {
    Outcome out;
    Scene scene = load_scene(c.scene, inputs);
    Scene truth = load_scene(c.truth, inputs);
    Image gl = render_gl(scene, o.naive, out.truncated, inputs);
    Image ref = reference::render(truth).image;
    CompareResult r = compare_images(gl, ref);
    out.measured = r.outside_neighbourhood;
    out.strict = r.over_2;
    out.bad_pixels = static_cast<std::size_t>(std::llround(r.outside_neighbourhood * static_cast<double>(r.pixels)));
    out.nans = r.nan_a + r.inf_a;
    out.pass = out.measured <= c.bound && out.nans == 0 && out.truncated == 0;
    if (!o.image_dir.empty()) {
        write_image(gl, o.image_dir / (c.name + "-gl.png"), inputs);
        write_image(ref, o.image_dir / (c.name + "-ref.png"), inputs);
        write_image(diff_heatmap(gl, ref), o.image_dir / (c.name + "-diff.png"), inputs);
    }
    return out;
}

// Every level adds kr/kt-weighted, non-negative terms, so no pixel may get
// darker as max_depth grows, and the change per level must die out.
Outcome run_depth_sweep(const Case& c, const RunOptions& o, Inputs& inputs) {
    Outcome out;
    Scene scene = load_scene(c.scene, inputs);
    const int deepest = scene.trace.max_depth;
    Image prev;
    std::vector<char> bad(static_cast<std::size_t>(scene.width * scene.height), 0);
    double worst_drop = 0.0, last_change = 0.0;
    for (int d = 0; d <= deepest; ++d) {
        scene.trace.max_depth = d;
        Image img = render_gl(scene, o.naive, out.truncated, inputs);
        out.nans += non_finite(img);
        if (d > 0) {
            last_change = 0.0;
            for (std::size_t i = 0; i < img.rgb.size(); ++i) {
                double drop = (static_cast<double>(prev.rgb[i]) - img.rgb[i]) * 255.0;
                if (drop > c.bound) bad[i / 3] = 1;
                worst_drop = std::max(worst_drop, drop);
                last_change = std::max(last_change, std::abs(drop));
            }
        }
        prev = std::move(img);
    }
    out.bad_pixels = static_cast<std::size_t>(std::count(bad.begin(), bad.end(), 1));
    out.measured = worst_drop;
    out.strict = last_change;
    // Converged: the last level changes no pixel by a whole level.
    out.pass = out.bad_pixels == 0 && out.nans == 0 && out.truncated == 0 && last_change < 1.0;
    std::ostringstream note;
    note << "largest drop " << worst_drop << " levels; depth " << deepest - 1 << " -> " << deepest << " changes at most "
         << last_change << " levels";
    out.note = note.str();
    return out;
}

}  // namespace

std::vector<Case> load_suite(const std::filesystem::path& manifest, Inputs& inputs) {
    JsonFile doc = JsonFile::read(manifest, "stress suite", kMaxTextBytes, inputs);
    doc.set_fix("see scenes/stress/suite.json for the shape");
    std::vector<Case> cases;
    const auto dir = manifest.parent_path();
    for (const JsonValue& e : doc.root().expect(doc.json().is_object(), "an object { \"cases\": [ ... ] }").at("cases").items("an array of cases")) {
        e.expect(e.json().is_object(), "an object with name, scene and bound").object({"name", "kind", "scene", "truth", "bound", "why"});
        Case c;
        c.name = e.at("name").file_name_part();  // it names image files under --images
        c.kind = e.has("kind") ? e.at("kind").nonempty_string() : "compare";
        c.scene = dir / e.at("scene").nonempty_string();
        c.truth = e.has("truth") ? dir / e.at("truth").nonempty_string() : c.scene;
        if ((c.bound = e.at("bound").number()) < 0.0) e.at("bound").fail("must be a number, 0 or more");
        if (e.has("why")) c.why = e.at("why").nonempty_string();
        if (c.kind != "compare" && c.kind != "depth-sweep") e.at("kind").fail("must be compare or depth-sweep");
        cases.push_back(c);
    }
    return cases;
}

Outcome run_case(const Case& c, const RunOptions& options, Inputs& inputs) {
    Outcome out = c.kind == "depth-sweep" ? run_depth_sweep(c, options, inputs) : run_compare(c, options, inputs);
    out.name = c.name;
    out.bound = c.bound;
    return out;
}

}  // namespace whitted::stress
