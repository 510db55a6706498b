//! Which pixels a primitive covers: integer edge functions on 1/256-pixel snapped positions
//! with llvmpipe's fill rule, answered one row at a time as an exact span. Spans are computed
//! by integer division from absolute pixel coordinates, so coverage does not depend on how the
//! buffer is cut into rectangles (tiles) for rasterization.

use super::convert::{SUBPIXEL_BITS, SUBPIXEL_ONE};
use super::plan::PixelRect;

/// Snapped coordinates beyond this magnitude (in 1/256 pixel) make the row arithmetic use
/// 128-bit integers; below it every intermediate fits comfortably in i64.
pub(super) const NARROW_COORD_LIMIT: i64 = 1 << 28;
/// Rectangles with fewer rows than this take the per-row division instead of the walk.
const WALK_MIN_ROWS: i32 = 8;
/// Pixel coordinates of the clip rectangle allowed on the i64 path.
const NARROW_PIXEL_LIMIT: i32 = 1 << 24;
/// Primitives whose bounds are at most this many pixels wide (and [`TABLE_ROWS`] high) get
/// their coverage decided at setup as a table of row spans: evaluated on whole rows of pixel
/// centres at once (no divisions), and those that cover no pixel centre are dropped before
/// their attributes are set up.
const TABLE_SIDE: i32 = 32;
/// Rows of a span table: taller and narrow primitives (strips seen edge-on) keep a table too.
const TABLE_ROWS: i32 = 64;
/// Table primitives at most this many pixels wide and high are drawn at once when nothing is
/// recorded before them (larger ones are recorded: flushes of them may pay for threads).
const IMMEDIATE_SIDE: i32 = 16;
/// Table primitives of at most this many pixels take the per-span loops (too few pixels per
/// row to pay for starting a vector loop).
const SMALL_PIXELS: i32 = 16;
/// The table's values (edge values at the bounds' corner, 32 column and 64 row steps)
/// fit in i32 when the corner value is below this and each step below it over
/// [`TABLE_ROWS`]: every value in the table is then below 2^30 in magnitude.
const TABLE_VALUE_LIMIT: u64 = 1 << 28;

/// One edge: its value at pixel `(px, py)` is `c - step_x * px + step_y * py`, and the pixel
/// centre is inside when the value is positive. The fill-rule bias is folded into `c`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Edge {
    pub c: i128,
    pub step_x: i64,
    pub step_y: i64,
}

/// How a [`Coverage`] gives its covered pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
enum Kind {
    /// Its first `edge_count` edges, or every pixel of its bounds when there are none (a
    /// point's rectangle).
    #[default]
    Edges,
    /// A small primitive: the row spans of `spans`.
    Table,
    /// A block primitive (see [`block_row_shift`]): `block`.
    Block,
}

/// The coverage of one convex primitive: up to four edges (triangles use three, lines four,
/// points none) and the pixel rectangle, already clipped, outside which nothing is covered.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Coverage {
    /// The first `edge_count` edges; neither is written unless `kind` is [`Kind::Edges`].
    edges: [Edge; 4],
    edge_count: u8,
    /// All row arithmetic fits in i64.
    narrow: bool,
    /// Which fields give the covered pixels: the edges, `spans` or `block`.
    kind: Kind,
    /// A block primitive's covered pixels.
    block: BlockMask,
    /// Row `r` of a table primitive covers `bounds.x0 + starts[r] <= x < bounds.x0 +
    /// ends[r]` (an empty row has `starts[r] == ends[r]`).
    spans: SpanTable,
    /// Covered pixels lie in `x0 <= x < x1`, `y0 <= y < y1`.
    pub bounds: PixelRect,
}

impl Coverage {
    /// A convex polygon of snapped vertices (3 or 4), wound so that its integer signed area is
    /// positive (counter-clockwise as seen on the y-down buffer), clipped to `clip`. `None`
    /// when nothing can be covered inside `clip`.
    pub fn polygon(xs: &[i64], ys: &[i64], clip: PixelRect) -> Option<Coverage> {
        debug_assert!(ys.len() == xs.len());
        match xs.len() {
            3 => Coverage::convex([xs[0], xs[1], xs[2]], [ys[0], ys[1], ys[2]], clip),
            4 => Coverage::convex(
                [xs[0], xs[1], xs[2], xs[3]],
                [ys[0], ys[1], ys[2], ys[3]],
                clip,
            ),
            _ => None,
        }
    }

    /// [`Coverage::polygon`] for `N` (3 or 4) vertices, straight-line code per count.
    pub fn convex<const N: usize>(xs: [i64; N], ys: [i64; N], clip: PixelRect) -> Option<Coverage> {
        let mut coverage = Coverage::default();
        coverage.set_convex(xs, ys, clip).then_some(coverage)
    }

    /// [`Coverage::convex`] written into `self` (set-up primitives live in the tile queue's
    /// slots); false, with `self` unspecified, when nothing can be covered.
    #[inline]
    pub fn set_convex<const N: usize>(
        &mut self,
        xs: [i64; N],
        ys: [i64; N],
        clip: PixelRect,
    ) -> bool {
        let coord_ok = |v: i64| v.abs() < NARROW_COORD_LIMIT;
        let narrow_coords = xs.into_iter().all(coord_ok) && ys.into_iter().all(coord_ok);
        let edges: [Edge; N] = core::array::from_fn(|i| {
            let j = if i + 1 == N { 0 } else { i + 1 };
            if narrow_coords {
                narrow_edge(xs[i], ys[i], xs[j], ys[j])
            } else {
                wide_edge(xs[i], ys[i], xs[j], ys[j])
            }
        });
        // Pixel centres sit at whole multiples of SUBPIXEL_ONE. A centre outside the
        // vertices' range lies strictly outside the polygon, so some edge is negative there
        // (at most -1, which the fill-rule bias cannot lift above 0): the bounds hold exactly
        // the centres inside the range.
        let (mut min_x, mut max_x, mut min_y, mut max_y) = (xs[0], xs[0], ys[0], ys[0]);
        for i in 1..N {
            min_x = min_x.min(xs[i]);
            max_x = max_x.max(xs[i]);
            min_y = min_y.min(ys[i]);
            max_y = max_y.max(ys[i]);
        }
        let ceil_px = |v: i64| -((-v).div_euclid(SUBPIXEL_ONE));
        let floor_px = |v: i64| v.div_euclid(SUBPIXEL_ONE);
        let Some(bounds) = intersect(
            PixelRect {
                x0: clamp_i32(ceil_px(min_x)),
                y0: clamp_i32(ceil_px(min_y)),
                x1: clamp_i32(floor_px(max_x) + 1),
                y1: clamp_i32(floor_px(max_y) + 1),
            },
            clip,
        ) else {
            return false;
        };
        self.finish(&edges, bounds, narrow_coords)
    }

    /// The end of setting up the coverage of `edges` within `bounds` (not empty): whether
    /// the rows fit in i64, and a small primitive's span table; false when the table shows
    /// nothing covered.
    #[inline(always)]
    fn finish<const N: usize>(
        &mut self,
        edges: &[Edge; N],
        bounds: PixelRect,
        narrow_coords: bool,
    ) -> bool {
        let pixel_ok = |v: i32| v.abs() < NARROW_PIXEL_LIMIT;
        let narrow = narrow_coords
            && pixel_ok(bounds.x0)
            && pixel_ok(bounds.x1)
            && pixel_ok(bounds.y0)
            && pixel_ok(bounds.y1);
        let (width, height) = (bounds.x1 - bounds.x0, bounds.y1 - bounds.y0);
        self.bounds = bounds;
        self.narrow = narrow;
        if narrow
            && width <= TABLE_SIDE
            && height <= TABLE_ROWS
            && let Some(table) = TableEdges::new(edges, bounds)
        {
            self.kind = Kind::Table;
            return table.spans(width as usize, height as usize, &mut self.spans);
        }
        self.kind = Kind::Edges;
        self.edges[..N].copy_from_slice(edges);
        self.edge_count = N as u8;
        true
    }

