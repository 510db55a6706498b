//! glReadPixels: colour, depth and stencil read back from the framebuffer in any of the GL
//! 1.x formats and types, honouring GL_PACK_ALIGNMENT, ROW_LENGTH, SKIP_PIXELS and SKIP_ROWS.

use crate::context::{Context, GlError, GlResult};
use crate::enums::*;
use crate::types::GLenum;

/// Which components a glReadPixels format returns, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    /// Indices into RGBA (4 = luminance: R + G + B clamped, as the spec defines it).
    Color([u8; 4], usize),
    Depth,
    Stencil,
}

fn source_of(format: GLenum) -> Option<Source> {
    Some(match format {
        GL_RGBA => Source::Color([0, 1, 2, 3], 4),
        GL_RGB => Source::Color([0, 1, 2, 0], 3),
        GL_BGRA => Source::Color([2, 1, 0, 3], 4),
        GL_BGR => Source::Color([2, 1, 0, 0], 3),
        GL_RED => Source::Color([0; 4], 1),
        GL_GREEN => Source::Color([1, 0, 0, 0], 1),
        GL_BLUE => Source::Color([2, 0, 0, 0], 1),
        GL_ALPHA => Source::Color([3, 0, 0, 0], 1),
        GL_LUMINANCE => Source::Color([4, 0, 0, 0], 1),
        GL_LUMINANCE_ALPHA => Source::Color([4, 3, 0, 0], 2),
        GL_DEPTH_COMPONENT => Source::Depth,
        GL_STENCIL_INDEX => Source::Stencil,
        _ => return None,
    })
}

fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
        _ => return None,
    })
}

/// The byte layout of a glReadPixels destination.
#[derive(Clone, Copy, Debug)]
pub struct PackLayout {
    pub row_stride: usize,
    pub pixel_size: usize,
    pub offset: usize,
    /// Bytes from the start of the destination to the end of the last pixel written.
    pub total: usize,
}

impl Context {
    /// Validate a glReadPixels call and compute its destination layout.
    pub fn read_pixels_layout(
        &self,
        width: i32,
        height: i32,
        format: GLenum,
        ty: GLenum,
    ) -> GlResult<PackLayout> {
        self.outside_begin_end()?;
        let source = source_of(format).ok_or(GlError::InvalidEnum)?;
        let size = type_size(ty).ok_or(GlError::InvalidEnum)?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        match source {
            Source::Depth if self.framebuffer.layout().depth_bits == 0 => {
                return Err(GlError::InvalidOperation);
            }
            Source::Stencil if self.framebuffer.layout().stencil_bits == 0 => {
                return Err(GlError::InvalidOperation);
            }
            Source::Stencil if ty == GL_FLOAT => {}
            _ => {}
        }
        let components = match source {
            Source::Color(_, n) => n,
            _ => 1,
        };
        let pack = &self.state.pack;
        let pixel_size = components * size;
        let row_pixels = if pack.row_length > 0 {
            pack.row_length as usize
        } else {
            width as usize
        };
        let row_bytes = row_pixels * pixel_size;
        let alignment = pack.alignment as usize;
        let row_stride = if size >= alignment {
            row_bytes
        } else {
            row_bytes.div_ceil(alignment) * alignment
        };
        let offset = pack.skip_rows as usize * row_stride + pack.skip_pixels as usize * pixel_size;
        let total = if width == 0 || height == 0 {
            0
        } else {
            offset + (height as usize - 1) * row_stride + width as usize * pixel_size
        };
        Ok(PackLayout {
            row_stride,
            pixel_size,
            offset,
            total,
        })
    }

