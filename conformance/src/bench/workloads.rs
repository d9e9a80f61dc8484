//! The bench's fixed workloads: the same GL calls on every renderer, generic over [`Gl`].

use minigl::gl::*;
use minigl::lecture::{render, Lighting, Mode, RenderOptions, Scene};
use minigl::Gl;

/// The fixed workloads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Workload {
    /// Lecture cube, 256².
    W1,
    /// Lit sphere, 512².
    W2,
    /// Full-screen lit quads, 1024².
    W3,
    /// W3 unlit, no depth test.
    W3u,
    /// Tiny triangles, 1024².
    W4,
    /// Lecture pyramid, phong, 256² (minigl only).
    W5,
    /// A classic program's frame, 512²: a display list of GLUT shapes (freeglut's vertex
    /// arrays) called nine times under three lights.
    W6,
}

impl Workload {
    /// Every workload, in report order.
    pub const ALL: [Workload; 7] = [
        Workload::W1,
        Workload::W2,
        Workload::W3,
        Workload::W3u,
        Workload::W4,
        Workload::W5,
        Workload::W6,
    ];

    /// Short name.
    pub fn name(self) -> &'static str {
        match self {
            Workload::W1 => "W1",
            Workload::W2 => "W2",
            Workload::W3 => "W3",
            Workload::W3u => "W3u",
            Workload::W4 => "W4",
            Workload::W5 => "W5",
            Workload::W6 => "W6",
        }
    }

    /// Framebuffer size (square).
    pub fn size(self) -> u32 {
        match self {
            Workload::W1 | Workload::W5 => 256,
            Workload::W2 | Workload::W6 => 512,
            Workload::W3 | Workload::W3u | Workload::W4 => 1024,
        }
    }

    /// The throughput unit and how many of it one frame has.
    pub fn units(self) -> (&'static str, f64) {
        match self {
            Workload::W1 | Workload::W5 | Workload::W6 => {
                ("Mpix/s", f64::from(self.size() * self.size()))
            }
            Workload::W2 => ("Mtri/s", sphere(SPHERE_N, SPHERE_N).len() as f64 / 3.0),
            Workload::W3 | Workload::W3u => ("Mpix/s", 32.0 * f64::from(self.size() * self.size())),
            Workload::W4 => ("Mtri/s", W4_TRIANGLES as f64),
        }
    }

    /// Whether Mesa can draw it (W5 uses minigl's `GL_PHONG_WIN`).
    pub fn on_mesa(self) -> bool {
        self != Workload::W5
    }
}

const SPHERE_N: usize = 100;

/// The display list W6 compiles on its first frame and calls on every frame.
const W6_LIST: GLuint = 1;

/// W6's grid of list calls: columns and rows.
const W6_GRID: usize = 3;
const W4_TRIANGLES: usize = 200_000;

/// Pre-built geometry of the workloads.
pub struct Data {
    sphere: Vec<[f32; 3]>,
    tris: Vec<[f32; 7]>,
    cube: Option<Scene>,
    pyramid: Option<Scene>,
}

impl Data {
    /// Builds the geometry; the lecture scenes are the library's built-in examples.
    pub fn new() -> Data {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) as f32) / (1u64 << 31) as f32
        };
        let tris = (0..W4_TRIANGLES)
            .map(|_| {
                let (x, y) = (rnd() * 1018.0, rnd() * 1018.0);
                [
                    x,
                    y,
                    2.0 + rnd() * 4.0,
                    rnd() * 2.0,
                    rnd() * 2.0,
                    2.0 + rnd() * 4.0,
                    rnd() * 0.9,
                ]
            })
            .collect();
        Data {
            sphere: sphere(SPHERE_N, SPHERE_N),
            tris,
            cube: minigl::lecture::examples::scene("cube.scn").ok(),
            pyramid: minigl::lecture::examples::scene("pyramid.scn").ok(),
        }
    }

    /// Whether the workload's inputs are present.
    pub fn has(&self, w: Workload) -> bool {
        match w {
            Workload::W1 => self.cube.is_some(),
            Workload::W5 => self.pyramid.is_some(),
            _ => true,
        }
    }
}

impl Default for Data {
    fn default() -> Data {
        Data::new()
    }
}

/// Unit-sphere triangles (positions = normals), `stacks` × `slices`.
fn sphere(slices: usize, stacks: usize) -> Vec<[f32; 3]> {
    let p = |i: usize, j: usize| {
        let th = std::f32::consts::PI * i as f32 / stacks as f32;
        let ph = 2.0 * std::f32::consts::PI * j as f32 / slices as f32;
        [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]
    };
    let mut v = vec![];
    for i in 0..stacks {
        for j in 0..slices {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            if i != stacks - 1 {
                v.extend([a, b, c]);
            }
            if i != 0 {
                v.extend([a, c, d]);
            }
        }
    }
    v
}

