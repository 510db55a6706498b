//! The per-fragment operations beyond depth and colour mask, as llvmpipe runs them on an
//! RGBA8 buffer with Z24S8 or Z16: fog in float on the shaded colour (the fixed-function
//! fragment shader), polygon stipple, the alpha test in 8 bits, the stencil test and its
//! updates, and blending or the logic op in 8-bit integers. [`OpsKernel`] is the form the
//! specialised span loop runs: the operations a primitive really needs (states that provably
//! change nothing removed), with the per-pixel tail monomorphised over which are on.

use super::fragment::depth_passes;
use super::framebuffer::FramebufferRows;
use super::plan::{
    AlphaPlan, BlendFactor, BlendPlan, CompareFunc, DepthFunc, FogMode, FogPlan, FragmentPlan,
    LogicOp, StencilOp, StencilPlan,
};
use crate::pipeline::lighting::exp2_llvmpipe;

pub const FUNC_ADD: u32 = 0x8006;
pub const FUNC_MIN: u32 = 0x8007;
pub const FUNC_MAX: u32 = 0x8008;
pub const FUNC_SUBTRACT: u32 = 0x800A;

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
    match fog.mode {
        FogMode::Linear => fog_factor_of::<FOG_LINEAR>(fog, c),
        FogMode::Exp => fog_factor_of::<FOG_EXP>(fog, c),
        FogMode::Exp2 => fog_factor_of::<FOG_EXP2>(fog, c),
    }
}

/// Fog mode numbers of the const parameter `FOG` of the specialised loops (0 = no fog).
pub const FOG_LINEAR: u8 = 1;
pub const FOG_EXP: u8 = 2;
pub const FOG_EXP2: u8 = 3;

/// The const number of a fog mode.
pub fn fog_mode_key(fog: Option<&FogPlan>) -> u8 {
    match fog.map(|f| f.mode) {
        None => 0,
        Some(FogMode::Linear) => FOG_LINEAR,
        Some(FogMode::Exp) => FOG_EXP,
        Some(FogMode::Exp2) => FOG_EXP2,
    }
}

/// [`fog_factor`] for the mode numbered `MODE` (`fog.mode` is not read).
#[inline(always)]
pub fn fog_factor_of<const MODE: u8>(fog: &FogPlan, c: f32) -> f32 {
    let f = match MODE {
        FOG_LINEAR => c * fog.params[0] + fog.params[1],
        FOG_EXP => exp2_llvmpipe(-(c * fog.params[2])),
        _ => {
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

/// glLogicOp on one byte: [`logic32`]'s low byte (every op is bitwise).
#[inline(always)]
pub fn logic(op: LogicOp, s: u8, d: u8) -> u8 {
    logic32(op, u32::from(s), u32::from(d)) as u8
}

/// glLogicOp on four bytes at once.
#[inline(always)]
pub fn logic32(op: LogicOp, s: u32, d: u32) -> u32 {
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
        LogicOp::Set => u32::MAX,
    }
}

/// The alpha test as a range check: `alpha` passes when it lies in `lo..=hi`, or outside
/// it for `invert` (GL_NOTEQUAL, GL_NEVER). The same truth table as [`compare`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AlphaRange {
    pub(super) lo: u8,
    pub(super) span: u8,
    pub(super) invert: bool,
}

impl AlphaRange {
    /// Every alpha passes: what the tails read when the alpha test is off (compiled out).
    pub(super) const ALL: AlphaRange = AlphaRange {
        lo: 0,
        span: 255,
        invert: false,
    };

    pub fn new(a: &AlphaPlan) -> AlphaRange {
        let r = a.reference;
        let (lo, hi, invert) = match a.func {
            CompareFunc::Never => (0, 255, true),
            CompareFunc::Always => (0, 255, false),
            CompareFunc::Less if r == 0 => (0, 255, true),
            CompareFunc::Less => (0, r - 1, false),
            CompareFunc::LessEqual => (0, r, false),
            CompareFunc::Equal => (r, r, false),
            CompareFunc::NotEqual => (r, r, true),
            CompareFunc::GreaterEqual => (r, 255, false),
            CompareFunc::Greater if r == 255 => (0, 255, true),
            CompareFunc::Greater => (r + 1, 255, false),
        };
        AlphaRange {
            lo,
            span: hi - lo,
            invert,
        }
    }

    #[inline(always)]
    pub fn passes(self, alpha: u8) -> bool {
        (alpha.wrapping_sub(self.lo) <= self.span) != self.invert
    }

    /// No alpha passes.
    pub fn never(self) -> bool {
        self.invert && self.lo == 0 && self.span == 255
    }

    /// Every alpha passes.
    pub fn always(self) -> bool {
        !self.invert && self.lo == 0 && self.span == 255
    }
}

/// What happens to the colour of a fragment that survives the tests (const `COLOUR` of the
/// tail loop).
pub const COLOUR_DISCARD: u8 = 0;
pub const COLOUR_STORE: u8 = 1;
/// SRC_ALPHA, ONE_MINUS_SRC_ALPHA with FUNC_ADD on all four channels.
pub const COLOUR_OVER: u8 = 2;
/// ONE, ONE with FUNC_ADD on all four channels.
pub const COLOUR_ADD: u8 = 3;
pub const COLOUR_BLEND: u8 = 4;
pub const COLOUR_LOGIC: u8 = 5;

/// The fragment operations of one primitive in the form the specialised tail runs.
pub struct OpsKernel<'a> {
    pub fog: Option<FogPlan>,
    pub alpha: Option<AlphaRange>,
    pub stencil: Option<StencilPlan>,
    /// The depth test runs (GL_ALWAYS without depth writes counts as off).
    pub depth: bool,
    pub depth_func: DepthFunc,
    pub depth_write: bool,
    pub colour: u8,
    pub blend: BlendPlan,
    pub logic: LogicOp,
    /// glColorMask as bytes of a little-endian `u32` (0xff = written).
    pub byte_mask: u32,
    /// The colour store is what the plain loops do with glColorMask.
    plain_colour: bool,
    pub stipple: Option<&'a [u32; 32]>,
}

