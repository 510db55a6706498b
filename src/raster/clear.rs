//! glClear on the framebuffer: colour, depth and stencil within the clip rectangle, with the
//! conversions Mesa uses on each of its two clear paths (a driver clear of the whole buffer,
//! or a drawn quad when the scissor limits it).

use super::ClearParams;
use super::convert::{clear_depth_direct, clear_depth_quad, unorm8x4};
use super::coverage::intersect;
use super::framebuffer::{Framebuffer, FramebufferRows};
use super::plan::PixelRect;

/// Clear the requested planes of `fb` inside `params.clip_rect`.
pub fn clear(fb: &mut Framebuffer, params: &ClearParams) {
    let full = PixelRect {
        x0: 0,
        y0: 0,
        x1: i32::try_from(fb.width).unwrap_or(i32::MAX),
        y1: i32::try_from(fb.height).unwrap_or(i32::MAX),
    };
    clear_rows(&mut fb.all_rows(), params, full);
}

/// [`clear`] limited to `limit` (a tile) and the rows `fb` holds: the conversions are
/// those of the whole clear, whatever part of it this is.
pub fn clear_rows(fb: &mut FramebufferRows, params: &ClearParams, limit: PixelRect) {
    let to_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
    let full = PixelRect {
        x0: 0,
        y0: 0,
        x1: to_i32(fb.width),
        y1: to_i32(fb.height),
    };
    let Some(whole) = intersect(params.clip_rect, full) else {
        return;
    };
    let whole_buffer = whole == full;
    let held = PixelRect {
        x0: 0,
        y0: to_i32(fb.y0),
        x1: to_i32(fb.width),
        y1: to_i32(fb.y0 + fb.rows),
    };
    let Some(rect) = intersect(whole, limit).and_then(|r| intersect(r, held)) else {
        return;
    };
    let pixels = fb.pixels();
    let (width, y0) = (fb.width, fb.y0);
    let span = |y: usize| {
        let row = (y - y0) * width;
        row + rect.x0 as usize..row + rect.x1 as usize
    };

    if let Some(color) = params.color
        && params.color_mask.iter().any(|&m| m)
        && fb.color.len() >= pixels
    {
        let rgba = unorm8x4(color);
        let mask = params.color_mask;
        for y in rect.y0 as usize..rect.y1 as usize {
            let range = span(y);
            if mask.iter().all(|&m| m) {
                fb.color[range].fill(rgba);
            } else {
                for dst in &mut fb.color[range] {
                    for ch in 0..4 {
                        if mask[ch] {
                            dst[ch] = rgba[ch];
                        }
                    }
                }
            }
        }
    }

    if let Some(depth) = params.depth
        && params.depth_write
        && fb.depth_bits > 0
        && fb.depth.len() >= pixels
    {
        // A full clear packs the double value; a scissored one goes through a drawn quad.
        let value = if whole_buffer {
            clear_depth_direct(depth, fb.depth_bits)
        } else {
            clear_depth_quad(depth, fb.depth_bits)
        };
        for y in rect.y0 as usize..rect.y1 as usize {
            fb.depth[span(y)].fill(value);
        }
    }

    if let Some((value, write_mask)) = params.stencil
        && write_mask != 0
        && fb.stencil_bits > 0
        && fb.stencil.len() >= pixels
    {
        for y in rect.y0 as usize..rect.y1 as usize {
            for s in &mut fb.stencil[span(y)] {
                *s = (*s & !write_mask) | (value & write_mask);
            }
        }
    }
}
