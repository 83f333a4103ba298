#include "kernels/plan/l1_tiling.h"

#include <algorithm>

namespace gap8::plan {

namespace {

int ceil_div(int a, int b) { return (a + b - 1) / b; }

/// Input rows (or columns) an output tile of `out` rows needs (DORY: tile_h_out*s = tile_h_in - (k-1) +
/// (s-1), minus the pads when the tile spans the whole dimension), never more than the input has.
int in_extent(int out, int out_total, int in_total, int k, int s, int pad_lo, int pad_hi) {
    int in = (out - 1) * s + k;
    if (out == out_total) in -= pad_lo + pad_hi;
    return std::min(in, in_total);
}

/// Input rows of the last (border) tile, which starts at output row `start`: DORY loads everything up to the
/// end of the input (for a 1x1 stride-2 layer that is one row or column more than the window needs).
int last_in_extent(int start, int in_total, int s, int pad) {
    return in_total - std::max(0, start * s - pad);
}

bool standard_conv(const net::Layer& l) { return l.op == net::Op::Conv && l.groups == 1; }
/// A 1x1 stride-1 unpadded convolution reads its input directly (pulp_nn_pointwise_HoWo_parallel).
bool pointwise(const net::Layer& l) { return l.win == net::Window::square(1, 1, 0); }

/// im2col (standard conv, not for 1x1 stride 1 which reads the input directly) or the depthwise column
/// buffer.
int64_t im2col_bytes(const net::Layer& l, int cores, int n_in, int h_in) {
    const net::Window& w = l.win;
    if (l.depthwise()) return int64_t(cores) * (w.kw * (h_in + w.pt + w.pb) + w.kw);
    if (standard_conv(l) && !pointwise(l)) return 2LL * cores * w.kh * w.kw * n_in;
    return 0;
}

int64_t objective(const net::Layer& l, const TileDims& t, int64_t bytes, TilerObjective kind) {
    const int C = l.out.c, H = l.out.h, W = l.out.w, n = t.n_out, h = t.h_out, w = t.w_out;
    if (l.depthwise())
        return bytes + 10000LL * (n > 7) + 20000LL * ((n - 1) % 16) + 10000LL * (h % 4 == 0) +
               1000LL * (w + h) + 100LL * ((H - 1) % h) + 100LL * ((W - 1) % w) +
               100LL * (((C - 1) % n) > 7) + 100LL * (((H - 1) % h) % 4);
    // The legacy weighting, divided by its common factor 64: bytes count 4x (they are in 1/32 bits there),
    // the channel reward is 10,000 and the channel-border term is counted twice.
    const bool legacy = kind == TilerObjective::Legacy;
    return (legacy ? 4 : 1) * bytes + 2000000LL * ((h - 1) % 8) + 3000000LL * ((w - 1) % 2) +
           1000000LL * ((n - 1) % 4) + 1000000LL * (h * w >= 16) + (legacy ? 10000LL : 100000LL) * n +
           (legacy ? 20000LL : 10000LL) * ((C - 1) % n) + 10000LL * (((C - 1) % n) % 4) +
           20000LL * (((H - 1) % h) % 8) + 30000LL * (((W - 1) % w) % 2);
}

} // namespace

L1Tiling evaluate_tiling(const net::Layer& l, const PlannerLimits& limits, int n_out, int h_out, int w_out) {
    L1Tiling r;
    TileDims& t = r.tile;
    t.n_out = n_out, t.h_out = h_out, t.w_out = w_out;
    const bool whole_channels_in = standard_conv(l) || l.op == net::Op::Linear;
    t.n_in = whole_channels_in ? l.in.c : n_out;
    const net::Window& wn = l.win;
    t.h_in = in_extent(h_out, l.out.h, l.in.h, wn.kh, wn.sh, wn.pt, wn.pb);
    t.w_in = in_extent(w_out, l.out.w, l.in.w, wn.kw, wn.sw, wn.pl, wn.pr);
    if (l.op == net::Op::Linear) t.h_in = l.in.h, t.w_in = l.in.w;
    r.tiles_n = ceil_div(l.out.c, n_out), r.tiles_h = ceil_div(l.out.h, h_out),
    r.tiles_w = ceil_div(l.out.w, w_out);
    r.last = t;
    r.last.n_out = l.out.c - (r.tiles_n - 1) * n_out;
    if (!whole_channels_in) r.last.n_in = r.last.n_out;
    r.last.h_out = l.out.h - (r.tiles_h - 1) * h_out;
    r.last.w_out = l.out.w - (r.tiles_w - 1) * w_out;
    if (r.tiles_h > 1) r.last.h_in = last_in_extent((r.tiles_h - 1) * h_out, l.in.h, wn.sh, wn.pt);
    if (r.tiles_w > 1) r.last.w_in = last_in_extent((r.tiles_w - 1) * w_out, l.in.w, wn.sw, wn.pl);

    r.x_bytes = int64_t(t.h_in) * t.w_in * t.n_in;
    r.y_bytes = l.op == net::Op::Linear && l.out_int32 ? int64_t(n_out) * 4 : int64_t(h_out) * w_out * n_out;
    if (l.op == net::Op::Conv) {
        r.weights_bytes = int64_t(n_out) * wn.kh * wn.kw * (l.depthwise() ? 1 : t.n_in);
    } else if (l.op == net::Op::Linear) {
        r.weights_bytes = int64_t(n_out) * t.n_in * t.h_in * t.w_in + (l.bias ? n_out : 0);
    }
    if (l.has_constants()) r.constants_bytes = int64_t(n_out) * 2 * (l.bn_bits / 8);
    r.im2col_bytes = im2col_bytes(l, limits.cores, t.n_in, t.h_in);
    const int64_t inputs = l.op == net::Op::Add ? 2 * r.x_bytes : r.x_bytes;
    const int64_t buffers = inputs + r.y_bytes + r.weights_bytes + r.constants_bytes;
    r.single_tile = r.tiles() == 1;
    r.footprint_bytes = (r.single_tile ? 1 : 2) * buffers + r.im2col_bytes + limits.tiler_reserved_bytes;
    r.fits = r.footprint_bytes <= limits.l1_budget_bytes();
    r.objective = r.single_tile ? 0 : objective(l, t, r.footprint_bytes, limits.objective);
    return r;
}

namespace {

/// The largest w in [1, W - 1] whose tile (n, h, w) fits, 0 if none. For w < W the footprint does not
/// decrease as w grows (the tile is double-buffered, and the input columns (w - 1) * s + k, capped at the
/// input's, the output and nothing else depend on w), so the tiles that fit are w = 1 .. the answer.
/// w = W is not in the range: its input columns lose the pads and may be fewer.
int widest_fitting_below_full(const net::Layer& l, const PlannerLimits& limits, int n, int h) {
    int lo = 0, hi = l.out.w - 1; // fits(lo) (0: none), the answer is in [lo, hi]
    while (lo < hi) {
        const int mid = lo + (hi - lo + 1) / 2;
        if (evaluate_tiling(l, limits, n, h, mid).fits)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

} // namespace

L1Tiling tile_layer(const net::Layer& l, const PlannerLimits& limits) {
    L1Tiling whole = evaluate_tiling(l, limits, l.out.c, l.out.h, l.out.w);
    if (whole.fits || l.op == net::Op::Linear) return whole; // DORY runs the FC as one tile
    L1Tiling best = evaluate_tiling(l, limits, 1, 1, 1);
    bool found = false;
    const auto consider = [&](int n, int h, int w) {
        L1Tiling t = evaluate_tiling(l, limits, n, h, w);
        if (t.fits && (!found || t.objective > best.objective)) best = t, found = true;
    };
    // Every tile in the order n, h, w from the largest down (ties keep the first), the tiles that cannot
    // fit skipped: w = W, then the fitting w below it (widest_fitting_below_full).
    for (int n = l.out.c; n >= 1; --n)
        for (int h = l.out.h; h >= 1; --h) {
            if (n != l.out.c || h != l.out.h) consider(n, h, l.out.w);
            for (int w = widest_fitting_below_full(l, limits, n, h); w >= 1; --w)
                consider(n, h, w);
        }
    return best;
}

} // namespace gap8::plan