    /// [`Coverage::set_convex`] for a triangle whose snapped coordinates are all below
    /// [`NARROW_COORD_LIMIT`] in magnitude (the common case, checked by the caller): the same
    /// coverage, with the bounds tested before any edge is set up.
    #[inline]
    pub fn set_narrow_triangle(&mut self, xs: [i64; 3], ys: [i64; 3], clip: PixelRect) -> bool {
        debug_assert!(xs.iter().chain(&ys).all(|v| v.abs() < NARROW_COORD_LIMIT));
        let min_x = xs[0].min(xs[1]).min(xs[2]);
        let max_x = xs[0].max(xs[1]).max(xs[2]);
        let min_y = ys[0].min(ys[1]).min(ys[2]);
        let max_y = ys[0].max(ys[1]).max(ys[2]);
        // The coordinates are below 2^28, so the pixel bounds fit in i32 (see set_convex for
        // why they are exact).
        let shift = SUBPIXEL_BITS;
        let bounds = PixelRect {
            x0: (((min_x + SUBPIXEL_ONE - 1) >> shift) as i32).max(clip.x0),
            y0: (((min_y + SUBPIXEL_ONE - 1) >> shift) as i32).max(clip.y0),
            x1: (((max_x >> shift) + 1) as i32).min(clip.x1),
            y1: (((max_y >> shift) + 1) as i32).min(clip.y1),
        };
        if bounds.x0 >= bounds.x1 || bounds.y0 >= bounds.y1 {
            return false;
        }
        let (width, height) = (bounds.x1 - bounds.x0, bounds.y1 - bounds.y0);
        if width <= TINY_SIDE && height <= TINY_SIDE {
            self.bounds = bounds;
            self.narrow = true;
            self.kind = Kind::Table;
            return tiny_triangle_spans(xs, ys, bounds, &mut self.spans);
        }
        if width <= TABLE_SIDE
            && height <= TABLE_ROWS
            && let Some(table) = TableEdges::triangle(xs, ys, bounds)
        {
            self.bounds = bounds;
            self.narrow = true;
            #[cfg(target_arch = "x86_64")]
            if let Some(row_shift) = block_row_shift(width, height)
                && crate::simd::avx512()
            {
                self.kind = Kind::Block;
                // SAFETY: AVX-512F and AVX-512VL are present (checked just above).
                return unsafe { table.block_mask(width, height, row_shift, &mut self.block) };
            }
            self.kind = Kind::Table;
            return table.spans(width as usize, height as usize, &mut self.spans);
        }
        let edges: [Edge; 3] = core::array::from_fn(|i| {
            let j = if i == 2 { 0 } else { i + 1 };
            narrow_edge(xs[i], ys[i], xs[j], ys[j])
        });
        self.finish(&edges, bounds, true)
    }

    /// A small primitive (few pixels, given by its span table or a point's rectangle).
    #[inline]
    pub fn is_small(&self) -> bool {
        let (width, height) = (
            self.bounds.x1 - self.bounds.x0,
            self.bounds.y1 - self.bounds.y0,
        );
        self.spans_known() && width * height <= SMALL_PIXELS
    }

    /// The covered spans come without edge arithmetic: a span table, or a rectangle (points).
    #[inline]
    fn spans_known(&self) -> bool {
        self.kind != Kind::Edges || self.edge_count == 0
    }

    /// A primitive small enough to be drawn at once rather than recorded: a span table or a
    /// point's rectangle within [`IMMEDIATE_SIDE`] pixels each way.
    #[inline]
    pub fn is_immediate(&self) -> bool {
        let (width, height) = (
            self.bounds.x1 - self.bounds.x0,
            self.bounds.y1 - self.bounds.y0,
        );
        self.spans_known() && width <= IMMEDIATE_SIDE && height <= IMMEDIATE_SIDE
    }

    /// The covered columns of row `py` (inside the bounds) of a table coverage, as a
    /// half-open span within `x0 <= x < x1`.
    #[inline]
    fn table_span(&self, py: i32, x0: i32, x1: i32) -> (i32, i32) {
        let row = (py - self.bounds.y0) as usize & (TABLE_ROWS as usize - 1);
        let start = self.bounds.x0 + i32::from(self.spans.starts[row]);
        let end = self.bounds.x0 + i32::from(self.spans.ends[row]);
        (start.max(x0), end.min(x1))
    }

    /// [`Coverage::table_span`] of a block coverage.
    #[inline]
    fn block_span(&self, py: i32, x0: i32, x1: i32) -> (i32, i32) {
        let bits = self.block.row((py - self.bounds.y0) as u32);
        // An empty row gives 32..0.
        let (start, end) = (
            bits.trailing_zeros() as i32,
            (32 - bits.leading_zeros()) as i32,
        );
        (
            (self.bounds.x0 + start).max(x0),
            (self.bounds.x0 + end).min(x1),
        )
    }

    /// [`Coverage::table_span`] or [`Coverage::block_span`], whichever the kind is (not
    /// [`Kind::Edges`]).
    #[inline]
    fn known_span(&self, py: i32, x0: i32, x1: i32) -> (i32, i32) {
        if self.kind == Kind::Table {
            self.table_span(py, x0, x1)
        } else {
            self.block_span(py, x0, x1)
        }
    }

    /// A block primitive's covered pixels, or `None` for other coverages.
    #[inline]
    pub fn block_mask(&self) -> Option<&BlockMask> {
        (self.kind == Kind::Block).then_some(&self.block)
    }

    /// Whether any pixel of `rect` may be covered: false only when the rectangle lies in
    /// the bounds' complement or wholly outside one edge (each edge tested at the corner
    /// where its value is largest). Used to leave tiles out of a primitive's bins.
    pub fn may_cover(&self, rect: PixelRect) -> bool {
        let Some(area) = intersect(rect, self.bounds) else {
            return false;
        };
        if self.kind != Kind::Edges {
            return (area.y0..area.y1).any(|y| {
                let (x0, x1) = self.known_span(y, area.x0, area.x1);
                x0 < x1
            });
        }
        if !self.narrow {
            return true;
        }
        self.edges[..usize::from(self.edge_count)]
            .iter()
            .all(|edge| {
                // value(px, py) = c - step_x * px + step_y * py
                let px = if edge.step_x > 0 {
                    area.x0
                } else {
                    area.x1 - 1
                };
                let py = if edge.step_y > 0 {
                    area.y1 - 1
                } else {
                    area.y0
                };
                edge.c as i64 - edge.step_x * i64::from(px) + edge.step_y * i64::from(py) > 0
            })
    }

    /// Every pixel of `rect` (clipped to `clip`), points' coverage, written into `self` (only
    /// the fields a rectangle reads); false when nothing is covered.
    #[inline]
    pub fn set_rect(&mut self, rect: PixelRect, clip: PixelRect) -> bool {
        let Some(bounds) = intersect(rect, clip) else {
            return false;
        };
        self.bounds = bounds;
        self.narrow = true;
        self.kind = Kind::Edges;
        self.edge_count = 0;
        true
    }

    /// The covered pixels of row `py` within `x0 <= x < x1`, as a half-open span (empty when
    /// start >= end).
    #[inline]
    pub fn row_span(&self, py: i32, x0: i32, x1: i32) -> (i32, i32) {
        let mut start = i64::from(x0.max(self.bounds.x0));
        let mut end = i64::from(x1.min(self.bounds.x1));
        if py < self.bounds.y0 || py >= self.bounds.y1 || start >= end {
            return (0, 0);
        }
        if self.kind != Kind::Edges {
            return self.known_span(py, start as i32, end as i32);
        }
        for edge in &self.edges[..usize::from(self.edge_count)] {
            let limits = if self.narrow {
                narrow_limits(edge, py)
            } else {
                wide_limits(edge, py)
            };
            match limits {
                Some((lo, hi)) => {
                    start = start.max(lo);
                    end = end.min(hi);
                }
                None => return (0, 0),
            }
            if start >= end {
                return (0, 0);
            }
        }
        (start as i32, end as i32)
    }
}

/// The sloped edges on one side of a polygon stepped row by row (struct of arrays so that a
/// fixed count stays in registers): each edge's floor division of [`narrow_limits`] is kept
/// as a quotient and remainder that a row advances by additions only.
#[derive(Clone, Copy)]
struct SideWalks<const N: usize> {
    /// `numerator = quotient * divisor + remainder`, `0 <= remainder < divisor`.
    quotient: [i64; N],
    remainder: [i64; N],
    divisor: [i64; N],
    /// The numerator's change per row, split the same way (the quotient's plus one: a row
    /// without a carry takes the one back).
    step_quotient_plus_one: [i64; N],
    step_remainder: [i64; N],
}

impl<const N: usize> SideWalks<N> {
    /// Walks that never narrow a span: every edge's limit is `limit` on every row.
    fn constant(limit: i64) -> SideWalks<N> {
        SideWalks {
            quotient: [limit - 1; N],
            remainder: [0; N],
            divisor: [1; N],
            step_quotient_plus_one: [1; N],
            step_remainder: [0; N],
        }
    }

