//! The vertex stage split over 1, 2, 3 or 4 threads gives the same bytes (clip positions,
//! colours, outcodes, window positions, fog coordinates) as one thread, with the vector loops
//! on and off (and the vector stage gives the scalar stage's bytes): random lit and unlit batches with glMaterial calls between vertices (which each
//! part must pick up from the right vertex), colour material, fog and user clip planes. The
//! work threshold is set to zero so that small batches take the threaded path too.

mod random_lighting;

use fixedgl::pipeline::{ClipVertex, ObjVertex, Scratch, StageOptions, vertex_stage};
use fixedgl::raster::WindowVertex;
use fixedgl::state::lighting::MaterialChange;
use fixedgl::state::{State, matrix};
use glam::Mat4;
use random_lighting::{Rng, random_changes, random_state, random_vertices};

fn clip_bits(v: &ClipVertex) -> Vec<u32> {
    let mut b: Vec<u32> = v.clip.iter().map(|x| x.to_bits()).collect();
    for side in 0..2 {
        b.extend(v.color[side].iter().map(|x| x.to_bits()));
        b.extend(v.specular[side].iter().map(|x| x.to_bits()));
    }
    b
}

fn window_bits(v: &WindowVertex) -> Vec<u32> {
    let mut b: Vec<u32> = [v.x, v.y, v.z, v.inv_w, v.fog]
        .iter()
        .map(|x| x.to_bits())
        .collect();
    for side in 0..2 {
        b.extend(v.color[side].iter().map(|x| x.to_bits()));
        b.extend(v.specular[side].iter().map(|x| x.to_bits()));
    }
    b
}

/// Everything the stage wrote: the outcodes' OR, outcodes, clip and window vertices as bits.
type Output = (u16, Vec<u16>, Vec<Vec<u32>>, Vec<Vec<u32>>);

/// Everything the stage wrote, as bits.
fn run(
    state: &State,
    vertices: &[ObjVertex],
    changes: &[MaterialChange],
    threads: usize,
    simd: bool,
) -> Output {
    let mut scratch = Scratch::default();
    let options = StageOptions {
        threads,
        min_work: 0,
        simd,
    };
    let any = vertex_stage(state, vertices, changes, 64, options, &mut scratch);
    (
        any,
        scratch.outcodes().to_vec(),
        scratch.clip_vertices().iter().map(clip_bits).collect(),
        scratch.window_vertices().iter().map(window_bits).collect(),
    )
}

/// `a == b` except that a NaN's sign may differ (which operand's sign a NaN product keeps
/// depends on the operand order LLVM picks for a scalar multiply; such vertices are clipped).
fn same_but_nan_signs(a: &Output, b: &Output) -> bool {
    let canonical = |bits: &Vec<Vec<u32>>| -> Vec<Vec<u32>> {
        bits.iter()
            .map(|v| {
                v.iter()
                    .map(|&x| {
                        if f32::from_bits(x).is_nan() {
                            0x7fc0_0000
                        } else {
                            x
                        }
                    })
                    .collect()
            })
            .collect()
    };
    a.0 == b.0
        && a.1 == b.1
        && canonical(&a.2) == canonical(&b.2)
        && canonical(&a.3) == canonical(&b.3)
}

/// A random state from the lighting tests, sometimes unlit, with a projection that puts some
/// vertices outside, and sometimes fog and a user clip plane.
fn stage_state(rng: &mut Rng, extreme: f32) -> State {
    let mut state = random_state(rng, extreme);
    state.viewport.width = 64;
    state.viewport.height = 48;
    state.lighting.enabled = !rng.chance(0.2);
    *state.matrices.projection.top_mut() = match rng.next() % 3 {
        0 => Mat4::IDENTITY,
        1 => matrix::ortho(-2.0, 2.0, -1.5, 1.5, 0.5, 10.0),
        _ => matrix::frustum(-0.6, 0.6, -0.4, 0.5, 1.0, 8.0),
    };
    state.caps.fog = rng.chance(0.4);
    if rng.chance(0.3) {
        state.fragment.clip_enabled = 1;
        state.fragment.clip_planes[0] = [0.3, -1.0, 0.2, 0.4];
    }
    state
}

#[test]
fn any_thread_count_gives_the_one_thread_bytes() {
    let mut rng = Rng(0x7e57_0f7a_11ed_0001);
    let mut split_with_changes = 0;
    for round in 0..120 {
        let extreme = [0.0, 0.01, 0.1][round % 3];
        let state = stage_state(&mut rng, extreme);
        let n = match round % 4 {
            0 => 1 + (rng.next() % 40) as usize,
            1 => 100 + (rng.next() % 300) as usize,
            _ => 1000 + (rng.next() % 3000) as usize,
        };
        let vertices = random_vertices(&mut rng, n, extreme);
        let mut changes = random_changes(&mut rng, n, extreme);
        if round % 2 == 0 && changes.is_empty() {
            changes = random_changes(&mut rng, n, extreme);
        }
        if !changes.is_empty() && n > 16 {
            split_with_changes += 1;
        }
        let scalar = run(&state, &vertices, &changes, 1, false);
        let vector = run(&state, &vertices, &changes, 1, true);
        assert!(
            same_but_nan_signs(&scalar, &vector),
            "round {round}: vector and scalar stages differ"
        );
        for simd in [true, false] {
            let one = run(&state, &vertices, &changes, 1, simd);
            assert_eq!(one.2.len(), n);
            for threads in 2..=4 {
                let many = run(&state, &vertices, &changes, threads, simd);
                assert!(
                    one == many,
                    "round {round}: {n} vertices, {threads} threads, simd {simd}, {} changes",
                    changes.len()
                );
            }
        }
    }
    assert!(
        split_with_changes > 10,
        "too few batches with glMaterial calls"
    );
}

#[test]
fn glmaterial_calls_apply_from_their_vertex_in_every_part() {
    // One diffuse change per 8 vertices over a 200-vertex batch: with 3 threads the parts
    // start at vertices 72 and 144, in the middle of runs.
    let mut rng = Rng(42);
    let mut state = random_state(&mut rng, 0.0);
    state.lighting.enabled = true;
    let vertices = random_vertices(&mut rng, 200, 0.0);
    let changes: Vec<MaterialChange> = (0..25)
        .map(|k| MaterialChange {
            vertex: 8 * k + 3,
            mask: [fixedgl::state::lighting::MATERIAL_DIFFUSE; 2],
            values: [0.04 * k as f32, 1.0 - 0.03 * k as f32, 0.5, 1.0],
        })
        .collect();
    let without = run(&state, &vertices, &[], 1, true);
    for simd in [true, false] {
        let one = run(&state, &vertices, &changes, 1, simd);
        assert_ne!(one.2, without.2, "the changes must change colours");
        for threads in 2..=4 {
            assert!(one == run(&state, &vertices, &changes, threads, simd));
        }
    }
}
