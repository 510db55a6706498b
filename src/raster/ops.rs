//! The per-fragment operations beyond depth and colour mask, as llvmpipe runs them on an
//! RGBA8 buffer with Z24S8 or Z16: fog in float on the shaded colour (the fixed-function
//! fragment shader), polygon stipple, the alpha test in 8 bits, the stencil test and its
//! updates, and blending or the logic op in 8-bit integers.

use super::plan::{
    BlendFactor, BlendPlan, CompareFunc, FogMode, FogPlan, LogicOp, StencilOp, StencilPlan,
};
use crate::pipeline::lighting::exp2_llvmpipe;

const FUNC_ADD: u32 = 0x8006;
const FUNC_MIN: u32 = 0x8007;
const FUNC_MAX: u32 = 0x8008;
const FUNC_SUBTRACT: u32 = 0x800A;

/// The comparison of the depth, stencil and alpha tests: `fragment func stored`.
#[inline(always)]
pub fn compare(func: CompareFunc, fragment: u32, stored: u32) -> bool {
    match func {
        CompareFunc::Never => false,
        CompareFunc::Less => fragment < stored,
        CompareFunc::Equal => fragment == stored,
        CompareFunc::LessEqual => fragment <= stored,
        CompareFunc::Greater => fragment > stored,
        CompareFunc::NotEqual => fragment != stored,
        CompareFunc::GreaterEqual => fragment >= stored,
        CompareFunc::Always => true,
    }
}

/// The fog factor of fog coordinate `c`, saturated, as the fixed-function fragment shader
/// computes it: one multiply-add for linear, exp2 of a pre-scaled product otherwise.
#[inline]
pub fn fog_factor(fog: &FogPlan, c: f32) -> f32 {
    let f = match fog.mode {
        FogMode::Linear => c * fog.params[0] + fog.params[1],
        FogMode::Exp => exp2_llvmpipe(-(c * fog.params[2])),
        FogMode::Exp2 => {
            let t = c * fog.params[3];
            exp2_llvmpipe(-(t * t))
        }
    };
    // saturate(): NaN goes to 0, as the min/max pair does on llvmpipe.
    if f > 0.0 { f.min(1.0) } else { 0.0 }
}

/// rgb = fog colour · (1 − f) + colour · f (alpha untouched), each product rounded.
#[inline]
pub fn apply_fog(fog: &FogPlan, color: &mut [f32; 4], f: f32) {
    let g = 1.0 - f;
    for (c, fog_c) in color.iter_mut().zip(fog.color) {
        *c = fog_c * g + *c * f;
    }
}

/// Polygon stipple: the bit of GL window row `gl_row`, column `x` (bit 31 = column 0).
#[inline(always)]
pub fn stipple_passes(pattern: &[u32; 32], x: i32, gl_row: usize) -> bool {
    (pattern[gl_row & 31] >> (31 - (x as u32 & 31))) & 1 != 0
}

/// The stencil test of a fragment against the stored value.
#[inline(always)]
pub fn stencil_passes(s: &StencilPlan, stored: u8) -> bool {
    compare(
        s.func,
        u32::from(s.reference & s.value_mask),
        u32::from(stored & s.value_mask),
    )
}

/// The stored value after `op`, through the write mask.
#[inline(always)]
pub fn stencil_update(s: &StencilPlan, op: StencilOp, old: u8) -> u8 {
    let new = match op {
        StencilOp::Keep => return old,
        StencilOp::Zero => 0,
        StencilOp::Replace => s.reference,
        StencilOp::Incr => old.saturating_add(1),
        StencilOp::Decr => old.saturating_sub(1),
        StencilOp::Invert => !old,
        StencilOp::IncrWrap => old.wrapping_add(1),
        StencilOp::DecrWrap => old.wrapping_sub(1),
    };
    (old & !s.write_mask) | (new & s.write_mask)
}

/// a·b/255 as llvmpipe rounds it (§0 #11): t = a·b; t += t >> 8; (t + 128) >> 8.
#[inline(always)]
pub fn mul8(a: u8, b: u8) -> u8 {
    let t = u32::from(a) * u32::from(b);
    let t = t + (t >> 8);
    ((t + 128) >> 8) as u8
}