    /// Edge `i` walks `edge` (not horizontal) from row `py`.
    #[inline(always)]
    fn set(&mut self, i: usize, edge: &Edge, py: i32) {
        let row_value = edge.c as i64 + edge.step_y * i64::from(py);
        // value(px) = row_value - step_x * px > 0, as in `narrow_limits`.
        let (numerator, per_row, divisor) = if edge.step_x > 0 {
            (row_value - 1, edge.step_y, edge.step_x)
        } else {
            (-row_value, -edge.step_y, -edge.step_x)
        };
        self.quotient[i] = numerator.div_euclid(divisor);
        self.remainder[i] = numerator.rem_euclid(divisor);
        self.divisor[i] = divisor;
        self.step_quotient_plus_one[i] = per_row.div_euclid(divisor) + 1;
        self.step_remainder[i] = per_row.rem_euclid(divisor);
    }

    /// Each edge's limit on the current row: the first column left of which it is outside
    /// (a left edge), or the column from which it is (a right edge).
    #[inline(always)]
    fn limit(&self, i: usize) -> i64 {
        self.quotient[i] + 1
    }

    /// On to the next row. Branch-free: whether a row carries is not predictable.
    #[inline(always)]
    fn step(&mut self) {
        for i in 0..N {
            // remainder + step_remainder < 2 * divisor: at most one carry.
            let over = self.remainder[i] + self.step_remainder[i] - self.divisor[i];
            let no_carry = over >> 63;
            self.remainder[i] = over + (self.divisor[i] & no_carry);
            self.quotient[i] += self.step_quotient_plus_one[i] + no_carry;
        }
    }
}

/// The sloped edges of a polygon stepped row by row, split by the side of the span each
/// sets: `L` edges that start it (`step_x < 0`), `R` that end it. Split at set-up, the row
/// loop takes a maximum and a minimum without choosing per edge.
#[derive(Clone, Copy)]
struct EdgeWalks<const L: usize, const R: usize> {
    left: SideWalks<L>,
    right: SideWalks<R>,
}

impl<const L: usize, const R: usize> EdgeWalks<L, R> {
    /// The walks of `left` and `right` (at most `L` and `R` of them) from row `py`. Missing
    /// ones never narrow a span (the span's own bounds are limits as well).
    #[inline(always)]
    fn new(left: &[Edge], right: &[Edge], py: i32) -> EdgeWalks<L, R> {
        let mut walks = EdgeWalks {
            left: SideWalks::constant(i64::MIN / 2),
            right: SideWalks::constant(i64::MAX / 2),
        };
        for (i, edge) in left.iter().enumerate().take(L) {
            walks.left.set(i, edge, py);
        }
        for (i, edge) in right.iter().enumerate().take(R) {
            walks.right.set(i, edge, py);
        }
        walks
    }

    #[inline(always)]
    fn run(mut self, y0: i32, y1: i32, x0: i64, x1: i64, visit: &mut impl FnMut(i32, i32, i32)) {
        for y in y0..y1 {
            let (mut start, mut end) = (x0, x1);
            for i in 0..L {
                start = start.max(self.left.limit(i));
            }
            for i in 0..R {
                end = end.min(self.right.limit(i));
            }
            self.left.step();
            self.right.step();
            if start < end {
                visit(y, start as i32, end as i32);
            }
        }
    }
}

/// The rows `y0..y1` narrowed to where a horizontal edge (`step_x == 0`) is positive:
/// value(py) = c + step_y * py > 0 (narrow coverage only).
fn horizontal_rows(edge: &Edge, y0: i32, y1: i32) -> (i32, i32) {
    let c = edge.c as i64;
    let (lo, hi) = match edge.step_y {
        0 if c > 0 => return (y0, y1),
        0 => return (y0, y0),
        s if s > 0 => ((-c).div_euclid(s) + 1, i64::MAX),
        s => (i64::MIN, (c - 1).div_euclid(-s) + 1),
    };
    let y0 = i64::from(y0).max(lo);
    let y1 = i64::from(y1).min(hi).max(y0);
    (y0 as i32, y1 as i32)
}

impl Coverage {
    /// Call `visit(y, x0, x1)` for the covered span of every row of `rect` that has one, top
    /// to bottom: the spans of [`Coverage::row_span`], stepped from row to row instead of
    /// divided out per row. Inlined so that the walk stays in registers inside each span
    /// loop.
    #[inline(always)]
    pub fn for_each_span(&self, rect: PixelRect, mut visit: impl FnMut(i32, i32, i32)) {
        let Some(area) = intersect(rect, self.bounds) else {
            return;
        };
        // (One loop per kind: a choice per row cost more.)
        if self.kind == Kind::Table {
            return each_row(area, visit, |y, x0, x1| self.table_span(y, x0, x1));
        }
        if self.kind == Kind::Block {
            return each_row(area, visit, |y, x0, x1| self.block_span(y, x0, x1));
        }
        if self.edge_count == 0 {
            // A rectangle (a point) covers every pixel of its bounds.
            for y in area.y0..area.y1 {
                visit(y, area.x0, area.x1);
            }
            return;
        }
        // A few rows are cheaper divided out directly than stepped (the walk costs two
        // divisions per edge to start).
        if !self.narrow || area.y1 - area.y0 < WALK_MIN_ROWS {
            for y in area.y0..area.y1 {
                let (x0, x1) = self.row_span(y, area.x0, area.x1);
                if x0 < x1 {
                    visit(y, x0, x1);
                }
            }
            return;
        }
        let (mut y0, mut y1) = (area.y0, area.y1);
        let (mut left, mut right) = ([Edge::default(); 4], [Edge::default(); 4]);
        let (mut lefts, mut rights) = (0, 0);
        for edge in &self.edges[..usize::from(self.edge_count)] {
            if edge.step_x == 0 {
                (y0, y1) = horizontal_rows(edge, y0, y1);
            } else if edge.step_x < 0 {
                left[lefts] = *edge;
                lefts += 1;
            } else {
                right[rights] = *edge;
                rights += 1;
            }
        }
        if y0 >= y1 {
            return;
        }
        let (x0, x1) = (i64::from(area.x0), i64::from(area.x1));
        let (left, right) = (&left[..lefts], &right[..rights]);
        // The splits of triangles, lines and quads get their own loops; any other runs with
        // walks that never narrow filling the missing places.
        match (lefts, rights) {
            (1, 1) => EdgeWalks::<1, 1>::new(left, right, y0).run(y0, y1, x0, x1, &mut visit),
            (1, 2) => EdgeWalks::<1, 2>::new(left, right, y0).run(y0, y1, x0, x1, &mut visit),
            (2, 1) => EdgeWalks::<2, 1>::new(left, right, y0).run(y0, y1, x0, x1, &mut visit),
            (2, 2) => EdgeWalks::<2, 2>::new(left, right, y0).run(y0, y1, x0, x1, &mut visit),
            _ => EdgeWalks::<4, 4>::new(left, right, y0).run(y0, y1, x0, x1, &mut visit),
        }
    }
}

/// Rows per [`SpanBatch`] (half a tile: big enough to amortise starting the walk, small
/// enough to be cheap to initialise per primitive).
pub const SPAN_BATCH: usize = 32;

/// The covered spans of up to [`SPAN_BATCH`] rows, `(y, x0, x1)`, for span loops that are
/// better off not taking a closure (vector loops compiled for other target features).
/// Its entries are left uninitialised until written: zeroing 384 bytes per primitive was a
/// measurable part of the vector span loop on small primitives.
pub struct SpanBatch {
    spans: [core::mem::MaybeUninit<(i32, i32, i32)>; SPAN_BATCH],
    len: usize,
}

impl Default for SpanBatch {
    fn default() -> SpanBatch {
        SpanBatch {
            spans: [const { core::mem::MaybeUninit::uninit() }; SPAN_BATCH],
            len: 0,
        }
    }
}

impl SpanBatch {
    pub fn spans(&self) -> &[(i32, i32, i32)] {
        let written = &self.spans[..self.len];
        // SAFETY: the first `len` entries are written ([`Coverage::collect_spans`] writes an
        // entry before counting it), and `MaybeUninit<T>` has the layout of `T`.
        unsafe { core::slice::from_raw_parts(written.as_ptr().cast(), written.len()) }
    }
}

