//! The spec's integer-to-float conversions for colours and normals (GL 2.1 table 2.9), in
//! the exact float arithmetic Mesa uses, so that integer colours give Mesa's bytes.

/// GLubyte c → c / 255.
#[inline]
pub fn ubyte_to_float(c: u8) -> f32 {
    c as f32 / 255.0
}

/// GLbyte c → (2c + 1) / 255.
#[inline]
pub fn byte_to_float(c: i8) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 255.0)
}

/// GLushort c → c / 65535.
#[inline]
pub fn ushort_to_float(c: u16) -> f32 {
    c as f32 * (1.0 / 65535.0)
}

/// GLshort c → (2c + 1) / 65535.
#[inline]
pub fn short_to_float(c: i16) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 65535.0)
}

/// GLuint c → c / (2^32 - 1), in double.
#[inline]
pub fn uint_to_float(c: u32) -> f32 {
    (c as f64 * (1.0 / 4294967295.0)) as f32
}

/// GLint c → (2c + 1) / (2^32 - 2): Mesa's form, the sum in float, the product in double.
#[inline]
pub fn int_to_float(c: i32) -> f32 {
    ((2.0f32 * c as f32 + 1.0) as f64 * (1.0 / 4294967294.0)) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes_map_to_the_unit_range() {
        assert_eq!(ubyte_to_float(255), 1.0);
        assert_eq!(ubyte_to_float(0), 0.0);
        assert_eq!(byte_to_float(127), 1.0);
        assert_eq!(byte_to_float(-128), -1.0);
        assert_eq!(ushort_to_float(65535), 1.0);
        assert_eq!(short_to_float(32767), 1.0);
        assert_eq!(short_to_float(-32768), -1.0);
        assert_eq!(uint_to_float(u32::MAX), 1.0);
        assert_eq!(int_to_float(i32::MAX), 1.0);
        assert_eq!(int_to_float(i32::MIN), -1.0);
    }
}
