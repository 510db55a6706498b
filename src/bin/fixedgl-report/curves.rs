//! Log-log line plots of the benchmark's scaling curves (ms per frame against triangles
//! and against pixels), side by side, drawn with the error plot's tiny font.

use image::{Rgb, RgbImage};

use crate::plot::{hline, put, text, text_width, vline};

/// One line of a panel.
pub struct Series {
    pub label: String,
    pub color: [u8; 3],
    /// (x, y) with both positive; drawn in the given order.
    pub points: Vec<(f64, f64)>,
}

/// One log-log chart.
pub struct Panel {
    pub title: String,
    pub xlabel: String,
    pub series: Vec<Series>,
}

const PW: i32 = 560;
const PH: i32 = 460;
const LEFT: i32 = 70;
const RIGHT: i32 = 20;
const TOP: i32 = 40;
const BOTTOM: i32 = 60;

fn decade(e: i32) -> String {
    match e {
        e if (0..=4).contains(&e) => 10u64.pow(e as u32).to_string(),
        -1 => "0.1".to_string(),
        -2 => "0.01".to_string(),
        -3 => "0.001".to_string(),
        e => format!("1E{e}"),
    }
}

/// Whole decades covering every value (at least one decade).
fn range(values: impl Iterator<Item = f64>) -> (i32, i32) {
    let (lo, hi) = values
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(v), h.max(v))
        });
    if !lo.is_finite() {
        return (0, 1);
    }
    let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
    (a, b.max(a + 1))
}

fn line(img: &mut RgbImage, (x0, y0): (i32, i32), (x1, y1): (i32, i32), c: Rgb<u8>) {
    let steps = (x1 - x0).abs().max((y1 - y0).abs()).max(1);
    for s in 0..=steps {
        let x = x0 + (x1 - x0) * s / steps;
        let y = y0 + (y1 - y0) * s / steps;
        for (dx, dy) in [(0, 0), (0, 1), (1, 0)] {
            put(img, x + dx, y + dy, c);
        }
    }
}

fn draw_panel(img: &mut RgbImage, ox: i32, p: &Panel) {
    let black = Rgb([0, 0, 0]);
    let grid = Rgb([225, 225, 225]);
    let (px0, px1) = (ox + LEFT, ox + PW - RIGHT);
    let (py0, py1) = (TOP, PH - BOTTOM);
    let pts = || p.series.iter().flat_map(|s| s.points.iter());
    let (xe0, xe1) = range(pts().map(|q| q.0));
    let (ye0, ye1) = range(pts().map(|q| q.1));
    let xmap = |x: f64| {
        px0 + ((x.log10() - xe0 as f64) / (xe1 - xe0) as f64 * (px1 - px0) as f64).round() as i32
    };
    let ymap = |y: f64| {
        py1 - ((y.log10() - ye0 as f64) / (ye1 - ye0) as f64 * (py1 - py0) as f64).round() as i32
    };
    for e in xe0..=xe1 {
        let x = xmap(10f64.powi(e));
        vline(img, x, py0, py1, grid, false);
        vline(img, x, py1, py1 + 5, black, false);
        let l = decade(e);
        text(img, x - text_width(&l, 2) / 2, py1 + 9, &l, 2, black);
    }
    for e in ye0..=ye1 {
        let y = ymap(10f64.powi(e));
        hline(img, px0, px1, y, grid, false);
        hline(img, px0 - 5, px0, y, black, false);
        let l = decade(e);
        text(img, px0 - 8 - text_width(&l, 2), y - 5, &l, 2, black);
    }
    hline(img, px0, px1, py1, black, false);
    vline(img, px0, py0, py1, black, false);
    text(
        img,
        ox + (PW - text_width(&p.title, 2)) / 2,
        12,
        &p.title,
        2,
        black,
    );
    text(
        img,
        (px0 + px1 - text_width(&p.xlabel, 2)) / 2,
        PH - 26,
        &p.xlabel,
        2,
        black,
    );
    text(img, ox + 4, py0 - 14, "MS/FRAME", 1, black);
    // A slope-1 guide (cost proportional to x) through the first series' last point.
    if let Some(&(x, y)) = p.series.first().and_then(|s| s.points.last()) {
        let gray = Rgb([150, 150, 150]);
        let x0 = 10f64.powi(xe0);
        let (a, b) = ((xmap(x0), ymap(y * x0 / x)), (xmap(x), ymap(y)));
        let steps = (b.0 - a.0).max(1);
        for i in (0..=steps).filter(|i| (i / 4) % 2 == 0) {
            let yy = a.1 + (b.1 - a.1) * i / steps;
            if (py0..=py1).contains(&yy) {
                put(img, a.0 + i, yy, gray);
            }
        }
        let l = "DASHED: SLOPE 1 (LINEAR)";
        text(img, px1 - text_width(l, 1) - 4, py1 - 12, l, 1, gray);
    }
    for (k, s) in p.series.iter().enumerate() {
        let c = Rgb(s.color);
        let mapped: Vec<(i32, i32)> = s
            .points
            .iter()
            .filter(|q| q.0 > 0.0 && q.1 > 0.0 && q.0.is_finite() && q.1.is_finite())
            .map(|q| (xmap(q.0), ymap(q.1)))
            .collect();
        for w in mapped.windows(2) {
            line(img, w[0], w[1], c);
        }
        for &(x, y) in &mapped {
            for d in -3..=3 {
                put(img, x + d, y, c);
                put(img, x, y + d, c);
            }
        }
        let ly = py0 + 6 + 12 * k as i32;
        hline(img, px0 + 8, px0 + 24, ly + 2, c, false);
        hline(img, px0 + 8, px0 + 24, ly + 3, c, false);
        text(img, px0 + 30, ly, &s.label, 1, black);
    }
}

/// The panels side by side.
pub fn draw(panels: &[Panel]) -> RgbImage {
    let n = panels.len().max(1) as i32;
    let mut img = RgbImage::from_pixel((PW * n) as u32, PH as u32, Rgb([255, 255, 255]));
    for (i, p) in panels.iter().enumerate() {
        draw_panel(&mut img, PW * i as i32, p);
    }
    img
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn draws_lines_in_series_colours() {
        let p = Panel {
            title: "T".to_string(),
            xlabel: "X".to_string(),
            series: vec![Series {
                label: "A".to_string(),
                color: [10, 200, 30],
                points: vec![(1000.0, 1.0), (1.0e6, 100.0)],
            }],
        };
        let img = draw(&[
            p,
            Panel {
                title: "U".to_string(),
                xlabel: "Y".to_string(),
                series: vec![],
            },
        ]);
        assert_eq!(img.dimensions(), (2 * PW as u32, PH as u32));
        let coloured = img.pixels().filter(|px| px.0 == [10, 200, 30]).count();
        assert!(
            coloured > 300,
            "the line and markers are drawn: {coloured} px"
        );
    }

    #[test]
    fn ranges_cover_whole_decades() {
        assert_eq!(range([0.3, 45.0].into_iter()), (-1, 2));
        assert_eq!(range([1000.0].into_iter()), (3, 4));
        assert_eq!(range(std::iter::empty()), (0, 1));
    }
}