impl<'a> OpsKernel<'a> {
    /// The operations of `fragment` that can change a pixel, given whether the depth test
    /// runs (`depth`, already false for GL_ALWAYS without writes), the depth mask, the colour
    /// mask and whether polygon stipple applies; `None` when no fragment can change anything.
    ///
    /// Removed because they provably give the same bytes: fog, blending and the logic op
    /// when no colour channel is written (fog leaves alpha alone, and only alpha feeds the
    /// alpha test); GL_NOOP (the destination stays); an alpha test every byte passes; a
    /// stencil test with GL_ALWAYS whose updates keep the value (write mask 0, or zpass KEEP
    /// and zfail KEEP or unreachable without a depth test, as GL runs zpass when the depth
    /// test is off).
    ///
    /// Inlined: the per-primitive span loop builds one, and a kernel returned through memory
    /// (its fields stored one by one, then copied with wide loads) waited for the stores.
    #[inline(always)]
    pub fn new(
        fragment: &'a FragmentPlan,
        depth: bool,
        depth_func: DepthFunc,
        depth_write: bool,
        color_mask: [bool; 4],
        stipple: bool,
    ) -> Option<OpsKernel<'a>> {
        let mut colour = if fragment.logic == Some(LogicOp::Noop) {
            COLOUR_DISCARD
        } else if fragment.logic.is_some() {
            COLOUR_LOGIC
        } else if let Some(b) = &fragment.blend {
            blend_class(b)
        } else {
            COLOUR_STORE
        };
        let any_colour = color_mask.iter().any(|&m| m);
        if !any_colour {
            colour = COLOUR_DISCARD;
        }
        let alpha = fragment.alpha.as_ref().map(AlphaRange::new);
        if alpha.is_some_and(AlphaRange::never) {
            return None;
        }
        let alpha = alpha.filter(|a| !a.always());
        let stencil = fragment.stencil.filter(|s| {
            let keeps = s.write_mask == 0
                || s.zpass == StencilOp::Keep
                    && (s.zfail == StencilOp::Keep || !depth || depth_func == DepthFunc::Always);
            !(s.func == CompareFunc::Always && keeps)
        });
        let stencil_writes = stencil.is_some_and(|s| s.write_mask != 0);
        if colour == COLOUR_DISCARD && !(depth && depth_write) && !stencil_writes {
            return None;
        }
        let byte_mask = u32::from_le_bytes(color_mask.map(|m| if m { 0xff } else { 0 }));
        Some(OpsKernel {
            fog: fragment.fog.filter(|_| colour != COLOUR_DISCARD),
            alpha,
            stencil,
            depth,
            depth_func,
            depth_write,
            colour,
            blend: fragment.blend.unwrap_or(BlendPlan {
                src_rgb: BlendFactor::One,
                dst_rgb: BlendFactor::Zero,
                src_alpha: BlendFactor::One,
                dst_alpha: BlendFactor::Zero,
                equation_rgb: FUNC_ADD,
                equation_alpha: FUNC_ADD,
                color: [0; 4],
            }),
            logic: fragment.logic.unwrap_or(LogicOp::Copy),
            byte_mask,
            plain_colour: colour == COLOUR_STORE || !any_colour,
            stipple: fragment.polygon_stipple.as_ref().filter(|_| stipple),
        })
    }

    /// Nothing beyond fog, the depth test and the colour-masked store.
    fn plain_but_fog(&self) -> bool {
        self.alpha.is_none()
            && self.stencil.is_none()
            && self.stipple.is_none()
            && self.plain_colour
    }

    /// Fog and nothing else beyond the depth test and the colour-masked store.
    pub fn is_fog_only(&self) -> bool {
        self.fog.is_some() && self.plain_but_fog()
    }

    /// Nothing beyond the depth test and the colour-masked store: the plain loops do it.
    pub fn is_plain(&self) -> bool {
        self.fog.is_none() && self.plain_but_fog()
    }

    /// The tail loop for this kernel.
    pub fn tail(&self) -> TailFn {
        match (self.alpha.is_some(), self.stencil.is_some(), self.depth) {
            (false, false, false) => tail_colour::<false, false, false>(self.colour),
            (false, false, true) => tail_colour::<false, false, true>(self.colour),
            (false, true, false) => tail_colour::<false, true, false>(self.colour),
            (false, true, true) => tail_colour::<false, true, true>(self.colour),
            (true, false, false) => tail_colour::<true, false, false>(self.colour),
            (true, false, true) => tail_colour::<true, false, true>(self.colour),
            (true, true, false) => tail_colour::<true, true, false>(self.colour),
            (true, true, true) => tail_colour::<true, true, true>(self.colour),
        }
    }
}