impl Coverage {
    /// The spans of [`Coverage::for_each_span`] for `rect`, which must have at most
    /// [`SPAN_BATCH`] rows (rows beyond are left out).
    pub fn collect_spans(&self, rect: PixelRect, out: &mut SpanBatch) {
        let rect = PixelRect {
            y1: rect.y1.min(rect.y0.saturating_add(SPAN_BATCH as i32)),
            ..rect
        };
        // The count in a local: kept in `out`, each span would store and reload it.
        let mut len = 0;
        let spans = &mut out.spans;
        self.for_each_span(rect, |y, x0, x1| {
            spans[len] = core::mem::MaybeUninit::new((y, x0, x1));
            len += 1;
        });
        out.len = len;
    }
}

/// `visit(y, x0, x1)` for each row of `area` whose span by `span(y, area.x0, area.x1)` is not
/// empty, top to bottom.
#[inline(always)]
fn each_row(
    area: PixelRect,
    mut visit: impl FnMut(i32, i32, i32),
    span: impl Fn(i32, i32, i32) -> (i32, i32),
) {
    for y in area.y0..area.y1 {
        let (x0, x1) = span(y, area.x0, area.x1);
        if x0 < x1 {
            visit(y, x0, x1);
        }
    }
}

/// The range `lo <= px < hi` where the edge is positive on row `py`, in i64 (operands are
/// bounded by the narrow limits, so nothing overflows). `None` when the row is all outside.
#[inline]
fn narrow_limits(edge: &Edge, py: i32) -> Option<(i64, i64)> {
    let row_value = edge.c as i64 + edge.step_y * i64::from(py);
    // value(px) = row_value - step_x * px > 0
    match edge.step_x {
        0 => (row_value > 0).then_some((i64::MIN, i64::MAX)),
        s if s > 0 => Some((i64::MIN, (row_value - 1).div_euclid(s) + 1)),
        s => Some(((-row_value).div_euclid(-s) + 1, i64::MAX)),
    }
}

/// [`narrow_limits`] in i128 for primitives with enormous coordinates.
#[cold]
fn wide_limits(edge: &Edge, py: i32) -> Option<(i64, i64)> {
    let row_value = edge.c + i128::from(edge.step_y) * i128::from(py);
    let step = i128::from(edge.step_x);
    let clamp = |v: i128| v.clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64;
    match step {
        0 => (row_value > 0).then_some((i64::MIN, i64::MAX)),
        s if s > 0 => Some((i64::MIN, clamp((row_value - 1).div_euclid(s) + 1))),
        s => Some((clamp((-row_value).div_euclid(-s) + 1), i64::MAX)),
    }
}

/// A small primitive's edges relative to the corner `(x0, y0)` of its bounds, in i32: edge
/// `i`'s value at pixel `(x0 + column, y0 + row)` is `corner[i] - step_x[i] * column +
/// step_y[i] * row`, the value of [`Edge`] exactly.
struct TableEdges<const N: usize> {
    corner: [i32; N],
    step_x: [i32; N],
    step_y: [i32; N],
}

impl TableEdges<3> {
    /// The edges of the narrow triangle `xs`/`ys` straight from its coordinates relative to
    /// the corner of `bounds` (at most [`TABLE_SIDE`] x [`TABLE_ROWS`]): [`narrow_edge`]'s
    /// values there without the absolute constant; `None` when some value of the table
    /// would not fit in i32.
    #[inline(always)]
    fn triangle(xs: [i64; 3], ys: [i64; 3], bounds: PixelRect) -> Option<TableEdges<3>> {
        let (ox, oy) = (
            i64::from(bounds.x0) * SUBPIXEL_ONE,
            i64::from(bounds.y0) * SUBPIXEL_ONE,
        );
        let mut magnitude = 0;
        let mut table = TableEdges {
            corner: [0; 3],
            step_x: [0; 3],
            step_y: [0; 3],
        };
        for i in 0..3 {
            let (corner, dcdx, dcdy) = corner_edge(xs, ys, i, ox, oy);
            let step = (dcdx.unsigned_abs() | dcdy.unsigned_abs()) * SUBPIXEL_ONE as u64;
            magnitude |= corner.unsigned_abs() | (step * TABLE_ROWS as u64);
            table.corner[i] = corner as i32;
            table.step_x[i] = (dcdx * SUBPIXEL_ONE) as i32;
            table.step_y[i] = (dcdy * SUBPIXEL_ONE) as i32;
        }
        (magnitude < TABLE_VALUE_LIMIT).then_some(table)
    }

    /// The covered centres of the `width` x `height` pixels from the corner (bounds that
    /// [`block_row_shift`] gives `row_shift` for) as a block mask of rows of `1 << row_shift`
    /// pixels, into `out`; false when none is covered. Bounds within 4x4 take a one-step
    /// function of their own (the loop's set-up cost more than the block loop saved).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn block_mask(&self, width: i32, height: i32, row_shift: u32, out: &mut BlockMask) -> bool {
        match row_shift {
            2 if height <= 4 => self.block_step_avx512(width, height, out),
            2 => self.block_masks_avx512::<2>(width, height, out),
            3 => self.block_masks_avx512::<3>(width, height, out),
            _ => self.block_masks_avx512::<4>(width, height, out),
        }
    }

    /// [`TableEdges::block_mask`] of rows of `1 << ROW_SHIFT` pixels: [`TableEdges::spans`]'s
    /// test, sixteen centres a step, written as two 256-bit halves of integer operations (the
    /// compiler may join them into 512-bit ones; it is 512-bit floating-point code that slows
    /// a frame, see [`crate::simd::wide_float_vectors`]).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn block_masks_avx512<const ROW_SHIFT: u32>(
        &self,
        width: i32,
        height: i32,
        out: &mut BlockMask,
    ) -> bool {
        use core::arch::x86_64::*;
        let step_rows = BLOCK_LANES >> ROW_SHIFT;
        let zero = _mm256_setzero_si256();
        // One load per value (see `spans_avx2`).
        // SAFETY: the pointers come from references to the fields.
        let scalar = |value: &i32| unsafe { core::ptr::read_volatile(value) };
        // Per edge, its values at the lanes of the two halves of the first step, and the
        // change from one step to the next.
        let mut values = [[zero; 2]; 3];
        let mut advance = [zero; 3];
        for i in 0..3 {
            // No overflow: see TABLE_VALUE_LIMIT (at most 64 rows and 16 columns).
            let step_y = scalar(&self.step_y[i]);
            let (corner, step_x) = (scalar(&self.corner[i]), scalar(&self.step_x[i]));
            for (half, value) in values[i].iter_mut().enumerate() {
                let lane = _mm256_add_epi32(
                    _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
                    _mm256_set1_epi32(8 * half as i32),
                );
                let column = _mm256_and_si256(lane, _mm256_set1_epi32((1 << ROW_SHIFT) - 1));
                let row = _mm256_srlv_epi32(lane, _mm256_set1_epi32(ROW_SHIFT as i32));
                *value = _mm256_add_epi32(
                    _mm256_set1_epi32(corner),
                    _mm256_sub_epi32(
                        _mm256_mullo_epi32(_mm256_set1_epi32(step_y), row),
                        _mm256_mullo_epi32(_mm256_set1_epi32(step_x), column),
                    ),
                );
            }
            advance[i] = _mm256_set1_epi32(step_y * step_rows);
        }
        let columns = block_columns(width, ROW_SHIFT);
        let count = (height + step_rows - 1) >> (4 - ROW_SHIFT);
        let mut any = 0;
        for step in 0..count {
            let (mut low, mut high): (__mmask8, __mmask8) = (0xff, 0xff);
            for (value, advance) in values.iter_mut().zip(&advance) {
                low &= _mm256_cmpgt_epi32_mask(value[0], zero);
                high &= _mm256_cmpgt_epi32_mask(value[1], zero);
                value[0] = _mm256_add_epi32(value[0], *advance);
                value[1] = _mm256_add_epi32(value[1], *advance);
            }
            let mut inside = u16::from(low) | u16::from(high) << 8;
            let rows_left = height - step * step_rows;
            if rows_left < step_rows {
                inside &= ((1u32 << (rows_left << ROW_SHIFT)) - 1) as u16;
            }
            inside &= columns;
            out.steps[step as usize & (BLOCK_STEPS - 1)] = inside;
            any |= inside;
        }
        out.count = count as u8;
        out.row_shift = ROW_SHIFT as u8;
        any != 0
    }

    /// [`TableEdges::block_mask`] of at most four rows of four pixels: one step.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,avx512f,avx512vl")]
    #[inline]
    fn block_step_avx512(&self, width: i32, height: i32, out: &mut BlockMask) -> bool {
        use core::arch::x86_64::*;
        let column = _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3);
        let row = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);
        let two_rows = _mm256_set1_epi32(2);
        let zero = _mm256_setzero_si256();
        let (mut low, mut high): (__mmask8, __mmask8) = (0xff, 0xff);
        // SAFETY: the pointers come from references to the fields.
        let scalar = |value: &i32| unsafe { core::ptr::read_volatile(value) };
        for i in 0..3 {
            let step_y = _mm256_set1_epi32(scalar(&self.step_y[i]));
            let value = _mm256_add_epi32(
                _mm256_set1_epi32(scalar(&self.corner[i])),
                _mm256_sub_epi32(
                    _mm256_mullo_epi32(step_y, row),
                    _mm256_mullo_epi32(_mm256_set1_epi32(scalar(&self.step_x[i])), column),
                ),
            );
            low &= _mm256_cmpgt_epi32_mask(value, zero);
            let next = _mm256_add_epi32(value, _mm256_mullo_epi32(step_y, two_rows));
            high &= _mm256_cmpgt_epi32_mask(next, zero);
        }
        let inside = (u16::from(low) | u16::from(high) << 8)
            & block_columns(width, 2)
            & (u16::MAX >> (16 - 4 * height));
        out.steps[0] = inside;
        out.count = 1;
        out.row_shift = 2;
        inside != 0
    }

    /// [`TableEdges::block_mask`] one centre at a time (the definition, for tests).
    #[cfg(test)]
    fn block_masks_scalar(&self, width: i32, height: i32, row_shift: u32) -> BlockMask {
        let mut out = BlockMask {
            row_shift: row_shift as u8,
            ..BlockMask::default()
        };
        let (row_bits, step_rows) = (1 << row_shift, BLOCK_LANES >> row_shift);
        for row in 0..height {
            for column in 0..width {
                let inside = (0..3)
                    .all(|i| self.corner[i] + self.step_y[i] * row - self.step_x[i] * column > 0);
                let (step, within) = (row / step_rows, row % step_rows);
                out.steps[step as usize] |= u16::from(inside) << (row_bits * within + column);
            }
        }
        out.count = ((height + step_rows - 1) / step_rows) as u8;
        out
    }
}

