//! Images (PAM input, PNG output) and error metrics.

use std::fs;
use std::path::Path;

/// An RGBA8 image with rows stored top row first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Img {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

/// Reads the binary PAM (P7, DEPTH 4, MAXVAL 255) written by `c_tests/scene.h`.
pub fn read_pam(path: &Path) -> Result<Img, String> {
    let data = fs::read(path).map_err(|e| format!("read {}: {e}", path.display()))?;
    let marker = b"ENDHDR\n";
    let end = data
        .windows(marker.len())
        .position(|w| w == marker)
        .ok_or_else(|| "no ENDHDR".to_string())?;
    let header = std::str::from_utf8(&data[..end]).map_err(|_| "header not text".to_string())?;
    let mut lines = header.lines();
    if lines.next() != Some("P7") {
        return Err("not a P7 file".to_string());
    }
    let (mut w, mut h, mut depth, mut maxval) = (0u32, 0u32, 0u32, 0u32);
    for line in lines {
        let mut it = line.split_whitespace();
        let key = it.next().unwrap_or("");
        let val = it.next().unwrap_or("");
        match key {
            "WIDTH" => w = val.parse().map_err(|_| "bad WIDTH")?,
            "HEIGHT" => h = val.parse().map_err(|_| "bad HEIGHT")?,
            "DEPTH" => depth = val.parse().map_err(|_| "bad DEPTH")?,
            "MAXVAL" => maxval = val.parse().map_err(|_| "bad MAXVAL")?,
            _ => {}
        }
    }
    if depth != 4 || maxval != 255 || w == 0 || h == 0 {
        return Err(format!(
            "unsupported PAM: {w}x{h} depth {depth} maxval {maxval}"
        ));
    }
    let body = &data[end + marker.len()..];
    let need = w as usize * h as usize * 4;
    if body.len() != need {
        return Err(format!(
            "PAM body has {} bytes, expected {need}",
            body.len()
        ));
    }
    Ok(Img {
        width: w,
        height: h,
        rgba: body.to_vec(),
    })
}

/// Saves the RGB channels as PNG (alpha is dropped so the picture is viewable;
/// it still takes part in every metric).
pub fn save_png_rgb(img: &Img, path: &Path) -> Result<(), String> {
    let rgb: Vec<u8> = img
        .rgba
        .chunks_exact(4)
        .flat_map(|p| [p[0], p[1], p[2]])
        .collect();
    let buf = image::RgbImage::from_raw(img.width, img.height, rgb)
        .ok_or_else(|| "image buffer size".to_string())?;
    buf.save(path)
        .map_err(|e| format!("save {}: {e}", path.display()))
}

/// Error metrics of `test` against `reference`, over all four channels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metrics {
    pub max_diff: u8,
    pub mean_diff: f64,
    pub identical_pct: f64,
    pub gt1_pct: f64,
    /// PSNR in dB over all channel values, peak 255; infinite when identical.
    pub psnr_db: f64,
}

pub fn compare(reference: &Img, test: &Img) -> Result<Metrics, String> {
    if reference.width != test.width || reference.height != test.height {
        return Err(format!(
            "size_mismatch_{}x{}_vs_{}x{}",
            test.width, test.height, reference.width, reference.height
        ));
    }
    let npx = (reference.width as u64 * reference.height as u64) as f64;
    let (mut max, mut sum, mut sq, mut ident, mut gt1) = (0u8, 0u64, 0u64, 0u64, 0u64);
    for (a, b) in reference
        .rgba
        .chunks_exact(4)
        .zip(test.rgba.chunks_exact(4))
    {
        let mut pmax = 0u8;
        for c in 0..4 {
            let d = a[c].abs_diff(b[c]);
            pmax = pmax.max(d);
            sum += d as u64;
            sq += (d as u64) * (d as u64);
        }
        max = max.max(pmax);
        if pmax == 0 {
            ident += 1;
        }
        if pmax > 1 {
            gt1 += 1;
        }
    }
    let nch = npx * 4.0;
    let mse = sq as f64 / nch;
    let psnr = if sq == 0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    };
    Ok(Metrics {
        max_diff: max,
        mean_diff: sum as f64 / nch,
        identical_pct: 100.0 * ident as f64 / npx,
        gt1_pct: 100.0 * gt1 as f64 / npx,
        psnr_db: psnr,
    })
}

/// Amplified difference picture: where both agree, a faint grey ghost of the
/// reference (so a viewer can orient); off by exactly 1 in some channel: blue;
/// off by more: red rising to yellow as the largest channel difference grows
/// (yellow from 32 on).
pub fn diff_image(reference: &Img, test: &Img) -> Option<Img> {
    if reference.width != test.width || reference.height != test.height {
        return None;
    }
    let mut out = Vec::with_capacity(reference.rgba.len());
    for (a, b) in reference
        .rgba
        .chunks_exact(4)
        .zip(test.rgba.chunks_exact(4))
    {
        let d = (0..4).map(|c| a[c].abs_diff(b[c])).max().unwrap_or(0);
        let px = match d {
            0 => {
                let lum = (a[0] as u32 * 3 + a[1] as u32 * 6 + a[2] as u32) / 10;
                let g = (lum / 7) as u8;
                [g, g, g, 255]
            }
            1 => [40, 90, 255, 255],
            _ => [255, (d as u32 * 8).min(255) as u8, 0, 255],
        };
        out.extend_from_slice(&px);
    }
    Some(Img {
        width: reference.width,
        height: reference.height,
        rgba: out,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_basic() {
        let a = Img {
            width: 2,
            height: 1,
            rgba: vec![10, 10, 10, 255, 0, 0, 0, 255],
        };
        let mut b = a.clone();
        let m = compare(&a, &b).unwrap();
        assert_eq!(m.max_diff, 0);
        assert!(m.psnr_db.is_infinite());
        assert_eq!(m.identical_pct, 100.0);
        b.rgba[4] = 3;
        let m = compare(&a, &b).unwrap();
        assert_eq!(m.max_diff, 3);
        assert_eq!(m.gt1_pct, 50.0);
        assert_eq!(m.identical_pct, 50.0);
        assert!((m.mean_diff - 3.0 / 8.0).abs() < 1e-12);
    }
}
