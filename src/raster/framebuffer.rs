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
