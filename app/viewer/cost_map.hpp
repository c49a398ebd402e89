// What each 4x4 block of the picture cost to trace, in ms a pixel, as the
// viewer last measured it: the next run of tiles is sized by the cost of the
// pixels it will cover, not of the pixels just drawn (a run that moves from
// the sky onto the glass can cost a hundred times more a pixel). Values from
// an earlier picture (before a change of depth or camera) are scaled by how
// far the predictions of this picture's runs were off so far. Before any
// block is measured, a guess of each block's rays (cost_prior.hpp) times the
// cost of a ray, learnt from the runs drawn, predicts it. Pure arithmetic,
// tested without GL.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "gl/accumulator.hpp"

namespace whitted::viewer {

class CostMap {
public:
    static constexpr int kCell = 4;

    // A w x h picture; a new size forgets everything.
    void resize(int w, int h);
    // A new picture: what was measured stays, as an estimate; a guess of
    // rays is forgotten (it was the old picture's).
    void new_picture();
    // Forgets everything, as a new size does.
    void forget() { resize(0, 0); }
    // Each block's rays a pixel, guessed (row-major, as many as the blocks;
    // empty: none), and which blocks may trace secondary rays (empty: none):
    // a block never measured costs that many times the cost of a ray of its
    // kind, once a step of mostly that kind has measured it (a secondary
    // ray, shaded and pushed on the stack, costs more than a primary ray
    // into the sky: with one price for both, a step at depth 16, aa 2
    // traced 165 ms of its 16-ms budget). `ms_per_ray_bound` (0: none), a
    // cost known to be above the GPU's, prices the rays of blocks without
    // secondary rays until a step measures them: without it the first step
    // was a block a strip, mostly its wait, which priced a ray ten times
    // too high, and the start-up pass crept up on its runs' size.
    void set_prior(std::vector<float> rays_per_pixel, std::vector<std::uint8_t> deep = {}, double ms_per_ray_bound = 0.0);
    // The thread-ms of a ray in blocks of that kind, as learnt (0: not yet).
    double ms_per_ray(bool deep = false) const { return ms_per_ray_[deep ? 1 : 0]; }
    // The predicted ms of `r`; `unknown` receives its pixels never measured
    // (predicted as the block above, or else at `fallback_ms_per_pixel`),
    // `older` the part predicted from an earlier picture's values.
    double predict(const gl::TileRect& r, double fallback_ms_per_pixel, long long* unknown = nullptr,
                   double* older = nullptr) const;
    // One step drew `runs` in `ms` (wall time, on `threads` threads): each
    // run is given a share as its prediction says, the step having taken
    // as long as its largest run or its runs shared among the threads,
    // whichever is more; the scale of older values follows.
    void learn(const std::vector<gl::TileRect>& runs, double ms, double fallback_ms_per_pixel, int threads = 1);
    // Whether pixel (x, y)'s block was never measured.
    bool unknown_at(int x, int y) const { return ms_[cell(x / kCell, y / kCell)] < 0; }
    // Whether any block was ever measured.
    bool empty() const { return measured_ == 0; }
    double scale() const { return scale_; }

private:
    std::size_t cell(int cx, int cy) const { return static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(cx); }
    // Calls f(block index, pixels of `r` in it) for each block `r` covers.
    template <typename F>
    void for_each_block(const gl::TileRect& r, F&& f) const {
        for (int y = r.y; y < r.y + r.h; y = std::min(r.y + r.h, (y / kCell + 1) * kCell))
            for (int x = r.x; x < r.x + r.w;) {
                const int x1 = std::min(r.x + r.w, (x / kCell + 1) * kCell), y1 = std::min(r.y + r.h, (y / kCell + 1) * kCell);
                f(cell(x / kCell, y / kCell), static_cast<double>(x1 - x) * (y1 - y));
                x = x1;
            }
    }
    double cell_cost(std::size_t i) const;  // ms a pixel, this picture's scale; < 0 unknown
    int kind(std::size_t i) const { return prior_deep_.empty() ? 0 : prior_deep_[i]; }
    bool guessed(std::size_t i) const { return ms_[i] < 0 && !prior_.empty() && ms_per_ray_[kind(i)] > 0; }

    int w_ = 0, h_ = 0, cols_ = 0, rows_ = 0;
    std::vector<float> ms_;           // ms a pixel; < 0: never measured
    std::vector<std::uint32_t> gen_;  // the picture it was measured in
    std::uint32_t picture_ = 1;
    std::size_t measured_ = 0;
    double scale_ = 1.0;  // this picture's cost over the older values', as measured so far
    std::vector<float> prior_;             // rays a pixel, guessed; empty: none
    std::vector<std::uint8_t> prior_deep_;  // 1: the block may trace secondary rays
    double ms_per_ray_[2] = {0, 0};        // thread-ms a ray, by kind: the steps' of it, all together
    double calibrated_ms_[2] = {0, 0};     // those steps' thread-ms
    double calibrated_rays_[2] = {0, 0};   // and rays
};

}  // namespace whitted::viewer
