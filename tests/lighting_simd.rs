//! The vector lighting loop against the scalar one, bit for bit (colours compared as f32 bits)
//! over many random lighting states: every light type, 1-8 lights, local viewer, two-sided,
//! separate specular, colour material, glMaterial changes inside the batch, shininess and spot
//! exponents from 0 to 128 and beyond, NaN/inf/denormal inputs, degenerate normals and batch
//! lengths 1..40 (so every tail length is padded), at eight lanes (AVX2) and at sixteen
//! (AVX-512, where the host has it).

mod random_lighting;

use fixedgl::enums::*;
use fixedgl::pipeline::lighting::{light_vertices_lanes, light_vertices_with, simd_available};
use fixedgl::pipeline::{ClipVertex, ObjVertex};
use fixedgl::state::State;
use fixedgl::state::lighting::MaterialChange;
use random_lighting::{Rng, random_changes, random_state, random_vertices};

fn bits(out: &[ClipVertex]) -> Vec<[u32; 16]> {
    out.iter()
        .map(|o| {
            let mut b = [0u32; 16];
            for side in 0..2 {
                for c in 0..4 {
                    b[side * 4 + c] = o.color[side][c].to_bits();
                    b[8 + side * 4 + c] = o.specular[side][c].to_bits();
                }
            }
            b
        })
        .collect()
}

/// The vector loop as chosen for the host, and at eight and sixteen lanes for any length
/// (sixteen only where the host has AVX-512), against the scalar loop.
fn compare(state: &State, vertices: &[ObjVertex], changes: &[MaterialChange], what: &str) {
    let mut scalar = vec![ClipVertex::default(); vertices.len()];
    light_vertices_with(state, vertices, changes, &mut scalar, false);
    let s = bits(&scalar);
    for width in ["chosen", "eight lanes", "sixteen lanes"] {
        let mut vector = vec![ClipVertex::default(); vertices.len()];
        match width {
            "chosen" => light_vertices_with(state, vertices, changes, &mut vector, true),
            w => light_vertices_lanes(state, vertices, changes, &mut vector, w == "sixteen lanes"),
        }
        let v = bits(&vector);
        for (i, (a, b)) in v.iter().zip(&s).enumerate() {
            assert_eq!(
                a,
                b,
                "{what} ({width}): vertex {i} of {}: vector {:?} scalar {:?}\nvertex {:?}\nlighting {:#?}\nchanges {changes:?}",
                vertices.len(),
                vector[i],
                scalar[i],
                vertices[i],
                state.lighting
            );
        }
    }
}

#[test]
fn vector_lighting_equals_scalar_lighting() {
    if !simd_available() {
        eprintln!("no AVX2 (or FIXEDGL_SIMD=0): the vector loop is not used on this host");
    }
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for round in 0..3000 {
        let extreme = [0.0, 0.02, 0.2][round % 3];
        let state = random_state(&mut rng, extreme);
        let n = 1 + (rng.next() % 40) as usize;
        let vertices = random_vertices(&mut rng, n, extreme);
        let changes = random_changes(&mut rng, n, extreme);
        compare(&state, &vertices, &changes, &format!("round {round}"));
    }
}

#[test]
fn every_tail_length_is_exact() {
    let mut rng = Rng(77);
    let state = random_state(&mut rng, 0.0);
    let vertices = random_vertices(&mut rng, 40, 0.0);
    for n in 1..=40 {
        compare(&state, &vertices[..n], &[], &format!("length {n}"));
    }
}

#[test]
fn long_batches_with_colour_material_are_exact() {
    let mut rng = Rng(99);
    for round in 0..40 {
        let mut state = random_state(&mut rng, 0.0);
        state.lighting.color_material.enabled = true;
        state.lighting.color_material.mode = GL_AMBIENT_AND_DIFFUSE;
        let vertices = random_vertices(&mut rng, 300, 0.01);
        compare(&state, &vertices, &[], &format!("colour material {round}"));
    }
}

/// glMaterial at every vertex (and some vertices with several calls), so that each lane of a
/// vector chunk has its own material, with and without colour material in every mode: the
/// untracked ambient and emission then differ per lane too.
#[test]
fn a_material_change_at_every_vertex_is_exact() {
    use fixedgl::state::lighting::{
        MATERIAL_AMBIENT, MATERIAL_DIFFUSE, MATERIAL_EMISSION, MATERIAL_SHININESS,
        MATERIAL_SPECULAR,
    };
    let modes = [
        GL_AMBIENT,
        GL_DIFFUSE,
        GL_SPECULAR,
        GL_EMISSION,
        GL_AMBIENT_AND_DIFFUSE,
    ];
    let bits = [
        MATERIAL_AMBIENT,
        MATERIAL_DIFFUSE,
        MATERIAL_SPECULAR,
        MATERIAL_EMISSION,
        MATERIAL_SHININESS,
    ];
    let mut rng = Rng(0xa11_1a4e);
    for round in 0..300 {
        let mut state = random_state(&mut rng, 0.0);
        state.lighting.color_material.enabled = round % 2 == 1;
        state.lighting.color_material.mode = modes[round / 2 % modes.len()];
        let n = 1 + (rng.next() % 60) as usize;
        let vertices = random_vertices(&mut rng, n, 0.01);
        let mut changes = Vec::new();
        for vertex in 0..n as u32 {
            for _ in 0..1 + rng.next() % 2 {
                let bit = rng.pick(&bits);
                let values = if bit == MATERIAL_SHININESS {
                    [rng.range(0.0, 128.0), 0.0, 0.0, 0.0]
                } else {
                    rng.color(1.0, 0.01)
                };
                changes.push(MaterialChange {
                    vertex,
                    mask: rng.pick(&[[bit, 0], [0, bit], [bit, bit]]),
                    values,
                });
            }
        }
        compare(
            &state,
            &vertices,
            &changes,
            &format!("every vertex {round}"),
        );
    }
}