impl<const N: usize> TableEdges<N> {
    /// The narrow `edges` at the corner of `bounds` (at most [`TABLE_SIDE`] pixels wide and
    /// [`TABLE_ROWS`] high); `None` when some value of the table would not fit in i32.
    #[inline(always)]
    fn new(edges: &[Edge; N], bounds: PixelRect) -> Option<TableEdges<N>> {
        let (x0, y0) = (i64::from(bounds.x0), i64::from(bounds.y0));
        let corner: [i64; N] = core::array::from_fn(|i| {
            edges[i].c as i64 - edges[i].step_x * x0 + edges[i].step_y * y0
        });
        let mut magnitude = 0;
        for i in 0..N {
            let step = edges[i].step_x.unsigned_abs() | edges[i].step_y.unsigned_abs();
            magnitude |= corner[i].unsigned_abs() | (step * TABLE_ROWS as u64);
        }
        (magnitude < TABLE_VALUE_LIMIT).then(|| TableEdges {
            corner: core::array::from_fn(|i| corner[i] as i32),
            step_x: core::array::from_fn(|i| edges[i].step_x as i32),
            step_y: core::array::from_fn(|i| edges[i].step_y as i32),
        })
    }

    /// The covered columns of the first `height` rows (at most [`TABLE_ROWS`]), at most
    /// `width` wide (at most [`TABLE_SIDE`]), into `table`; false when no pixel is covered.
    #[inline(always)]
    fn spans(&self, width: usize, height: usize, table: &mut SpanTable) -> bool {
        // Eight pixel centres a step where the host has AVX2, one at a time elsewhere (and
        // under FIXEDGL_SIMD=0): the same bits.
        #[cfg(target_arch = "x86_64")]
        if crate::simd::avx2() {
            // SAFETY: AVX2 is present (checked just above).
            return unsafe {
                match width.div_ceil(8) {
                    1 => self.spans_avx2::<1>(width, height, table),
                    2 => self.spans_avx2::<2>(width, height, table),
                    3 => self.spans_avx2::<3>(width, height, table),
                    _ => self.spans_avx2::<4>(width, height, table),
                }
            };
        }
        self.spans_scalar(width, height, table)
    }

    /// [`TableEdges::spans`] one pixel at a time (the definition).
    fn spans_scalar(&self, width: usize, height: usize, table: &mut SpanTable) -> bool {
        let mut any = 0;
        let mut row_values = self.corner;
        for row in 0..height {
            let mut bits = 0;
            for column in 0..width {
                // No overflow: see TABLE_VALUE_LIMIT.
                let inside = (0..N).all(|i| row_values[i] - self.step_x[i] * column as i32 > 0);
                bits |= u32::from(inside) << column;
            }
            any |= bits;
            table.set_row(row, bits);
            for (value, step) in row_values.iter_mut().zip(self.step_y) {
                *value += step;
            }
        }
        any != 0
    }

    /// [`TableEdges::spans`] eight pixels at a time with AVX2, `CHUNKS` eights a row.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    #[inline]
    fn spans_avx2<const CHUNKS: usize>(
        &self,
        width: usize,
        height: usize,
        table: &mut SpanTable,
    ) -> bool {
        use core::arch::x86_64::*;
        // A pixel is inside edge i when its row's value at column 0 exceeds step_x * column
        // (no overflow: see TABLE_VALUE_LIMIT).
        let mut limits = [[_mm256_setzero_si256(); CHUNKS]; N];
        let mut row_values = [_mm256_setzero_si256(); N];
        let mut row_steps = [_mm256_setzero_si256(); N];
        // The edges were just stored one i32 at a time. Left alone, the compiler loads them
        // eight at a time, and a wide load of narrow stores still in flight cannot take their
        // values and waits for them to be written (measured: a tenth of extreme_normals' time
        // at the first of these loads). One load per value takes each store's value.
        // SAFETY: the pointers come from references to the fields.
        let scalar = |value: &i32| unsafe { core::ptr::read_volatile(value) };
        for i in 0..N {
            let step = scalar(&self.step_x[i]);
            let mut limit = _mm256_mullo_epi32(
                _mm256_set1_epi32(step),
                _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7),
            );
            let eight = _mm256_set1_epi32(8 * step);
            for chunk_limit in &mut limits[i] {
                *chunk_limit = limit;
                limit = _mm256_add_epi32(limit, eight);
            }
            row_values[i] = _mm256_set1_epi32(scalar(&self.corner[i]));
            row_steps[i] = _mm256_set1_epi32(scalar(&self.step_y[i]));
        }
        let columns = u32::MAX >> (32 - width);
        let mut any = 0;
        for row in 0..height {
            let mut bits = 0;
            for chunk in 0..CHUNKS {
                let mut inside = _mm256_set1_epi32(-1);
                for (value, edge_limits) in row_values.iter().zip(&limits) {
                    let edge_inside = _mm256_cmpgt_epi32(*value, edge_limits[chunk]);
                    inside = _mm256_and_si256(inside, edge_inside);
                }
                bits |= (_mm256_movemask_ps(_mm256_castsi256_ps(inside)) as u32) << (8 * chunk);
            }
            bits &= columns;
            any |= bits;
            table.set_row(row, bits);
            for i in 0..N {
                row_values[i] = _mm256_add_epi32(row_values[i], row_steps[i]);
            }
        }
        any != 0
    }
}

/// Edge `i` (from vertex `i` to the next) of the narrow triangle `xs`/`ys` relative to the
/// corner `(ox, oy)` (in 1/256 pixel): its value there with the fill-rule bias (what
/// [`narrow_edge`] gives without the absolute constant), and `dcdx`, `dcdy` (its steps per
/// pixel column and row are these times [`SUBPIXEL_ONE`]).
#[inline(always)]
fn corner_edge(xs: [i64; 3], ys: [i64; 3], i: usize, ox: i64, oy: i64) -> (i64, i64, i64) {
    let j = if i == 2 { 0 } else { i + 1 };
    let dcdx = ys[i] - ys[j];
    let dcdy = xs[i] - xs[j];
    let corner = dcdx * (xs[i] - ox) - dcdy * (ys[i] - oy) + i64::from(is_left_edge(dcdx, dcdy));
    (corner, dcdx, dcdy)
}

/// Pixels a block primitive's mask is worked out and drawn at a time: one AVX-512 vector.
pub const BLOCK_LANES: i32 = 16;