#[inline(always)]
fn factor(f: BlendFactor, ch: usize, src: &[u8; 4], dst: &[u8; 4], constant: &[u8; 4]) -> u8 {
    match f {
        BlendFactor::Zero => 0,
        BlendFactor::One => 255,
        BlendFactor::SrcColor => src[ch],
        BlendFactor::OneMinusSrcColor => 255 - src[ch],
        BlendFactor::DstColor => dst[ch],
        BlendFactor::OneMinusDstColor => 255 - dst[ch],
        BlendFactor::SrcAlpha => src[3],
        BlendFactor::OneMinusSrcAlpha => 255 - src[3],
        BlendFactor::DstAlpha => dst[3],
        BlendFactor::OneMinusDstAlpha => 255 - dst[3],
        BlendFactor::SrcAlphaSaturate => {
            if ch == 3 {
                255
            } else {
                src[3].min(255 - dst[3])
            }
        }
        BlendFactor::ConstantColor => constant[ch],
        BlendFactor::OneMinusConstantColor => 255 - constant[ch],
        BlendFactor::ConstantAlpha => constant[3],
        BlendFactor::OneMinusConstantAlpha => 255 - constant[3],
    }
}

/// `value · factor`, skipping the multiply for ONE and ZERO.
#[inline(always)]
fn scaled(f: BlendFactor, value: u8, factor_value: u8) -> u8 {
    match f {
        BlendFactor::One => value,
        BlendFactor::Zero => 0,
        _ => mul8(value, factor_value),
    }
}

/// Blend `src` over `dst` in 8 bits.
#[inline]
pub fn blend(b: &BlendPlan, src: [u8; 4], dst: [u8; 4]) -> [u8; 4] {
    let mut out = [0u8; 4];
    for ch in 0..4 {
        let (sf, df, eq) = if ch == 3 {
            (b.src_alpha, b.dst_alpha, b.equation_alpha)
        } else {
            (b.src_rgb, b.dst_rgb, b.equation_rgb)
        };
        out[ch] = match eq {
            FUNC_MIN => src[ch].min(dst[ch]),
            FUNC_MAX => src[ch].max(dst[ch]),
            _ => {
                let s = scaled(sf, src[ch], factor(sf, ch, &src, &dst, &b.color));
                let d = scaled(df, dst[ch], factor(df, ch, &src, &dst, &b.color));
                match eq {
                    FUNC_ADD => s.saturating_add(d),
                    FUNC_SUBTRACT => s.saturating_sub(d),
                    _ => d.saturating_sub(s),
                }
            }
        };
    }
    out
}

/// glLogicOp on one byte.
#[inline(always)]
pub fn logic(op: LogicOp, s: u8, d: u8) -> u8 {
    match op {
        LogicOp::Clear => 0,
        LogicOp::And => s & d,
        LogicOp::AndReverse => s & !d,
        LogicOp::Copy => s,
        LogicOp::AndInverted => !s & d,
        LogicOp::Noop => d,
        LogicOp::Xor => s ^ d,
        LogicOp::Or => s | d,
        LogicOp::Nor => !(s | d),
        LogicOp::Equiv => !(s ^ d),
        LogicOp::Invert => !d,
        LogicOp::OrReverse => s | !d,
        LogicOp::CopyInverted => !s,
        LogicOp::OrInverted => !s | d,
        LogicOp::Nand => !(s & d),
        LogicOp::Set => 255,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mul8_matches_the_reference_examples() {
        assert_eq!(mul8(152, 229), 136);
        for a in 0..=255u8 {
            assert_eq!(mul8(a, 255), a);
            assert_eq!(mul8(a, 0), 0);
        }
    }

    #[test]
    fn stencil_ops_respect_the_write_mask() {
        let s = StencilPlan {
            func: CompareFunc::Always,
            reference: 0x0f,
            value_mask: 0xff,
            write_mask: 0x3c,
            fail: StencilOp::Keep,
            zfail: StencilOp::Keep,
            zpass: StencilOp::Replace,
        };
        assert_eq!(stencil_update(&s, StencilOp::Replace, 0xf0), 0xcc);
        assert_eq!(stencil_update(&s, StencilOp::Incr, 0xff), 0xff);
        assert_eq!(stencil_update(&s, StencilOp::IncrWrap, 0xff), 0xc3);
    }
}
