//! An exact reference for shading studies: the GL 1.x lighting equation (and a Torrance-Sparrow
//! specular term) evaluated in double precision, and an analytic ray caster that applies it at
//! every pixel of the true surface of spheres, rectangles and tori.
//!
//! Nothing here shares code with the f32 rendering path ([`crate::pipeline`], [`crate::raster`]);
//! that independence is the point: the images from [`raycast::render`] are the ground truth that
//! flat, Gouraud and Phong shading of tessellated geometry are measured against. The only link is
//! the optional conversion from [`crate::state::LightingState`] in [`lighting`].
//!
//! Conventions follow GL and OSMesa so that a reference image and a rendered image can be compared
//! pixel by pixel: eye space with the viewer at the origin looking down −z, window coordinates with
//! pixel centres at (i + 0.5, j + 0.5), row 0 at the bottom, and colours converted to 8 bits by
//! clamping to [0, 1] and rounding `c · 255` half to even.

pub mod lighting;
pub mod raycast;
