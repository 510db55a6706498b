//! The error-versus-time scatter plot, drawn by hand with a tiny 3x5 font.

use image::{Rgb, RgbImage};

/// One point of the plot.
pub struct Point {
    /// Scene index, printed next to the point.
    pub index: usize,
    /// fixedgl/llvmpipe time ratio (x, log scale).
    pub ratio: f64,
    /// gt1_pct of fixedgl (linked) against llvmpipe (y, log scale; 0 goes to the "0" band).
    pub gt1_linked: Option<f64>,
    /// gt1_pct of fixedgl through LD_PRELOAD.
    pub gt1_preload: Option<f64>,
    pub pass: bool,
}

const W: u32 = 800;
const H: u32 = 560;
const LEFT: i32 = 80;
const RIGHT: i32 = 30;
const TOP: i32 = 40;
const BOTTOM: i32 = 70;
/// y decades shown: 1e-4 .. 1e2 percent; values of 0 are drawn in a band below.
const Y_MIN_EXP: i32 = -4;
const Y_MAX_EXP: i32 = 2;
const ZERO_BAND: i32 = 30;

fn glyph(c: char) -> [u8; 5] {
    match c.to_ascii_uppercase() {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        'A' => [2, 5, 7, 5, 5],
        'B' => [6, 5, 6, 5, 6],
        'C' => [3, 4, 4, 4, 3],
        'D' => [6, 5, 5, 5, 6],
        'E' => [7, 4, 6, 4, 7],
        'F' => [7, 4, 6, 4, 4],
        'G' => [3, 4, 5, 5, 3],
        'H' => [5, 5, 7, 5, 5],
        'I' => [7, 2, 2, 2, 7],
        'J' => [1, 1, 1, 5, 2],
        'K' => [5, 5, 6, 5, 5],
        'L' => [4, 4, 4, 4, 7],
        'M' => [5, 7, 7, 5, 5],
        'N' => [6, 5, 5, 5, 5],
        'O' => [2, 5, 5, 5, 2],
        'P' => [6, 5, 6, 4, 4],
        'Q' => [2, 5, 5, 6, 3],
        'R' => [6, 5, 6, 5, 5],
        'S' => [3, 4, 2, 1, 6],
        'T' => [7, 2, 2, 2, 2],
        'U' => [5, 5, 5, 5, 7],
        'V' => [5, 5, 5, 5, 2],
        'W' => [5, 5, 7, 7, 5],
        'X' => [5, 5, 2, 5, 5],
        'Y' => [5, 5, 2, 2, 2],
        'Z' => [7, 1, 2, 4, 7],
        '.' => [0, 0, 0, 0, 2],
        '-' => [0, 0, 7, 0, 0],
        '/' => [1, 1, 2, 4, 4],
        '(' => [2, 4, 4, 4, 2],
        ')' => [2, 1, 1, 1, 2],
        '=' => [0, 7, 0, 7, 0],
        ':' => [0, 2, 0, 2, 0],
        '_' => [0, 0, 0, 0, 7],
        '%' => [5, 1, 2, 4, 5],
        '+' => [0, 2, 7, 2, 0],
        _ => [0, 0, 0, 0, 0],
    }
}

pub fn put(img: &mut RgbImage, x: i32, y: i32, c: Rgb<u8>) {
    if x >= 0 && y >= 0 && (x as u32) < img.width() && (y as u32) < img.height() {
        img.put_pixel(x as u32, y as u32, c);
    }
}

/// Width in pixels of `s` drawn at `scale`.
pub fn text_width(s: &str, scale: i32) -> i32 {
    s.chars().count() as i32 * 4 * scale - scale
}

/// Draws `s` with its top-left corner at (x, y).
pub fn text(img: &mut RgbImage, x: i32, y: i32, s: &str, scale: i32, c: Rgb<u8>) {
    for (i, ch) in s.chars().enumerate() {
        let g = glyph(ch);
        let ox = x + i as i32 * 4 * scale;
        for (row, bits) in g.iter().enumerate() {
            for col in 0..3 {
                if bits & (4 >> col) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            put(img, ox + col * scale + dx, y + row as i32 * scale + dy, c);
                        }
                    }
                }
            }
        }
    }
}

