//! Criterion benches of minigl's pipeline on the `minigl bench` workloads W1-W4
//! (minigl only; `minigl bench` compares with Mesa). Run with `cargo bench -p minigl`.

use criterion::{criterion_group, criterion_main, Criterion};
use minigl::gl::*;
use minigl::lecture::{render, Lighting, Mode, RenderOptions, Scene};
use minigl::{Context, Gl, Profile};

fn sphere(n: usize) -> Vec<[f32; 3]> {
    let p = |i: usize, j: usize| {
        let th = std::f32::consts::PI * i as f32 / n as f32;
        let ph = 2.0 * std::f32::consts::PI * j as f32 / n as f32;
        [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]
    };
    let mut v = vec![];
    for i in 0..n {
        for j in 0..n {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if i != n - 1 {
                v.extend([a, b, c]);
            }
            if i != 0 {
                v.extend([a, c, d]);
            }
        }
    }
    v
}

fn w2(gl: &mut Context, s: &[[f32; 3]]) {
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[1.0, 1.0, 1.0, 0.0]);
    gl.materialfv(GL_FRONT, GL_SPECULAR, &[1.0; 4]);
    gl.materialf(GL_FRONT, GL_SHININESS, 30.0);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 10.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.translatef(0.0, 0.0, -3.0);
    gl.begin(GL_TRIANGLES);
    for p in s {
        gl.normal3f(p[0], p[1], p[2]);
        gl.vertex3f(p[0], p[1], p[2]);
    }
    gl.end();
}

fn w3(gl: &mut Context) {
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.depth_func(GL_LEQUAL);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_LIGHT0);
    gl.lightfv(GL_LIGHT0, GL_POSITION, &[0.3, 0.2, 1.0, 0.0]);
    for i in 0..32 {
        let z = 0.9 - i as f32 * 0.05;
        gl.begin(GL_QUADS);
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.normal3f(x * 0.5, y * 0.5, 1.0);
            gl.vertex3f(x, y, z);
        }
        gl.end();
    }
}

fn w4(gl: &mut Context, tris: &[[f32; 7]]) {
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.ortho(0.0, 1024.0, 0.0, 1024.0, -1.0, 1.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.begin(GL_TRIANGLES);
    for t in tris {
        gl.color3f(t[6], 1.0 - t[6], 0.5);
        gl.vertex3f(t[0], t[1], t[6]);
        gl.vertex3f(t[0] + t[2], t[1] + t[3], t[6]);
        gl.vertex3f(t[0] + t[4], t[1] + t[5], t[6]);
    }
    gl.end();
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("minigl");
    g.sample_size(10);
    let scenes = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenes/cube.scn");
    if let Ok(cube) = Scene::load(scenes) {
        let opts = RenderOptions {
            mode: Mode::Gouraud,
            lighting: Lighting::Gl,
            width: 256,
            height: 256,
            ..Default::default()
        };
        let mut ctx = Context::new(256, 256).expect("256x256 context");
        g.bench_function("W1 lecture cube 256", |b| {
            b.iter(|| render(&cube, &opts, &mut ctx))
        });
    }
    let s = sphere(100);
    let mut ctx = Context::new(512, 512).expect("512x512 context");
    g.bench_function("W2 lit sphere 512", |b| b.iter(|| w2(&mut ctx, &s)));
    for (profile, threads) in [(Profile::Exact, 1), (Profile::Exact, 2), (Profile::Fast, 1)] {
        let mut ctx = Context::with_profile(1024, 1024, profile).expect("1024x1024 context");
        ctx.set_threads(threads);
        g.bench_function(format!("W3 fill 1024 {profile} x{threads}"), |b| {
            b.iter(|| w3(&mut ctx))
        });
    }
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) as f32) / (1u64 << 31) as f32
    };
    let tris: Vec<[f32; 7]> = (0..200_000)
        .map(|_| {
            [
                rnd() * 1018.0,
                rnd() * 1018.0,
                2.0 + rnd() * 4.0,
                rnd() * 2.0,
                rnd() * 2.0,
                2.0 + rnd() * 4.0,
                rnd() * 0.9,
            ]
        })
        .collect();
    let mut ctx = Context::new(1024, 1024).expect("1024x1024 context");
    g.bench_function("W4 200k tiny triangles 1024", |b| {
        b.iter(|| w4(&mut ctx, &tris))
    });
    g.finish();
}

criterion_group!(pipeline, benches);
criterion_main!(pipeline);
