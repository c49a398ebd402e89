// The viewer's picture: the render pass and its progressive passes, drawn
// a few tiles at a time within a time budget per display refresh, so that
// however long a frame takes the window keeps redrawing and taking input.
// A picture starts with the scene's aa grid (the headless frame, exactly);
// each further pass adds one jittered sample per pixel (Halton 2, 3). A
// change restarts the picture; until its first pass reaches a tile the
// screen keeps the previous picture there.
#pragma once

#include <future>
#include <memory>
#include <vector>

#include "core/image.hpp"
#include "core/scene.hpp"
#include "gl/accumulator.hpp"
#include "gl/render_pass.hpp"
#include "cost_map.hpp"
#include "cost_prior.hpp"
#include "tile_plan.hpp"

namespace whitted::viewer {

class RenderSession {
public:
    // Shaders are read into `inputs` (the command's, which must outlive this).
    RenderSession(const Scene& scene, const gl::PassOptions& options, Inputs& inputs);

    // A changed scene or switches: the program for them (may throw, keeping
    // the old state), then a new picture.
    void update(const Scene& scene, const gl::Toggles& toggles);
    // Re-reads the shader files (may throw), then a new picture.
    void reload_shaders();
    // Whether the live twin of the pass's program (gl::RenderPass::
    // live_twin_pending()) is still to be built: once the picture is up.
    bool twin_pending() const { return has_picture() && pass_->live_twin_pending(); }
    // Builds and compiles it, the picture left as it is (may throw).
    void prepare_twin();
    // Starts the picture over: its first pass next.
    void restart();

    // Draws runs of tiles until `budget_ms` have passed (at least one run
    // when there is work), each sized by what its pixels cost last time
    // (CostMap) to the budget's rest. A pass under way always goes on; a new
    // one starts only while `passes_allowed` > 0, which each completed pass
    // decrements. Returns the passes completed.
    int step(double budget_ms, int& passes_allowed);
    // The tracing time of the last step() and the longest of its draws
    // (a draw is the runs of tiles drawn together; the step stops after the
    // first draw that reaches the budget).
    double last_step_ms() const { return step_ms_; }
    double last_step_longest_draw_ms() const { return step_longest_ms_; }

    bool in_pass() const { return in_pass_; }
    // The picture's first pass is complete: it can be saved.
    bool has_picture() const { return passes_ > 0; }
    int passes() const { return passes_; }           // complete passes of this picture
    int samples_per_pixel() const { return samples_; }
    double pass_progress() const { return in_pass_ ? plan_.progress() : 0.0; }
    double last_pass_ms() const { return last_pass_ms_; }
    // Every complete pass's tracing time, in order (all pictures; the summary's passes_ms).
    const std::vector<double>& pass_times_ms() const { return pass_times_; }
    // Whether the next runs are sized from what this session measured
    // (false: from the guess, as at the start; after a new depth, aa, model
    // or switch, whose costs the old values do not predict).
    bool measured() const { return !costs_.empty(); }
    int tiles_drawn() const { return tiles_; }
    int strips() const { return in_pass_ ? plan_.strips() : strips_; }  // of the pass under way (else the most)
    // The strips of a pass begun with steps of `budget_ms` (TilePlan): one
    // a thread where it takes a few steps, else four.
    int pass_strips(double budget_ms) const;
    std::size_t cut_short() const { return accum_.cut_short(); }
    std::size_t pixel_count() const;

    // The picture: after the first pass alone that pass exactly (equal to
    // `whitted render`), later each pixel's mean. Needs has_picture().
    Image picture() const;
    // The textures present() shows, for a Presenter of another context.
    gl::PictureTextures textures() const { return accum_.textures(); }
    // Draws the picture into the window rectangle (GL's, y up).
    void present(int fb_w, int fb_h, int x, int y, int w, int h, bool highlight) {
        accum_.present(fb_w, fb_h, x, y, w, h, highlight);
    }

    gl::RenderPass& pass() { return *pass_; }
    const gl::RenderPass& pass() const { return *pass_; }

private:
    void begin_pass(double budget_ms);
    void warm_up();
    // The pixels a run from `at` may cover in `room_ms`, at the cost map's prediction.
    long long run_pixels(const TilePlan::Cursor& at, double room_ms) const;

    std::unique_ptr<gl::RenderPass> pass_;
    gl::Toggles toggles_;  // the pass's, as last updated
    gl::Accumulator accum_;
    TilePlan plan_;
    CostMap costs_;
    int strips_ = 1;   // the most a pass has (TilePlan)
    int threads_ = 1;  // the driver's (llvmpipe runs one a core)
    bool in_pass_ = false, first_ = true;
    int passes_ = 0, samples_ = 0, tiles_ = 0;
    float ox_ = 0.5f, oy_ = 0.5f;
    double ms_per_pixel_ = 0.0;  // running mean, for pixels the cost map has not seen
    long long unknown_cap_ = 0;  // pixels never measured a run may take
    long long deep_cap_ = 0;     // of those, where secondary rays may begin
    long long shallow_pixels_ = 0;        // of this picture's largest step without secondary rays
    double shallow_ms_per_pixel_ = 0.0;   // its thread-ms a pixel (0: none yet)
    double step_ms_ = 0.0, step_longest_ms_ = 0.0;
    double pass_ms_ = 0.0, last_pass_ms_ = 0.0;
    // The start-up picture's guess of each block's rays (cost_prior.hpp),
    // what it took (the first pass's time: the wait for it, when it was
    // made during the compile) and the view it is of.
    struct PriorView {
        glm::dvec3 position, look_at, up;
        double vfov = 0.0;
        int w = 0, h = 0, depth = 0;
        bool operator==(const PriorView&) const = default;
    };
    static PriorView view_of(const Scene& s);
    // Starts the guess for `scene` on threads of its own, to be taken by
    // restart(): made while the driver compiles the program.
    void start_prior(const Scene& scene);
    std::future<CostPrior> prior_job_;
    PriorView prior_job_view_;
    std::vector<float> prior_rays_;  // empty: none (or it ran out of time)
    double prior_ms_ = 0.0;
    double prior_ms_per_ray_ = 0.0;  // the CPU's, the bound of the GPU's (CostMap::set_prior)
    // The tracer's own shaders, as built at the start: the CPU's cost of a
    // ray bounds theirs; not a --shader's, nor files edited since.
    bool stock_shaders_ = true;
    PriorView prior_view_;
    bool prior_tried_ = false;  // for prior_view_
    std::vector<double> pass_times_;
};

// Halton (2, 3): well-spread jitter offsets for the progressive samples.
float halton(int index, int base);

}  // namespace whitted::viewer