/// The const colour class of a blend plan.
fn blend_class(b: &BlendPlan) -> u8 {
    use BlendFactor::{One, OneMinusSrcAlpha, SrcAlpha};
    let add = b.equation_rgb == FUNC_ADD && b.equation_alpha == FUNC_ADD;
    let factors = (b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha);
    if add && factors == (SrcAlpha, OneMinusSrcAlpha, SrcAlpha, OneMinusSrcAlpha) {
        COLOUR_OVER
    } else if add && factors == (One, One, One, One) {
        COLOUR_ADD
    } else {
        COLOUR_BLEND
    }
}

/// Fragments per chunk of the specialised loop (colours and depths are evaluated a chunk at
/// a time before the tail runs over it).
pub const CHUNK: usize = 64;

/// The tail over `n` fragments starting at pixel `(x0, y)`: their colours and (when the
/// depth test runs) window depths, already converted.
pub type TailFn =
    fn(&mut FramebufferRows, &OpsKernel, usize, i32, usize, &[[u8; 4]; CHUNK], &[u32; CHUNK]);

fn tail_colour<const ALPHA: bool, const STENCIL: bool, const DEPTH: bool>(colour: u8) -> TailFn {
    match colour {
        COLOUR_DISCARD => tail::<ALPHA, STENCIL, DEPTH, COLOUR_DISCARD>,
        COLOUR_STORE => tail::<ALPHA, STENCIL, DEPTH, COLOUR_STORE>,
        COLOUR_OVER => tail::<ALPHA, STENCIL, DEPTH, COLOUR_OVER>,
        COLOUR_ADD => tail::<ALPHA, STENCIL, DEPTH, COLOUR_ADD>,
        COLOUR_LOGIC => tail::<ALPHA, STENCIL, DEPTH, COLOUR_LOGIC>,
        _ => tail::<ALPHA, STENCIL, DEPTH, COLOUR_BLEND>,
    }
}