/// Steps of a block mask at most (256 pixels).
pub const BLOCK_STEPS: usize = 16;

/// Triangles whose bounds are larger than [`TINY_SIDE`] but fit [`BLOCK_STEPS`] steps of
/// [`BLOCK_LANES`] pixels in rows of 4, 8 or 16 (at most 4x64, 8x32 or 16x16 pixels) are
/// block primitives where the host has AVX-512: their coverage is a [`BlockMask`], worked out
/// and drawn sixteen pixels (four rows, two or one) at a time. The result is log2 of the
/// pixels of a row (the narrowest row that holds the bounds), `None` for other bounds.
#[inline(always)]
pub fn block_row_shift(width: i32, height: i32) -> Option<u32> {
    if width <= 4 && height <= 64 {
        Some(2)
    } else if width <= 8 && height <= 32 {
        Some(3)
    } else if width <= 16 && height <= 16 {
        Some(4)
    } else {
        None
    }
}

/// The bits of a step of a block mask (rows of `1 << row_shift` pixels) in the first `width`
/// columns of each row.
#[inline(always)]
pub fn block_columns(width: i32, row_shift: u32) -> u16 {
    let columns = ((1u32 << width) - 1) as u16;
    // The first bit of each row of the step (a constant, not a table: the table went
    // through the stack, and the load of one entry waited for the wider store of all four).
    let first_bits = match row_shift {
        2 => 0x1111,
        3 => 0x0101,
        _ => 0x0001,
    };
    columns * first_bits
}

/// A block primitive's covered pixels, sixteen a step from the bounds' corner: bit `column +
/// row_bits * row` of step `k` (`row_bits = 1 << row_shift`) is the pixel `column` to the
/// right of the corner and `k * 16 / row_bits + row` rows from it. Pixels outside the bounds
/// are never set; the steps from `count` on are not read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BlockMask {
    pub steps: [u16; BLOCK_STEPS],
    pub count: u8,
    pub row_shift: u8,
}

impl BlockMask {
    /// The bits of row `row` (from the corner), bit `column` for each column.
    #[inline]
    pub fn row(&self, row: u32) -> u32 {
        let shift = u32::from(self.row_shift);
        let step = (row >> (4 - shift)) as usize & (BLOCK_STEPS - 1);
        let within = row & ((16 >> shift) - 1);
        (u32::from(self.steps[step]) >> (within << shift)) & ((1 << (1 << shift)) - 1)
    }
}

/// Triangles whose bounds hold at most this many pixel centres each way have their span
/// table worked out centre by centre (setting up the eight-wide table costs more than the
/// four centres at most).
const TINY_SIDE: i32 = 2;

/// The span table of a narrow triangle whose `bounds` are at most [`TINY_SIDE`] pixels each
/// way: [`TableEdges::triangle`]'s edge values at each centre, in i64 (the values of
/// [`narrow_edge`] relative to the corner, which fit as its own do); false when no centre is
/// covered.
#[inline(always)]
fn tiny_triangle_spans(
    xs: [i64; 3],
    ys: [i64; 3],
    bounds: PixelRect,
    table: &mut SpanTable,
) -> bool {
    let (ox, oy) = (
        i64::from(bounds.x0) * SUBPIXEL_ONE,
        i64::from(bounds.y0) * SUBPIXEL_ONE,
    );
    // The four centres of a 2x2 block from the corner, whatever the bounds: each edge's
    // value there is the corner's plus its steps (column 1 subtracts step_x, row 1 adds
    // step_y), tested without branches; the centres outside the bounds are masked off after.
    let mut inside = [true; 4];
    for i in 0..3 {
        let (corner, dcdx, dcdy) = corner_edge(xs, ys, i, ox, oy);
        let (step_x, step_y) = (dcdx * SUBPIXEL_ONE, dcdy * SUBPIXEL_ONE);
        let next_row = corner + step_y;
        inside[0] &= corner > 0;
        inside[1] &= corner - step_x > 0;
        inside[2] &= next_row > 0;
        inside[3] &= next_row - step_x > 0;
    }
    let (width, height) = (bounds.x1 - bounds.x0, bounds.y1 - bounds.y0);
    // Columns 0..width of a row; a second row only when the bounds have one.
    let columns = if width == 2 { 0b11 } else { 0b01 };
    let first = (u32::from(inside[0]) | u32::from(inside[1]) << 1) & columns;
    let second = if height == 2 {
        (u32::from(inside[2]) | u32::from(inside[3]) << 1) & columns
    } else {
        0
    };
    table.set_row(0, first);
    table.set_row(1, second);
    (first | second) != 0
}

/// The row spans of a table primitive (see [`Coverage`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct SpanTable {
    starts: [u8; TABLE_ROWS as usize],
    ends: [u8; TABLE_ROWS as usize],
}

impl Default for SpanTable {
    fn default() -> SpanTable {
        SpanTable {
            starts: [0; TABLE_ROWS as usize],
            ends: [0; TABLE_ROWS as usize],
        }
    }
}

impl SpanTable {
    /// Row `row` from the bits of its covered columns (one run: the polygon is convex).
    #[inline(always)]
    fn set_row(&mut self, row: usize, bits: u32) {
        // An empty row gets 0..0.
        let end = 32 - bits.leading_zeros();
        self.starts[row] = bits.trailing_zeros().min(end) as u8;
        self.ends[row] = end as u8;
    }
}

/// One edge from `(x0, y0)` to `(x1, y1)`, coordinates below [`NARROW_COORD_LIMIT`] in
/// magnitude: every product fits in i64, so this is [`wide_edge`]'s arithmetic, exactly.
/// Centres exactly on an edge belong to the primitive for which it is a left edge
/// (dcdx < 0), or, for horizontal edges, a bottom edge in GL terms (the edge runs leftwards
/// in the y-down buffer): OSMesa's bottom_edge_rule.
#[inline(always)]
fn narrow_edge(x0: i64, y0: i64, x1: i64, y1: i64) -> Edge {
    let dcdx = y0 - y1;
    let dcdy = x0 - x1;
    let c = dcdx * x0 - dcdy * y0;
    Edge {
        c: i128::from(c + i64::from(is_left_edge(dcdx, dcdy))),
        step_x: dcdx * SUBPIXEL_ONE,
        step_y: dcdy * SUBPIXEL_ONE,
    }
}

/// The fill rule of narrow edges: centres exactly on an edge with these (`y0 - y1`,
/// `x0 - x1`) belong to the primitive when it is a left edge, or a horizontal bottom one (see
/// [`narrow_edge`]; [`wide_edge`] applies it in i128).
#[inline(always)]
fn is_left_edge(dcdx: i64, dcdy: i64) -> bool {
    dcdx < 0 || (dcdx == 0 && dcdy < 0)
}

/// One edge from `(x0, y0)` to `(x1, y1)` in i128 (coordinates beyond the narrow limit).
#[cold]
fn wide_edge(x0: i64, y0: i64, x1: i64, y1: i64) -> Edge {
    let dcdx = i128::from(y0) - i128::from(y1);
    let dcdy = i128::from(x0) - i128::from(x1);
    let c = dcdx * i128::from(x0) - dcdy * i128::from(y0);
    Edge {
        c: c + i128::from(dcdx < 0 || (dcdx == 0 && dcdy < 0)),
        step_x: (dcdx * i128::from(SUBPIXEL_ONE)) as i64,
        step_y: (dcdy * i128::from(SUBPIXEL_ONE)) as i64,
    }
}

fn clamp_i32(v: i64) -> i32 {
    v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32
}