    /// glReadPixels into `out`, which holds at least `layout.total` bytes. Pixels outside
    /// the buffer are left untouched.
    pub fn read_pixels(
        &mut self,
        (x, y, width, height): (i32, i32, i32, i32),
        format: GLenum,
        ty: GLenum,
        layout: &PackLayout,
        out: &mut [u8],
    ) -> GlResult {
        let source = source_of(format).ok_or(GlError::InvalidEnum)?;
        self.rendered = true;
        let fb = self.framebuffer.pixels();
        let (fb_w, fb_h) = (fb.width as i64, fb.height as i64);
        let max_depth = ((1u64 << fb.depth_bits) - 1) as f64;
        for row in 0..height as i64 {
            let gl_y = y as i64 + row;
            if gl_y < 0 || gl_y >= fb_h {
                continue;
            }
            let mem_row = gl_y as usize;
            for col in 0..width as i64 {
                let gl_x = x as i64 + col;
                if gl_x < 0 || gl_x >= fb_w {
                    continue;
                }
                let index = mem_row * fb.width + gl_x as usize;
                let start = layout.offset
                    + row as usize * layout.row_stride
                    + col as usize * layout.pixel_size;
                let dest = &mut out[start..start + layout.pixel_size];
                match source {
                    Source::Color(order, n) => {
                        let rgba = fb.color[index];
                        for (i, &channel) in order.iter().take(n).enumerate() {
                            let byte = if channel == 4 {
                                (rgba[0] as u32 + rgba[1] as u32 + rgba[2] as u32).min(255) as u8
                            } else {
                                rgba[channel as usize]
                            };
                            write_unorm8(dest, i, byte, ty);
                        }
                    }
                    Source::Depth => {
                        let value = fb.depth[index];
                        match ty {
                            GL_UNSIGNED_INT => {
                                // Replicate the high bits into the low ones, as Mesa does.
                                let word = if fb.depth_bits == 24 {
                                    (value << 8) | (value >> 16)
                                } else {
                                    (value << 16) | value
                                };
                                dest.copy_from_slice(&word.to_ne_bytes());
                            }
                            _ => write_float(dest, 0, value as f64 / max_depth, ty),
                        }
                    }
                    Source::Stencil => {
                        let value = fb.stencil[index];
                        match ty {
                            GL_FLOAT => dest.copy_from_slice(&(value as f32).to_ne_bytes()),
                            GL_UNSIGNED_BYTE | GL_BYTE => dest[0] = value,
                            GL_UNSIGNED_SHORT | GL_SHORT => {
                                dest.copy_from_slice(&(value as u16).to_ne_bytes())
                            }
                            _ => dest.copy_from_slice(&(value as u32).to_ne_bytes()),
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// Write colour byte `byte` as component `i` of a destination pixel of type `ty`.
fn write_unorm8(dest: &mut [u8], i: usize, byte: u8, ty: GLenum) {
    match ty {
        GL_UNSIGNED_BYTE => dest[i] = byte,
        GL_UNSIGNED_SHORT => {
            dest[i * 2..i * 2 + 2].copy_from_slice(&(byte as u16 * 257).to_ne_bytes())
        }
        GL_UNSIGNED_INT => {
            dest[i * 4..i * 4 + 4].copy_from_slice(&(byte as u32 * 0x0101_0101).to_ne_bytes())
        }
        _ => write_float(dest, i, byte as f64 / 255.0, ty),
    }
}

/// Write a normalized value in [0, 1] as component `i` of type `ty` (the spec's conversions).
fn write_float(dest: &mut [u8], i: usize, value: f64, ty: GLenum) {
    match ty {
        GL_FLOAT => dest[i * 4..i * 4 + 4].copy_from_slice(&(value as f32).to_ne_bytes()),
        GL_UNSIGNED_BYTE => dest[i] = (value * 255.0).round() as u8,
        GL_BYTE => dest[i] = ((value * 127.0).round() as i8) as u8,
        GL_UNSIGNED_SHORT => dest[i * 2..i * 2 + 2]
            .copy_from_slice(&((value * 65535.0).round() as u16).to_ne_bytes()),
        GL_SHORT => dest[i * 2..i * 2 + 2]
            .copy_from_slice(&((value * 32767.0).round() as i16).to_ne_bytes()),
        GL_UNSIGNED_INT => dest[i * 4..i * 4 + 4]
            .copy_from_slice(&((value * 4294967295.0).round() as u32).to_ne_bytes()),
        _ => dest[i * 4..i * 4 + 4]
            .copy_from_slice(&((value * 2147483647.0).round() as i32).to_ne_bytes()),
    }
}
