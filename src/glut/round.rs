//! freeglut 3.4's round shapes (`fg_geometry.c`): sphere, cone, cylinder and torus.
//! Each is one vertex and normal array built from [`circle_table`]s in single
//! precision, drawn as triangle strips (solid) or line strips and loops (wire)
//! through 16-bit indices, which wrap past 65535 vertices as freeglut's `GLushort`s
//! do.

use super::geometry::{circle_table, solid, wire, Geometry};
use super::{vertex_count, GlutError};
use crate::gl::*;

/// `GLushort` of a C `int` index: freeglut's indices wrap modulo 65536.
fn us(i: i64) -> u16 {
    i as u16
}

/// Appends one vertex and its normal.
fn push(v: &mut Vec<f32>, n: &mut Vec<f32>, p: [f32; 3], q: [f32; 3]) {
    v.extend_from_slice(&p);
    n.extend_from_slice(&q);
}

/// The sphere's vertex count; `None` when freeglut draws nothing.
pub(super) fn sphere_size(slices: i32, stacks: i32) -> Result<Option<usize>, GlutError> {
    if slices == 0 || stacks < 2 {
        return Ok(None);
    }
    vertex_count("slices", slices, |s| s * (i64::from(stacks) - 1) + 2).map(Some)
}

/// `fghSphere`: `slices` around z (walked clockwise seen from +z, freeglut's
/// negative circle table) and `stacks` from +z to -z.
pub(super) fn sphere(
    radius: f32,
    slices: i32,
    stacks: i32,
    wire_mode: bool,
) -> Result<Option<Geometry>, GlutError> {
    let Some(n_vert) = sphere_size(slices, stacks)? else {
        return Ok(None);
    };
    let (sint1, cost1) = circle_table(-slices, false);
    let (sint2, cost2) = circle_table(stacks, true);
    let (sl, st) = (slices as usize, stacks as usize);
    let (mut v, mut n) = (
        Vec::with_capacity(n_vert * 3),
        Vec::with_capacity(n_vert * 3),
    );
    push(&mut v, &mut n, [0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..st {
        for j in 0..sl {
            let x = cost1[j] * sint2[i];
            let y = sint1[j] * sint2[i];
            let z = cost2[i];
            push(
                &mut v,
                &mut n,
                [x * radius, y * radius, z * radius],
                [x, y, z],
            );
        }
    }
    push(&mut v, &mut n, [0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    let (sl, st, last) = (i64::from(slices), i64::from(stacks), n_vert as i64 - 1);
    if wire_mode {
        let mut stack_idx = Vec::new();
        for i in 0..st - 1 {
            for j in 0..sl {
                stack_idx.push(us(1 + i * sl + j));
            }
        }
        let mut slice_idx = Vec::new();
        for i in 0..sl {
            slice_idx.push(0);
            for j in 0..st - 1 {
                slice_idx.push(us(1 + i + j * sl));
            }
            slice_idx.push(us(last));
        }
        return Ok(Some(wire(
            v,
            n,
            Some(&slice_idx),
            slices as usize,
            stacks as usize + 1,
            GL_LINE_STRIP,
            Some((&stack_idx, stacks as usize - 1, slices as usize)),
        )));
    }
    let mut strip = Vec::new();
    for j in 0..sl {
        strip.extend([us(j + 1), 0]);
    }
    strip.extend([1, 0]);
    for i in 0..st - 2 {
        let offset = 1 + i * sl;
        for j in 0..sl {
            strip.extend([us(offset + j + sl), us(offset + j)]);
        }
        strip.extend([us(offset + sl), us(offset)]);
    }
    let offset = 1 + (st - 2) * sl;
    for j in 0..sl {
        strip.extend([us(last), us(offset + j)]);
    }
    strip.extend([us(last), us(offset)]);
    let per = (slices as usize + 1) * 2;
    Ok(Some(solid(v, n, None, Some(&strip), stacks as usize, per)))
}

/// The side stacks' index arrays of the cone and the cylinder, and their strips:
/// both have a bottom ring of `slices` vertices after the centre, then `rings`
/// side rings. Wire: each side ring a loop, each slice one line from the first
/// side ring to the last.
fn side_wire(slices: i64, rings: i64) -> (Vec<u16>, Vec<u16>) {
    let mut ring_idx = Vec::new();
    for i in 0..rings {
        for j in 0..slices {
            ring_idx.push(us(1 + (i + 1) * slices + j));
        }
    }
    let mut slice_idx = Vec::new();
    for i in 0..slices {
        slice_idx.push(us(1 + i + slices));
        slice_idx.push(us(1 + i + rings * slices));
    }
    (slice_idx, ring_idx)
}

/// The cone's and cylinder's strips: the bottom fan as a strip around index 0,
/// then one strip per band between side rings.
fn side_strips(slices: i64, bands: i64) -> Vec<u16> {
    let mut strip = Vec::new();
    for j in 0..slices {
        strip.extend([0, us(j + 1)]);
    }
    strip.extend([0, 1]);
    for i in 0..bands {
        let offset = 1 + (i + 1) * slices;
        for j in 0..slices {
            strip.extend([us(offset + j), us(offset + j + slices)]);
        }
        strip.extend([us(offset), us(offset + slices)]);
    }
    strip
}

/// The vertex count of a cone (`rings` = 2 past the stacks, `centres` = 1) or a
/// cylinder (3 and 2): rings of `slices` and centre vertices; `None` when freeglut
/// draws nothing.
fn ringed_size(
    slices: i32,
    stacks: i32,
    rings: i64,
    centres: i64,
) -> Result<Option<usize>, GlutError> {
    if slices == 0 || stacks < 1 {
        return Ok(None);
    }
    vertex_count("slices", slices, |s| {
        s * (i64::from(stacks) + rings) + centres
    })
    .map(Some)
}

/// The cone's vertex count; `None` when freeglut draws nothing.
pub(super) fn cone_size(slices: i32, stacks: i32) -> Result<Option<usize>, GlutError> {
    ringed_size(slices, stacks, 2, 1)
}

/// `fghCone`: the base circle at z = 0 (its own ring, normals -z), then `stacks + 1`
/// side rings up to the apex at z = `height`.
pub(super) fn cone(
    base: f32,
    height: f32,
    slices: i32,
    stacks: i32,
    wire_mode: bool,
) -> Result<Option<Geometry>, GlutError> {
    let div = (if stacks > 0 { stacks } else { 1 }) as f32;
    let (z_step, r_step) = (height / div, base / div);
    // `height / sqrt(height * height + base * base)`: a float sum, a double root.
    let len = f64::from(height * height + base * base).sqrt();
    let cosn = (f64::from(height) / len) as f32;
    let sinn = (f64::from(base) / len) as f32;
    let Some(n_vert) = cone_size(slices, stacks)? else {
        return Ok(None);
    };
    let (sint, cost) = circle_table(-slices, false);
    let sl = slices as usize;
    let (mut v, mut n) = (
        Vec::with_capacity(n_vert * 3),
        Vec::with_capacity(n_vert * 3),
    );
    let (mut z, mut r) = (0.0f32, base);
    push(&mut v, &mut n, [0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..sl {
        push(
            &mut v,
            &mut n,
            [cost[j] * r, sint[j] * r, z],
            [0.0, 0.0, -1.0],
        );
    }
    for _ in 0..=stacks {
        for j in 0..sl {
            let normal = [cost[j] * cosn, sint[j] * cosn, sinn];
            push(&mut v, &mut n, [cost[j] * r, sint[j] * r, z], normal);
        }
        z += z_step;
        r -= r_step;
    }
    let (s, st) = (i64::from(slices), i64::from(stacks));
    if wire_mode {
        let (slice_idx, ring_idx) = side_wire(s, st + 1);
        let stack_idx = &ring_idx[..(st * s) as usize];
        return Ok(Some(wire(
            v,
            n,
            Some(&slice_idx),
            1,
            sl * 2,
            GL_LINES,
            Some((stack_idx, stacks as usize, sl)),
        )));
    }
    let strip = side_strips(s, st);
    Ok(Some(solid(
        v,
        n,
        None,
        Some(&strip),
        stacks as usize + 1,
        (sl + 1) * 2,
    )))
}

/// The cylinder's vertex count; `None` when freeglut draws nothing.
pub(super) fn cylinder_size(slices: i32, stacks: i32) -> Result<Option<usize>, GlutError> {
    ringed_size(slices, stacks, 3, 2)
}

/// `fghCylinder`: the bottom centre and ring (normals -z), `stacks + 1` side rings
/// from z = 0 to `height`, the top ring again (normals +z) and the top centre.
pub(super) fn cylinder(
    radius: f32,
    height: f32,
    slices: i32,
    stacks: i32,
    wire_mode: bool,
) -> Result<Option<Geometry>, GlutError> {
    let z_step = height / (if stacks > 0 { stacks } else { 1 }) as f32;
    let Some(n_vert) = cylinder_size(slices, stacks)? else {
        return Ok(None);
    };
    let (sint, cost) = circle_table(-slices, false);
    let sl = slices as usize;
    let (mut v, mut n) = (
        Vec::with_capacity(n_vert * 3),
        Vec::with_capacity(n_vert * 3),
    );
    let mut z = 0.0f32;
    push(&mut v, &mut n, [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..sl {
        push(
            &mut v,
            &mut n,
            [cost[j] * radius, sint[j] * radius, z],
            [0.0, 0.0, -1.0],
        );
    }
    for _ in 0..=stacks {
        for j in 0..sl {
            push(
                &mut v,
                &mut n,
                [cost[j] * radius, sint[j] * radius, z],
                [cost[j], sint[j], 0.0],
            );
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..sl {
        push(
            &mut v,
            &mut n,
            [cost[j] * radius, sint[j] * radius, z],
            [0.0, 0.0, 1.0],
        );
    }
    push(&mut v, &mut n, [0.0, 0.0, height], [0.0, 0.0, 1.0]);
    let (s, st, last) = (i64::from(slices), i64::from(stacks), n_vert as i64 - 1);
    if wire_mode {
        let (slice_idx, ring_idx) = side_wire(s, st + 1);
        return Ok(Some(wire(
            v,
            n,
            Some(&slice_idx),
            1,
            sl * 2,
            GL_LINES,
            Some((&ring_idx, stacks as usize + 1, sl)),
        )));
    }
    let mut strip = side_strips(s, st);
    let offset = 1 + (st + 2) * s;
    for j in 0..s {
        strip.extend([us(offset + j), us(last)]);
    }
    strip.extend([us(offset), us(last)]);
    Ok(Some(solid(
        v,
        n,
        None,
        Some(&strip),
        stacks as usize + 2,
        (sl + 1) * 2,
    )))
}

/// The torus's vertex count; `None` when freeglut draws nothing.
pub(super) fn torus_size(sides: i32, rings: i32) -> Result<Option<usize>, GlutError> {
    if sides < 2 || rings < 2 {
        return Ok(None);
    }
    vertex_count("sides", sides, |s| s * i64::from(rings)).map(Some)
}

/// `fghTorus`: `rings` around the z axis, each a circle of `sides` around the tube.
pub(super) fn torus(
    inner: f32,
    outer: f32,
    sides: i32,
    rings: i32,
    wire_mode: bool,
) -> Result<Option<Geometry>, GlutError> {
    let Some(n_vert) = torus_size(sides, rings)? else {
        return Ok(None);
    };
    let (spsi, cpsi) = circle_table(rings, false);
    let (sphi, cphi) = circle_table(-sides, false);
    let (ns, nr) = (sides as usize, rings as usize);
    let (mut v, mut n) = (
        Vec::with_capacity(n_vert * 3),
        Vec::with_capacity(n_vert * 3),
    );
    for j in 0..nr {
        for i in 0..ns {
            let r = outer + cphi[i] * inner;
            let p = [cpsi[j] * r, spsi[j] * r, sphi[i] * inner];
            push(
                &mut v,
                &mut n,
                p,
                [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]],
            );
        }
    }
    let (s, r) = (i64::from(sides), i64::from(rings));
    if wire_mode {
        let ring_idx: Vec<u16> = (0..r)
            .flat_map(|j| (0..s).map(move |i| us(j * s + i)))
            .collect();
        let side_idx: Vec<u16> = (0..s)
            .flat_map(|i| (0..r).map(move |j| us(j * s + i)))
            .collect();
        return Ok(Some(wire(
            v,
            n,
            Some(&ring_idx),
            nr,
            ns,
            GL_LINE_LOOP,
            Some((&side_idx, ns, nr)),
        )));
    }
    let mut strip = Vec::new();
    for i in 0..s {
        let ioff = if i == s - 1 { -i } else { 1 };
        for j in 0..r {
            let offset = j * s + i;
            strip.extend([us(offset), us(offset + ioff)]);
        }
        strip.extend([us(i), us(i + ioff)]);
    }
    Ok(Some(solid(v, n, None, Some(&strip), ns, (nr + 1) * 2)))
}