/// Draws one frame of `w` on `gl`.
pub fn draw<G: Gl>(w: Workload, data: &Data, gl: &mut G) {
    let n = w.size() as GLsizei;
    match w {
        Workload::W1 | Workload::W5 => {
            let (scene, mode) = match w {
                Workload::W1 => (&data.cube, Mode::Gouraud),
                _ => (&data.pyramid, Mode::Phong),
            };
            if let Some(scene) = scene {
                let opts = RenderOptions {
                    mode,
                    lighting: Lighting::Gl,
                    width: w.size(),
                    height: w.size(),
                    ..Default::default()
                };
                // Validated scenes from the repository; an error would only skip the frame.
                let _ = render(scene, &opts, gl);
            }
        }
        Workload::W2 => {
            gl.viewport(0, 0, n, n);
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
            for p in &data.sphere {
                gl.normal3f(p[0], p[1], p[2]);
                gl.vertex3f(p[0], p[1], p[2]);
            }
            gl.end();
        }
        Workload::W3 | Workload::W3u => {
            let lit = w == Workload::W3;
            gl.viewport(0, 0, n, n);
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            if lit {
                gl.enable(GL_DEPTH_TEST);
                gl.depth_func(GL_LEQUAL);
                gl.enable(GL_LIGHTING);
                gl.enable(GL_LIGHT0);
                gl.lightfv(GL_LIGHT0, GL_POSITION, &[0.3, 0.2, 1.0, 0.0]);
            }
            gl.matrix_mode(GL_PROJECTION);
            gl.load_identity();
            gl.matrix_mode(GL_MODELVIEW);
            gl.load_identity();
            for i in 0..32 {
                let z = 0.9 - i as f32 * 0.05;
                gl.begin(GL_QUADS);
                let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
                for (k, (x, y)) in corners.into_iter().enumerate() {
                    if lit {
                        gl.normal3f(x * 0.5, y * 0.5, 1.0);
                    } else {
                        gl.color3f(0.2 + 0.2 * k as f32, 0.5, (i % 8) as f32 / 8.0);
                    }
                    gl.vertex3f(x, y, z);
                }
                gl.end();
            }
        }
        Workload::W4 => {
            gl.viewport(0, 0, n, n);
            gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            gl.enable(GL_DEPTH_TEST);
            gl.disable(GL_LIGHTING);
            gl.matrix_mode(GL_PROJECTION);
            gl.load_identity();
            gl.ortho(0.0, 1024.0, 0.0, 1024.0, -1.0, 1.0);
            gl.matrix_mode(GL_MODELVIEW);
            gl.load_identity();
            gl.begin(GL_TRIANGLES);
            for t in &data.tris {
                gl.color3f(t[6], 1.0 - t[6], 0.5);
                gl.vertex3f(t[0], t[1], t[6]);
                gl.vertex3f(t[0] + t[2], t[1] + t[3], t[6]);
                gl.vertex3f(t[0] + t[4], t[1] + t[5], t[6]);
            }
            gl.end();
        }
        Workload::W6 => classic_frame(gl, n),
    }
    gl.finish();
}

/// W6: what a classic GLUT program draws each frame. Its shapes were compiled once into
/// a display list (freeglut draws them with `glVertexPointer`/`glNormalPointer` and
/// `glDrawElements`/`glDrawArrays`; the list holds the arrays as they were at compile
/// time); the frame sets three lights and calls the list on a 3x3 grid, each with its
/// own material.
fn classic_frame<G: Gl>(gl: &mut G, n: GLsizei) {
    gl.viewport(0, 0, n, n);
    gl.clear_color(0.1, 0.1, 0.15, 1.0);
    gl.clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.enable(GL_DEPTH_TEST);
    gl.enable(GL_LIGHTING);
    gl.enable(GL_NORMALIZE);
    gl.shade_model(GL_SMOOTH);
    gl.matrix_mode(GL_PROJECTION);
    gl.load_identity();
    gl.glu_perspective(40.0, 1.0, 1.0, 30.0);
    gl.matrix_mode(GL_MODELVIEW);
    gl.load_identity();
    gl.glu_look_at(0.0, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    let lights = [
        (GL_LIGHT0, [4.0, 4.0, 6.0, 1.0], [1.0, 0.9, 0.8, 1.0]),
        (GL_LIGHT1, [-5.0, 1.0, 2.0, 1.0], [0.3, 0.4, 0.9, 1.0]),
        (GL_LIGHT2, [0.0, -1.0, 1.0, 0.0], [0.4, 0.4, 0.3, 1.0]),
    ];
    for (light, pos, color) in lights {
        gl.enable(light);
        gl.lightfv(light, GL_POSITION, &pos);
        gl.lightfv(light, GL_DIFFUSE, &color);
        gl.lightfv(light, GL_SPECULAR, &color);
    }
    gl.lightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05);
    if gl.is_list(W6_LIST) == 0 {
        gl.new_list(W6_LIST, GL_COMPILE);
        gl.glut_solid_torus(0.25, 0.6, 24, 36);
        gl.glut_solid_sphere(0.45, 32, 16);
        gl.push_matrix();
        gl.translatef(0.0, 0.0, 0.3);
        gl.glut_solid_teapot(0.4);
        gl.pop_matrix();
        gl.end_list();
    }
    gl.materialfv(GL_FRONT, GL_SPECULAR, &[0.8, 0.8, 0.8, 1.0]);
    gl.materialf(GL_FRONT, GL_SHININESS, 40.0);
    for i in 0..W6_GRID * W6_GRID {
        let (col, row) = ((i % W6_GRID) as f32, (i / W6_GRID) as f32);
        let k = i as f32 / (W6_GRID * W6_GRID) as f32;
        gl.materialfv(
            GL_FRONT,
            GL_DIFFUSE,
            &[0.3 + 0.7 * k, 0.8 - 0.5 * k, 0.4, 1.0],
        );
        gl.push_matrix();
        gl.translatef(2.2 * (col - 1.0), 2.0 * (row - 1.0), 0.0);
        gl.rotatef(30.0 * i as f32, 0.3, 1.0, 0.2);
        gl.call_list(W6_LIST);
        gl.pop_matrix();
    }
}