/// The specialised tail: stipple, alpha test, stencil and depth tests with the stencil
/// updates, the colour operation and the colour-masked store, in the order and arithmetic of
/// the general loop's [`super::fragment_tail`]; what is off is compiled out.
#[allow(clippy::too_many_arguments)]
fn tail<const ALPHA: bool, const STENCIL: bool, const DEPTH: bool, const COLOUR: u8>(
    fb: &mut FramebufferRows,
    k: &OpsKernel,
    y: usize,
    x0: i32,
    n: usize,
    rgba: &[[u8; 4]; CHUNK],
    z: &[u32; CHUNK],
) {
    let n = n.min(CHUNK);
    let start = fb.index(x0 as usize, y);
    let stipple_row = k.stipple.map(|p| p[(fb.height - 1 - y) & 31]);
    let colour = &mut fb.color[start..start + n];
    let depth: &mut [u32] = if DEPTH {
        &mut fb.depth[start..start + n]
    } else {
        &mut []
    };
    let stencil: &mut [u8] = if STENCIL {
        &mut fb.stencil[start..start + n]
    } else {
        &mut []
    };
    let alpha = k.alpha.unwrap_or(AlphaRange::ALL);
    let st = k.stencil.unwrap_or(StencilPlan::KEEP);
    let mask = k.byte_mask;
    for i in 0..n {
        if let Some(bits) = stipple_row
            && (bits >> (31 - ((x0 as u32).wrapping_add(i as u32) & 31))) & 1 == 0
        {
            continue;
        }
        let src = rgba[i];
        if ALPHA && !alpha.passes(src[3]) {
            continue;
        }
        if STENCIL {
            let stored = stencil[i];
            if !stencil_passes(&st, stored) {
                stencil[i] = stencil_update(&st, st.fail, stored);
                continue;
            }
            let mut depth_ok = true;
            if DEPTH {
                depth_ok = depth_passes(k.depth_func, z[i], depth[i]);
                if depth_ok && k.depth_write {
                    depth[i] = z[i];
                }
            }
            let op = if depth_ok { st.zpass } else { st.zfail };
            stencil[i] = stencil_update(&st, op, stored);
            if !depth_ok {
                continue;
            }
        } else if DEPTH {
            if !depth_passes(k.depth_func, z[i], depth[i]) {
                continue;
            }
            if k.depth_write {
                depth[i] = z[i];
            }
        }
        if COLOUR == COLOUR_DISCARD {
            continue;
        }
        let dst = colour[i];
        let out = match COLOUR {
            COLOUR_STORE => src,
            COLOUR_OVER => {
                let (a, inv) = (src[3], 255 - src[3]);
                core::array::from_fn(|ch| mul8(src[ch], a).saturating_add(mul8(dst[ch], inv)))
            }
            COLOUR_ADD => core::array::from_fn(|ch| src[ch].saturating_add(dst[ch])),
            COLOUR_LOGIC => {
                logic32(k.logic, u32::from_le_bytes(src), u32::from_le_bytes(dst)).to_le_bytes()
            }
            _ => blend(&k.blend, src, dst),
        };
        let (out, dst) = (u32::from_le_bytes(out), u32::from_le_bytes(dst));
        colour[i] = ((out & mask) | (dst & !mask)).to_le_bytes();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logic32_is_logic_on_each_byte() {
        let ops = [
            LogicOp::Clear,
            LogicOp::And,
            LogicOp::AndReverse,
            LogicOp::Copy,
            LogicOp::AndInverted,
            LogicOp::Noop,
            LogicOp::Xor,
            LogicOp::Or,
            LogicOp::Nor,
            LogicOp::Equiv,
            LogicOp::Invert,
            LogicOp::OrReverse,
            LogicOp::CopyInverted,
            LogicOp::OrInverted,
            LogicOp::Nand,
            LogicOp::Set,
        ];
        for op in ops {
            for s in 0..=255u8 {
                for d in 0..=255u8 {
                    let word = logic32(op, u32::from_le_bytes([s, 0, 255, s]), u32::from(d) << 8);
                    let bytes = [
                        logic(op, s, 0),
                        logic(op, 0, d),
                        logic(op, 255, 0),
                        logic(op, s, 0),
                    ];
                    assert_eq!(word.to_le_bytes(), bytes, "{op:?} {s} {d}");
                }
            }
        }
    }

    #[test]
    fn alpha_range_is_the_compare_table() {
        use CompareFunc::*;
        let mut kinds = [0usize; 3];
        for func in [
            Never,
            Less,
            Equal,
            LessEqual,
            Greater,
            NotEqual,
            GreaterEqual,
            Always,
        ] {
            for reference in 0..=255u8 {
                let range = AlphaRange::new(&AlphaPlan { func, reference });
                let table: Vec<bool> = (0..=255u8)
                    .map(|a| compare(func, u32::from(a), u32::from(reference)))
                    .collect();
                for a in 0..=255u8 {
                    assert_eq!(
                        range.passes(a),
                        table[a as usize],
                        "{func:?} {reference} {a}"
                    );
                }
                assert_eq!(range.never(), table.iter().all(|&p| !p));
                assert_eq!(range.always(), table.iter().all(|&p| p));
                kinds[usize::from(range.never()) + 2 * usize::from(range.always())] += 1;
            }
        }
        // Never, Less 0 and Greater 255 pass nothing; Always, LessEqual 255, GreaterEqual 0
        // pass everything.
        assert_eq!(kinds, [8 * 256 - 256 - 256 - 4, 256 + 2, 256 + 2]);
    }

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
