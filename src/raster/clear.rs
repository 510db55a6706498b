//! glClear on the framebuffer: colour, depth and stencil within the clip rectangle, with the
//! conversions Mesa uses on each of its two clear paths (a driver clear of the whole buffer,
//! or a drawn quad when the scissor limits it). Also the values a clear stores, for the
//! bookkeeping of what the planes hold ([`super::framebuffer::KnownContents`]), and the fill
//! of only the parts a draw may have changed when a clear repeats the known value.

use super::ClearParams;
use super::convert::{clear_depth_direct, clear_depth_quad, unorm8x4};
use super::coverage::intersect;
use super::framebuffer::{DirtyChunks, Framebuffer, FramebufferRows};
use super::plan::PixelRect;
use crate::ffi::osmesa::fill;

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
    let Some((whole, whole_buffer)) = clear_rect(params, fb.width, fb.height) else {
        return;
    };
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
    let width = fb.width;
    // The plane index ranges of `rect`: one range when it spans whole rows (the usual clear
    // without a scissor: one fill at memory bandwidth), else one per row. The planes hold
    // the rows bottom first, so the last row of `rect` starts the range.
    let (x0, x1) = (rect.x0 as usize, rect.x1 as usize);
    let (y0, y1) = (rect.y0 as usize, rect.y1 as usize);
    let (first, last) = (fb.row_start(y1 - 1), fb.row_start(y0));
    let spans = || {
        let (step, starts) = if x0 == 0 && x1 == width {
            (last - first + width, (first..first + 1).step_by(1))
        } else {
            (x1 - x0, (first..last + 1).step_by(width))
        };
        starts.map(move |start| start + x0..start + x0 + step)
    };

    if let Some((rgba, mask)) = color_value(params)
        && fb.color.len() >= pixels
    {
        // The channels written, as a byte mask over the pixel's four bytes.
        let written = u32::from_ne_bytes(mask.map(|m| if m { 0xff } else { 0 }));
        let value = u32::from_ne_bytes(rgba) & written;
        for range in spans() {
            if written == u32::MAX {
                fill(&mut fb.color[range], rgba);
            } else {
                for dst in &mut fb.color[range] {
                    *dst = ((u32::from_ne_bytes(*dst) & !written) | value).to_ne_bytes();
                }
            }
        }
    }

    if let Some(value) = depth_value(params, fb.depth_bits, whole_buffer)
        && fb.depth.len() >= pixels
    {
        for range in spans() {
            fill(&mut fb.depth[range], value);
        }
    }

    if let Some((value, write_mask)) = stencil_value(params, fb.stencil_bits)
        && fb.stencil.len() >= pixels
    {
        for range in spans() {
            if write_mask == u8::MAX {
                fb.stencil[range].fill(value);
            } else {
                for s in &mut fb.stencil[range] {
                    *s = (*s & !write_mask) | (value & write_mask);
                }
            }
        }
    }
}

/// The pixels of a `width` x `height` buffer a clear covers, and whether that is the whole
/// buffer; None when it covers none.
pub fn clear_rect(params: &ClearParams, width: usize, height: usize) -> Option<(PixelRect, bool)> {
    let to_i32 = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
    let full = PixelRect {
        x0: 0,
        y0: 0,
        x1: to_i32(width),
        y1: to_i32(height),
    };
    let rect = intersect(params.clip_rect, full)?;
    Some((rect, rect == full))
}

/// The colour a clear writes and its channel mask; None when it writes no colour.
pub fn color_value(params: &ClearParams) -> Option<([u8; 4], [bool; 4])> {
    let color = params.color?;
    let mask = params.color_mask;
    mask.iter().any(|&m| m).then(|| (unorm8x4(color), mask))
}

/// The depth value a clear writes into a buffer of `depth_bits` (`whole_buffer`: its clip
/// rectangle is the whole buffer); None when it writes no depth.
pub fn depth_value(params: &ClearParams, depth_bits: u32, whole_buffer: bool) -> Option<u32> {
    let depth = params.depth?;
    if !params.depth_write || depth_bits == 0 {
        return None;
    }
    // A full clear packs the double value; a scissored one goes through a drawn quad.
    Some(if whole_buffer {
        clear_depth_direct(depth, depth_bits)
    } else {
        clear_depth_quad(depth, depth_bits)
    })
}

/// The stencil value a clear writes and its write mask; None when it writes no stencil.
pub fn stencil_value(params: &ClearParams, stencil_bits: u32) -> Option<(u8, u8)> {
    let (value, write_mask) = params.stencil?;
    (write_mask != 0 && stencil_bits > 0).then_some((value, write_mask))
}

/// Store `value` in the chunks of `plane` (rows of `width` pixels) that `dirty` marks: what a
/// clear to the value every other pixel already holds has left to do. Each row is filled in
/// one piece from its first marked chunk to the end of its last (the chunks between hold the
/// value already: rewriting them is harmless, and one vectorised fill costs fewer
/// instructions than a fill per run of chunks).
pub fn fill_dirty<T: Copy>(
    plane: &mut [T],
    (width, height): (usize, usize),
    dirty: &DirtyChunks,
    value: T,
) {
    for y in dirty.marked_rows() {
        let Some((x0, x1)) = dirty.row_extent(y) else {
            continue;
        };
        // (The marks count rows from the top; the plane stores them bottom first.)
        let start = (height - 1 - y) * width;
        if let Some(pixels) = plane.get_mut(start + x0..start + x1) {
            fill(pixels, value);
        }
    }
}
