//! The render target: colour (RGBA8), depth (Z16 or Z24 stored in u32) and stencil (S8),
//! in memory orientation (row 0 = top), like llvmpipe's internal texture that OSMesa copies
//! to the user's buffer at glFinish.

/// Colour, depth and stencil planes of one context's drawing buffer.
#[derive(Clone, Debug, Default)]
pub struct Framebuffer {
    pub width: usize,
    pub height: usize,
    /// RGBA8 bytes per pixel, row 0 = top.
    pub color: Vec<[u8; 4]>,
    /// Depth values in the low `depth_bits` bits; empty when `depth_bits == 0`.
    pub depth: Vec<u32>,
    /// 0, 16 or 24.
    pub depth_bits: u32,
    /// Stencil values; empty when `stencil_bits == 0`.
    pub stencil: Vec<u8>,
    /// 0 or 8.
    pub stencil_bits: u32,
}

impl Framebuffer {
    /// A buffer of the given size, colour all zero (as llvmpipe's fresh render target), depth
    /// and stencil zero.
    pub fn new(width: usize, height: usize, depth_bits: u32, stencil_bits: u32) -> Framebuffer {
        let pixels = width * height;
        Framebuffer {
            width,
            height,
            color: vec![[0; 4]; pixels],
            depth: if depth_bits > 0 {
                vec![0; pixels]
            } else {
                Vec::new()
            },
            depth_bits,
            stencil: if stencil_bits > 0 {
                vec![0; pixels]
            } else {
                Vec::new()
            },
            stencil_bits,
        }
    }
}

/// Rows `y0..y0 + rows` of a [`Framebuffer`], borrowed mutably: what the span loops write.
/// Coordinates stay absolute (row `y` of the buffer is row `y - y0` of the planes), so a
/// horizontal band of tiles can be rasterized on its own thread with the same arithmetic.
#[derive(Debug)]
pub struct FramebufferRows<'a> {
    /// Width and height of the whole buffer.
    pub width: usize,
    pub height: usize,
    /// The first row held.
    pub y0: usize,
    /// The number of rows held.
    pub rows: usize,
    /// The planes of the rows held (a plane the buffer lacks is empty).
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub depth_bits: u32,
    pub stencil: &'a mut [u8],
    pub stencil_bits: u32,
}

impl FramebufferRows<'_> {
    /// The index of pixel `(x, y)` in the planes (`y` absolute, inside the rows held).
    #[inline(always)]
    pub fn index(&self, x: usize, y: usize) -> usize {
        (y - self.y0) * self.width + x
    }

    /// The pixels held (the length every complete plane has).
    #[inline]
    pub fn pixels(&self) -> usize {
        self.width * self.rows
    }
}

impl Framebuffer {
    /// All rows.
    pub fn all_rows(&mut self) -> FramebufferRows<'_> {
        let rows = self.color.len().checked_div(self.width).unwrap_or(0);
        FramebufferRows {
            width: self.width,
            height: self.height,
            y0: 0,
            rows: rows.min(self.height),
            color: &mut self.color,
            depth: &mut self.depth,
            depth_bits: self.depth_bits,
            stencil: &mut self.stencil,
            stencil_bits: self.stencil_bits,
        }
    }

    /// The buffer cut into bands of `band_rows` rows (the last may be shorter), top first.
    pub fn bands(&mut self, band_rows: usize) -> Vec<FramebufferRows<'_>> {
        let (width, height) = (self.width, self.height);
        let band_rows = band_rows.max(1);
        let pixels = width * height;
        let count = height.div_ceil(band_rows);
        let mut out = Vec::with_capacity(count);
        // A plane shorter than the buffer (absent) gives every band an empty slice.
        fn split<T>(plane: &mut [T], pixels: usize, chunk: usize, count: usize) -> Vec<&mut [T]> {
            if plane.len() < pixels || chunk == 0 {
                return (0..count).map(|_| <&mut [T]>::default()).collect();
            }
            plane[..pixels].chunks_mut(chunk).collect()
        }
        let chunk = width * band_rows;
        let colors = split(&mut self.color, pixels, chunk, count);
        let depths = split(&mut self.depth, pixels, chunk, count);
        let stencils = split(&mut self.stencil, pixels, chunk, count);
        for (i, ((color, depth), stencil)) in
            colors.into_iter().zip(depths).zip(stencils).enumerate()
        {
            let y0 = i * band_rows;
            out.push(FramebufferRows {
                width,
                height,
                y0,
                rows: band_rows.min(height - y0),
                color,
                depth,
                depth_bits: self.depth_bits,
                stencil,
                stencil_bits: self.stencil_bits,
            });
        }
        out
    }
}