pub fn hline(img: &mut RgbImage, x0: i32, x1: i32, y: i32, c: Rgb<u8>, dash: bool) {
    for x in x0.min(x1)..=x0.max(x1) {
        if !dash || (x / 4) % 2 == 0 {
            put(img, x, y, c);
        }
    }
}

pub fn vline(img: &mut RgbImage, x: i32, y0: i32, y1: i32, c: Rgb<u8>, dash: bool) {
    for y in y0.min(y1)..=y0.max(y1) {
        if !dash || (y / 4) % 2 == 0 {
            put(img, x, y, c);
        }
    }
}

fn decade_label(e: i32) -> String {
    match e {
        e if e >= 0 => format!("{}", 10u64.pow(e as u32)),
        -1 => "0.1".to_string(),
        -2 => "0.01".to_string(),
        e => format!("1E{e}"),
    }
}

/// Draws the plot. `budget` is drawn as a dashed horizontal line.
pub fn draw(points: &[Point], budget: f64) -> RgbImage {
    let white = Rgb([255, 255, 255]);
    let black = Rgb([0, 0, 0]);
    let grid = Rgb([225, 225, 225]);
    let mut img = RgbImage::from_pixel(W, H, white);
    let (px0, px1) = (LEFT, W as i32 - RIGHT);
    let (py0, py1) = (TOP, H as i32 - BOTTOM - ZERO_BAND); // py1: bottom of log area

    // x range in decades, covering every ratio and at least 0.1 .. 10.
    let ratios: Vec<f64> = points
        .iter()
        .map(|p| p.ratio)
        .filter(|r| *r > 0.0 && r.is_finite())
        .collect();
    let lo = ratios.iter().cloned().fold(1.0f64, f64::min).min(0.1);
    let hi = ratios.iter().cloned().fold(1.0f64, f64::max).max(10.0);
    let (xe0, xe1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    let xmap = |r: f64| -> i32 {
        let t = (r.log10() - xe0 as f64) / (xe1 - xe0) as f64;
        px0 + (t * (px1 - px0) as f64).round() as i32
    };
    let ymap = |v: f64| -> i32 {
        if v <= 0.0 {
            return py1 + ZERO_BAND / 2 + 4;
        }
        let l = v.log10().clamp(Y_MIN_EXP as f64, Y_MAX_EXP as f64);
        let t = (l - Y_MIN_EXP as f64) / (Y_MAX_EXP - Y_MIN_EXP) as f64;
        py1 - (t * (py1 - py0) as f64).round() as i32
    };

    // grid, ticks, labels
    for e in xe0..=xe1 {
        let x = xmap(10f64.powi(e));
        vline(&mut img, x, py0, py1 + ZERO_BAND, grid, false);
        vline(
            &mut img,
            x,
            py1 + ZERO_BAND,
            py1 + ZERO_BAND + 5,
            black,
            false,
        );
        let l = decade_label(e);
        text(
            &mut img,
            x - text_width(&l, 2) / 2,
            py1 + ZERO_BAND + 9,
            &l,
            2,
            black,
        );
        if e < xe1 {
            for k in 2..10 {
                let xm = xmap(k as f64 * 10f64.powi(e));
                vline(
                    &mut img,
                    xm,
                    py1 + ZERO_BAND,
                    py1 + ZERO_BAND + 2,
                    black,
                    false,
                );
            }
        }
    }
    for e in Y_MIN_EXP..=Y_MAX_EXP {
        let y = ymap(10f64.powi(e));
        hline(&mut img, px0, px1, y, grid, false);
        hline(&mut img, px0 - 5, px0, y, black, false);
        let l = decade_label(e);
        text(&mut img, px0 - 8 - text_width(&l, 2), y - 5, &l, 2, black);
    }
    // zero band
    let yz = ymap(0.0);
    hline(&mut img, px0, px1, py1 + 4, Rgb([180, 180, 180]), true);
    text(
        &mut img,
        px0 - 8 - text_width("0", 2),
        yz - 5,
        "0",
        2,
        black,
    );
    // x = 1 marker
    vline(
        &mut img,
        xmap(1.0),
        py0,
        py1 + ZERO_BAND,
        Rgb([150, 150, 150]),
        true,
    );
    // budget line
    if budget > 0.0 {
        let yb = ymap(budget);
        hline(&mut img, px0, px1, yb, Rgb([220, 60, 60]), true);
        text(
            &mut img,
            px1 - text_width("BUDGET", 1) - 2,
            yb - 7,
            "BUDGET",
            1,
            Rgb([220, 60, 60]),
        );
    }
    // axes
    hline(&mut img, px0, px1, py1 + ZERO_BAND, black, false);
    vline(&mut img, px0, py0, py1 + ZERO_BAND, black, false);
    // titles
    let title = "GT1 PCT (PIXELS OFF BY MORE THAN 1) VS TIME RATIO";
    text(
        &mut img,
        (W as i32 - text_width(title, 2)) / 2,
        12,
        title,
        2,
        black,
    );
    let xt = "TIME RATIO FIXEDGL/LLVMPIPE";
    text(
        &mut img,
        (px0 + px1 - text_width(xt, 2)) / 2,
        H as i32 - 24,
        xt,
        2,
        black,
    );
    text(&mut img, 4, py0 - 14, "GT1 %", 2, black);
    // legend
    let lx = px0 + 10;
    dot(&mut img, lx, py0 + 8, Rgb([0, 150, 0]));
    text(&mut img, lx + 8, py0 + 5, "LINKED PASS", 1, black);
    dot(&mut img, lx + 70, py0 + 8, Rgb([210, 0, 0]));
    text(&mut img, lx + 78, py0 + 5, "LINKED FAIL", 1, black);
    square(&mut img, lx + 140, py0 + 8, Rgb([0, 80, 230]));
    text(&mut img, lx + 148, py0 + 5, "LD_PRELOAD", 1, black);

    let mut placed: Vec<(i32, i32, i32, i32)> = Vec::new();
    let mut labels: Vec<(i32, i32, String)> = Vec::new();
    for p in points {
        if p.ratio <= 0.0 || !p.ratio.is_finite() {
            continue;
        }
        let x = xmap(p.ratio);
        if let Some(v) = p.gt1_preload {
            square(&mut img, x, ymap(v), Rgb([0, 80, 230]));
        }
        if let Some(v) = p.gt1_linked {
            let y = ymap(v);
            dot(
                &mut img,
                x,
                y,
                if p.pass {
                    Rgb([0, 150, 0])
                } else {
                    Rgb([210, 0, 0])
                },
            );
            // place the index label where it overlaps no earlier label, if possible
            let label = p.index.to_string();
            let w = text_width(&label, 2);
            let mut best = (x + 5, y - 11);
            'search: for ring in 0..4 {
                let dy = 11 * ring;
                for (ox, oy) in [
                    (5, -11 - dy),
                    (5, 2 + dy),
                    (-5 - w, -11 - dy),
                    (-5 - w, 2 + dy),
                ] {
                    let (lx, ly) = (x + ox, y + oy);
                    let r = (lx - 1, ly - 1, lx + w + 1, ly + 11);
                    if !placed
                        .iter()
                        .any(|q| r.0 < q.2 && q.0 < r.2 && r.1 < q.3 && q.1 < r.3)
                    {
                        best = (lx, ly);
                        break 'search;
                    }
                }
            }
            placed.push((best.0 - 1, best.1 - 1, best.0 + w + 1, best.1 + 11));
            labels.push((best.0, best.1, label));
        }
    }
    for (lx, ly, label) in labels {
        text(&mut img, lx, ly, &label, 2, black);
    }
    img
}

fn dot(img: &mut RgbImage, cx: i32, cy: i32, c: Rgb<u8>) {
    for dy in -3i32..=3 {
        for dx in -3i32..=3 {
            if dx * dx + dy * dy <= 10 {
                put(img, cx + dx, cy + dy, c);
            }
        }
    }
}

fn square(img: &mut RgbImage, cx: i32, cy: i32, c: Rgb<u8>) {
    for d in -4i32..=4 {
        put(img, cx + d, cy - 4, c);
        put(img, cx + d, cy + 4, c);
        put(img, cx - 4, cy + d, c);
        put(img, cx + 4, cy + d, c);
    }
}