/// The intersection of two rectangles, `None` when empty.
pub fn intersect(a: PixelRect, b: PixelRect) -> Option<PixelRect> {
    let r = PixelRect {
        x0: a.x0.max(b.x0),
        y0: a.y0.max(b.y0),
        x1: a.x1.min(b.x1),
        y1: a.y1.min(b.y1),
    };
    (r.x0 < r.x1 && r.y0 < r.y1).then_some(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The edges as computed entirely in i128 (the definition the i64 branch must match).
    fn reference_edges(xs: &[i64], ys: &[i64]) -> Vec<Edge> {
        let n = xs.len();
        (0..n)
            .map(|i| {
                let j = (i + 1) % n;
                let dcdx = i128::from(ys[i]) - i128::from(ys[j]);
                let dcdy = i128::from(xs[i]) - i128::from(xs[j]);
                let mut c = dcdx * i128::from(xs[i]) - dcdy * i128::from(ys[i]);
                if dcdx < 0 || (dcdx == 0 && dcdy < 0) {
                    c += 1;
                }
                Edge {
                    c,
                    step_x: (dcdx * i128::from(SUBPIXEL_ONE)) as i64,
                    step_y: (dcdy * i128::from(SUBPIXEL_ONE)) as i64,
                }
            })
            .collect()
    }

    #[test]
    fn narrow_edges_equal_the_i128_edges() {
        let mut state = 77_u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 20) as i64
        };
        let big = PixelRect {
            x0: -(1 << 30),
            y0: -(1 << 30),
            x1: 1 << 30,
            y1: 1 << 30,
        };
        let mut checked = 0;
        for k in 0..20_000 {
            let n = 3 + k % 2;
            let limit = [
                NARROW_COORD_LIMIT - 1,
                1 << 20,
                3000,
                NARROW_COORD_LIMIT * 4,
            ][k % 4];
            let coord = |v: i64| v.rem_euclid(2 * limit + 1) - limit;
            let xs: Vec<i64> = (0..n).map(|_| coord(next())).collect();
            let mut ys: Vec<i64> = (0..n).map(|_| coord(next())).collect();
            if k % 5 == 0 {
                ys[1] = ys[0];
            }
            // Span-table primitives keep no edges (their rows are checked against the
            // reference edges in covered_pixels_are_the_edge_definition).
            match Coverage::polygon(&xs, &ys, big) {
                Some(cov) if cov.kind == Kind::Edges => {
                    assert_eq!(cov.edges[..n], reference_edges(&xs, &ys)[..], "k {k}");
                    checked += 1;
                }
                _ => {}
            }
        }
        assert!(checked > 7_000, "{checked}");
    }

    /// The incremental spans equal the per-row division spans on every row of random
    /// rectangles, for small, large and enormous (128-bit) polygons.
    #[test]
    fn block_mask_is_the_table_test() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut covered = 0;
        for _ in 0..20_000 {
            // Edge values and steps as set-up gives them for the bounds of block primitives,
            // every layout and every height.
            let pick = |v: u64, limit: i32| (v % (2 * limit as u64 + 1)) as i32 - limit;
            let table = TableEdges {
                corner: core::array::from_fn(|_| pick(next(), 1 << 20)),
                step_x: core::array::from_fn(|_| pick(next(), 1 << 18)),
                step_y: core::array::from_fn(|_| pick(next(), 1 << 18)),
            };
            let row_shift = 2 + (next() % 3) as u32;
            let row_bits = 1 << row_shift;
            let (width, height) = (
                1 + (next() % row_bits as u64) as i32,
                1 + (next() % (256 / row_bits) as u64) as i32,
            );
            assert_eq!(
                block_row_shift(width, height).map(|s| s <= row_shift),
                Some(true)
            );
            let expected = table.block_masks_scalar(width, height, row_shift);
            covered += expected.steps.iter().map(|s| s.count_ones()).sum::<u32>();
            #[cfg(target_arch = "x86_64")]
            if crate::simd::avx512() {
                let mut simd = BlockMask::default();
                // SAFETY: AVX-512F and AVX-512VL are present (checked just above).
                let any = unsafe { table.block_mask(width, height, row_shift, &mut simd) };
                assert_eq!(simd, expected);
                assert_eq!(any, expected.steps.iter().any(|&s| s != 0));
            }
            // The span table's test gives the same pixels, row by row.
            let mut spans = SpanTable::default();
            table.spans_scalar(width as usize, height as usize, &mut spans);
            for row in 0..height as usize {
                let bits = expected.row(row as u32);
                let end = 32 - bits.leading_zeros() as u8;
                let start = (bits.trailing_zeros() as u8).min(end);
                assert_eq!((spans.starts[row], spans.ends[row]), (start, end));
            }
        }
        assert!(covered > 20_000, "{covered}");
    }

    #[test]
    fn row_walk_equals_row_division() {
        let mut state = 5_u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 20) as i64
        };
        let clip = PixelRect {
            x0: -300,
            y0: -300,
            x1: 300,
            y1: 300,
        };
        let mut rows = 0;
        for k in 0..4000 {
            let n = 3 + k % 2;
            let limit = [
                40 * SUBPIXEL_ONE,
                3000,
                200 * SUBPIXEL_ONE,
                NARROW_COORD_LIMIT * 8,
            ][k % 4];
            let coord = |v: i64| v.rem_euclid(2 * limit + 1) - limit;
            let mut xs: Vec<i64> = (0..n).map(|_| coord(next())).collect();
            let mut ys: Vec<i64> = (0..n).map(|_| coord(next())).collect();
            if k % 7 == 0 {
                ys[1] = ys[0];
            }
            if k % 11 == 0 {
                // A vertical edge: sloped for the walk, with no change per row.
                xs[2] = xs[1];
            }
            let area = (xs[0] - xs[1]) as i128 * (ys[2] - ys[0]) as i128
                - (xs[2] - xs[0]) as i128 * (ys[0] - ys[1]) as i128;
            if area <= 0 {
                continue;
            }
            let Some(cov) = Coverage::polygon(&xs, &ys, clip) else {
                continue;
            };
            let pick = |v: i64| (v.rem_euclid(700) - 350) as i32;
            let (ax, bx, ay, by) = (pick(next()), pick(next()), pick(next()), pick(next()));
            let rect = PixelRect {
                x0: ax.min(bx),
                x1: ax.max(bx) + 1,
                y0: ay.min(by),
                y1: ay.max(by) + 1,
            };
            let mut walked = Vec::new();
            cov.for_each_span(rect, |y, a, b| walked.push((y, a, b)));
            let divided: Vec<(i32, i32, i32)> = (rect.y0..rect.y1)
                .map(|y| {
                    let (a, b) = cov.row_span(y, rect.x0, rect.x1);
                    (y, a, b)
                })
                .filter(|&(_, a, b)| a < b)
                .collect();
            assert_eq!(walked, divided, "k {k}");
            rows += walked.len();
        }
        assert!(rows > 10_000, "{rows}");
    }

    /// The pixel centres of `clip` where every edge is positive, row by row: the definition
    /// the coverage paths are checked against.
    fn centres_inside(edges: &[Edge], clip: PixelRect) -> Vec<(i32, i32)> {
        let inside = |x: i32, y: i32| {
            edges.iter().all(|e| {
                e.c - i128::from(e.step_x) * i128::from(x) + i128::from(e.step_y) * i128::from(y)
                    > 0
            })
        };
        (clip.y0..clip.y1)
            .flat_map(|y| (clip.x0..clip.x1).map(move |x| (x, y)))
            .filter(|&(x, y)| inside(x, y))
            .collect()
    }

    /// The covered pixels (bounds, bit masks of small primitives and the row walks) are
    /// exactly the pixel centres where every i128 edge is positive, for random small and
    /// medium polygons at random sub-pixel positions, some of them cut by the clip
    /// rectangle; primitives rejected at setup cover no centre.
    #[test]
    fn covered_pixels_are_the_edge_definition() {
        let mut state = 11_u64;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 20) as i64
        };
        let clip = PixelRect {
            x0: -3,
            y0: -2,
            x1: 45,
            y1: 46,
        };
        let (mut masked, mut edged, mut rejected, mut pixels) = (0, 0, 0, 0);
        for k in 0..30_000 {
            let n = 3 + k % 2;
            // Sizes on both sides of the span table's 32 columns and 64 rows, some clipped.
            let size = [
                2 * SUBPIXEL_ONE,
                3 * SUBPIXEL_ONE,
                6 * SUBPIXEL_ONE,
                12 * SUBPIXEL_ONE,
                17 * SUBPIXEL_ONE,
                24 * SUBPIXEL_ONE,
                40 * SUBPIXEL_ONE,
                64 * SUBPIXEL_ONE,
                96 * SUBPIXEL_ONE,
                128 * SUBPIXEL_ONE,
                128 * SUBPIXEL_ONE,
                192 * SUBPIXEL_ONE,
            ][k % 12];
            let (cx, cy) = (
                next().rem_euclid(32 * SUBPIXEL_ONE),
                next().rem_euclid(32 * SUBPIXEL_ONE),
            );
            let xs: Vec<i64> = (0..n)
                .map(|_| cx + next().rem_euclid(size) - size / 2)
                .collect();
            let mut ys: Vec<i64> = (0..n)
                .map(|_| cy + next().rem_euclid(size) - size / 2)
                .collect();
            if k % 9 == 0 {
                ys[1] = ys[0];
            }
            let area = (xs[0] - xs[1]) as i128 * (ys[2] - ys[0]) as i128
                - (xs[2] - xs[0]) as i128 * (ys[0] - ys[1]) as i128;
            if area <= 0 || (n == 4 && !convex(&xs, &ys)) {
                continue;
            }
            let expected = centres_inside(&reference_edges(&xs, &ys), clip);
            let mut covered = Vec::new();
            match Coverage::polygon(&xs, &ys, clip) {
                Some(cov) => {
                    masked += usize::from(cov.kind == Kind::Table);
                    edged += usize::from(cov.kind == Kind::Edges);
                    cov.for_each_span(clip, |y, a, b| covered.extend((a..b).map(|x| (x, y))));
                    let mut by_rows = Vec::new();
                    for y in clip.y0..clip.y1 {
                        let (a, b) = cov.row_span(y, clip.x0, clip.x1);
                        by_rows.extend((a..b).map(|x| (x, y)));
                    }
                    assert_eq!(by_rows, expected, "k {k}: row_span");
                }
                None => rejected += 1,
            }
            assert_eq!(covered, expected, "k {k}: xs {xs:?} ys {ys:?}");
            if n == 3 {
                // The narrow triangle path of triangle setup: the same pixels.
                let mut narrow = Coverage::default();
                let mut by_narrow = Vec::new();
                let (xs, ys) = ([xs[0], xs[1], xs[2]], [ys[0], ys[1], ys[2]]);
                if narrow.set_narrow_triangle(xs, ys, clip) {
                    narrow.for_each_span(clip, |y, a, b| by_narrow.extend((a..b).map(|x| (x, y))));
                }
                assert_eq!(by_narrow, expected, "k {k}: narrow triangle path");
            }
            pixels += expected.len();
        }
        assert!(
            masked > 2_000 && edged > 1_000 && rejected > 1_000 && pixels > 5_000,
            "{masked} {edged} {rejected} {pixels}"
        );
    }

    /// The coverage of the counter-clockwise narrow triangle `xs`/`ys` within `clip`, whether
    /// it covers any centre, and how many: asserted equal to the centres where every i128 edge
    /// is positive. `None` for a triangle of zero or negative area.
    fn narrow_against_definition(
        xs: [i64; 3],
        ys: [i64; 3],
        clip: PixelRect,
        k: usize,
    ) -> Option<(Coverage, bool, usize)> {
        if crate::raster::setup::narrow_area_sign(xs, ys) <= 0 {
            return None;
        }
        let expected = centres_inside(&reference_edges(&xs, &ys), clip);
        let mut coverage = Coverage::default();
        let mut covered = Vec::new();
        let any = coverage.set_narrow_triangle(xs, ys, clip);
        if any {
            coverage.for_each_span(clip, |y, a, b| covered.extend((a..b).map(|x| (x, y))));
        }
        assert_eq!(
            covered, expected,
            "k {k}: xs {xs:?} ys {ys:?} clip {clip:?}"
        );
        Some((coverage, any, expected.len()))
    }

    /// Triangles of at most a few pixels (the centre-by-centre path of bounds up to
    /// [`TINY_SIDE`] and the table path just beyond) cover exactly the centres where every
    /// i128 edge is positive, both windings' fill rule included.
    #[test]
    fn tiny_triangles_cover_the_edge_definition() {
        let mut state = 23_u64;
        let mut next = move |range: i64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 20) as i64).rem_euclid(range)
        };
        let clip = PixelRect {
            x0: 0,
            y0: 0,
            x1: 16,
            y1: 16,
        };
        let (mut tiny, mut covered_tiny, mut pixels) = (0, 0, 0);
        for k in 0..40_000 {
            let size = [
                SUBPIXEL_ONE / 2,
                SUBPIXEL_ONE,
                2 * SUBPIXEL_ONE,
                3 * SUBPIXEL_ONE,
            ][k % 4];
            // Corners on pixel centres and edges through them now and then (the fill rule).
            let snap = if k % 3 == 0 { SUBPIXEL_ONE / 2 } else { 1 };
            let base = 4 * SUBPIXEL_ONE + next(4 * SUBPIXEL_ONE);
            let mut xs = [0i64; 3];
            let mut ys = [0i64; 3];
            for i in 0..3 {
                xs[i] = (base + next(size)) / snap * snap;
                ys[i] = (base + next(size)) / snap * snap;
            }
            let Some((coverage, any, expected)) = narrow_against_definition(xs, ys, clip, k) else {
                continue;
            };
            let b = coverage.bounds;
            if b.x1 - b.x0 <= TINY_SIDE && b.y1 - b.y0 <= TINY_SIDE && b.x0 < b.x1 && b.y0 < b.y1 {
                tiny += 1;
                covered_tiny += usize::from(any);
            }
            pixels += expected;
        }
        assert!(
            tiny > 5_000 && covered_tiny > 1_000 && pixels > 3_000,
            "{tiny} {covered_tiny} {pixels}"
        );
        // Large triangles whose bounds the clip rectangle cuts to a tiny block: the centres'
        // values are far from the corner's, near the narrow coordinate limit.
        let clip = PixelRect {
            x0: 5,
            y0: 5,
            x1: 7,
            y1: 7,
        };
        let limit = NARROW_COORD_LIMIT / 2;
        let (mut clipped, mut covered_clipped) = (0, 0);
        for k in 0..20_000 {
            let mut xs = [0i64; 3];
            let mut ys = [0i64; 3];
            for i in 0..3 {
                xs[i] = next(2 * limit) - limit;
                ys[i] = next(2 * limit) - limit;
            }
            // Now and then an edge through the block's centres.
            if k % 4 == 0 {
                xs[0] = 5 * SUBPIXEL_ONE + SUBPIXEL_ONE / 2;
                ys[0] = 6 * SUBPIXEL_ONE + SUBPIXEL_ONE / 2;
            }
            let Some((_, _, expected)) = narrow_against_definition(xs, ys, clip, k) else {
                continue;
            };
            clipped += 1;
            covered_clipped += usize::from(expected > 0);
        }
        assert!(
            clipped > 5_000 && covered_clipped > 500,
            "{clipped} {covered_clipped}"
        );
    }

    /// The AVX2 span table equals the one computed pixel by pixel, for random edges up to
    /// the value limit and every table size.
    #[test]
    fn span_table_rows_equal_the_scalar_definition() {
        let mut state = 5_u64;
        let mut next = move |range: i64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 24) as i64).rem_euclid(2 * range + 1) - range
        };
        let limit = TABLE_VALUE_LIMIT as i64;
        let mut covered = 0;
        for k in 0..20_000 {
            // Mostly small values (typical triangles), some near the limit.
            let (corner_range, step_range) = if k % 5 == 0 {
                (limit - 1, limit / TABLE_ROWS as i64 - 1)
            } else {
                (16 * 256 * 256, 16 * 256)
            };
            let edges = TableEdges::<3> {
                corner: core::array::from_fn(|_| next(corner_range) as i32),
                step_x: core::array::from_fn(|_| next(step_range) as i32),
                step_y: core::array::from_fn(|_| next(step_range) as i32),
            };
            let width = 1 + k % TABLE_SIDE as usize;
            let height = 1 + (k / 16) % TABLE_ROWS as usize;
            let (mut expected, mut table) = (SpanTable::default(), SpanTable::default());
            let any_expected = edges.spans_scalar(width, height, &mut expected);
            let any = edges.spans(width, height, &mut table);
            assert_eq!((any, table), (any_expected, expected), "k {k}");
            #[cfg(target_arch = "x86_64")]
            {
                // The vector loop with all its chunks (the columns past the width are masked
                // off), whatever FIXEDGL_SIMD says.
                if std::arch::is_x86_feature_detected!("avx2") {
                    let mut avx2 = SpanTable::default();
                    // SAFETY: AVX2 is present (checked just above).
                    let any = unsafe { edges.spans_avx2::<4>(width, height, &mut avx2) };
                    assert_eq!((any, avx2), (any_expected, expected), "k {k}: AVX2");
                }
            }
            covered += usize::from(any);
        }
        assert!((2_000..18_000).contains(&covered), "{covered}");
    }

    /// Whether the quadrilateral turns the same way at every corner.
    fn convex(xs: &[i64], ys: &[i64]) -> bool {
        (0..4).all(|i| {
            let (a, b, c) = (i, (i + 1) % 4, (i + 2) % 4);
            let cross = (xs[b] - xs[a]) as i128 * (ys[c] - ys[b]) as i128
                - (ys[b] - ys[a]) as i128 * (xs[c] - xs[b]) as i128;
            cross > 0
        })
    }
}
